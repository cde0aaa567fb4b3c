#include "frame/animation_frame.h"

#include <algorithm>

#include "frame/captions.h"
#include "frame/palette.h"

namespace spp::frame {

PhasePortrait animationPortrait(const model::Parameters& parameters, const PortraitElements& show) {
  PhasePortrait p = reducedEquationsPortrait(parameters, show);
  p.title = "\u03c6-\u03c8 plane";
  return p;
}

PhasePortrait livePortrait(const PhasePortrait& still, const std::vector<Vec2>& path,
                           std::size_t first, std::size_t now, std::size_t recent) {
  PhasePortrait p = still;
  PhaseCurve faint;
  faint.points.assign(path.begin() + static_cast<std::ptrdiff_t>(first), path.end());
  faint.color = curveColor(0).withAlpha(0.25f);
  faint.widthPt = 0.75;
  p.curves.push_back(std::move(faint));
  PhaseCurve bold;
  bold.points.assign(path.begin() + static_cast<std::ptrdiff_t>(now - std::min(now, recent)),
                     path.begin() + static_cast<std::ptrdiff_t>(now + 1));
  bold.color = curveColor(0);
  bold.widthPt = 1.25;
  p.curves.push_back(std::move(bold));
  p.current = path[now];
  return p;
}

Frame describeAnimationFrame(Layout layout, const ParticleViewInput& in,
                             const PhasePortrait* live) {
  if (layout == Layout::kParticle || live == nullptr) return describeParticleFrame(in);
  Frame f;
  f.width = in.frameWidth;
  f.height = in.frameHeight;
  f.background = palette::kBackground;
  const double w = in.frameWidth, h = in.frameHeight, u = uiScale(in.frameWidth, in.frameHeight);
  if (layout == Layout::kBoth) {
    appendParticleView(in, {0, 0, 0.5 * w, h}, f);
    describePhasePortrait(*live, {0.5 * w, 0.0, 0.5 * w, h},
                          {.pixelsPerPoint = 0.8 * u * kScreenPixelsPerPoint}, f);
  } else {
    // The portrait alone keeps the run's title and parameters; the time leads
    // the parameter line, where shortening a long line never cuts it.
    PhasePortrait p = *live;
    p.title = in.caption.title;
    p.subtitle = timeLabel(in.now.t, {0, 0}, 0).text + "    " + parameterLine(in.caption);
    describePhasePortrait(p, {0, 0, w, h}, {.pixelsPerPoint = u * kScreenPixelsPerPoint}, f);
  }
  return f;
}

}  // namespace spp::frame

#include "pipeline/diagram_figure.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/analytic.h"
#include "frame/palette.h"
#include "frame/phase_diagram.h"
#include "model/forces.h"
#include "output/atomic_file.h"
#include "output/csv_format.h"
#include "pipeline/figure_output.h"

namespace spp::pipeline {
namespace {

bool isKey(const scene::SweepAxis& axis, double model::Parameters::*member) {
  return axis.key.member == member;
}

// Whether a force is on anywhere on the grid: in the base scene or on an axis.
bool onInSweep(const model::ForceField& f, const scene::Sweep& sweep,
               const model::Parameters& base) {
  return f.strengthIn(base) != 0.0 || isKey(sweep.x, f.strength.member) ||
         (sweep.y && isKey(*sweep.y, f.strength.member));
}

// How the figure draws and names straight motions, from the forces on: told
// apart by n against the field where a tensor on S is on (Fig 6's
// triangles), else one symbol named after the force on v (Fig 1's
// straight-falling circles), "straight" where no force is.
frame::PhaseDiagram diagramFor(const scene::Sweep& sweep, const model::Parameters& base) {
  frame::PhaseDiagram d;
  for (const model::ForceField* f : model::kForces) {
    if (!onInSweep(*f, sweep, base)) continue;
    if (f->actsOnDeformation() && !d.straightByElongation) {
      d.straightByElongation = true;
      d.fieldSymbol = f->fieldSymbol;
    }
    if (f->actsOnVelocity() && d.straightName == "straight") d.straightName = f->straightMotion;
  }
  return d;
}

// A closed form over gamma, sampled finely; NaN where it does not exist.
frame::DiagramLine overGamma(const scene::Sweep& sweep, const model::Parameters& base,
                             double (*f)(const model::Parameters&), frame::Color color,
                             double width, std::string label, std::string name) {
  frame::DiagramLine line;
  line.color = color;
  line.widthPt = width;
  line.label = std::move(label);
  line.name = std::move(name);
  const int n = 600;
  for (int i = 0; i <= n; ++i) {
    model::Parameters p = base;
    p.gamma = sweep.x.from + (sweep.x.to - sweep.x.from) * i / n;
    line.points.emplace_back(p.gamma, f(p));
  }
  return line;
}

std::string measureLabel(analysis::Measure measure) {
  switch (measure) {
    case analysis::Measure::kOmegaRatio:
      return "\u03c9/\u03c9$_0$";
    case analysis::Measure::kEta:
      return "\u03b7 (rad)";
    case analysis::Measure::kVMean:
      return "v";
    case analysis::Measure::kSMean:
      return "s";
    case analysis::Measure::kPeriod:
      return "T";
  }
  return "?";
}

void renderFigure(const frame::PhaseDiagram& d, const std::string& path, const FigureSize& size) {
  writeOnePlot(size, path,
               [&](const frame::PixelRect& rect, const frame::Typesetting& type,
                   frame::Frame& out) { frame::describePhaseDiagram(d, rect, type, out); });
}

}  // namespace

FigureShape diagramShape() { return {.widthPt = scene::kColumnWidthPt, .heightOverWidth = 0.95}; }

frame::PhaseDiagram describeScan(const scene::Sweep& sweep, const std::vector<SweepPoint>& points) {
  const model::Parameters base = sweep.runAt(0, 0, 0).parameters;
  frame::PhaseDiagram d = diagramFor(sweep, base);
  d.title = sweep.displayTitle();
  d.xLabel = sweep.x.key.label;
  d.yLabel = measureLabel(sweep.measure);
  double lo = INFINITY, hi = -INFINITY;
  for (const SweepPoint& p : points) {
    const std::optional<double> m =
        p.failure.empty() ? measureOf(p.result, sweep.measure) : std::nullopt;
    if (!m || !std::isfinite(*m)) continue;
    lo = std::min(lo, *m);
    hi = std::max(hi, *m);
    d.points.push_back({p.x, *m, {frame::symbolOf(p.result, d.straightByElongation)}});
    d.motions.insert(p.result.motion);
  }
  if (!(lo <= hi)) {
    lo = 0;
    hi = 1;
  }
  const double pad = std::max(0.08 * (hi - lo), 1e-3 * std::max(1.0, std::abs(hi)));
  const double dx = sweep.x.spacing();
  d.x0 = sweep.x.from - 0.5 * dx;
  d.x1 = sweep.x.to + 0.5 * dx;
  d.y0 = lo - pad;
  d.y1 = hi + pad;
  d.cellX = dx;
  d.cellY = (d.y1 - d.y0) / 25;
  if (isKey(sweep.x, &model::Parameters::h) && sweep.measure == analysis::Measure::kVMean) {
    frame::DiagramLine line;
    line.color = frame::palette::kText;
    line.widthPt = 1.0;
    line.label = "$v_{pf}$ (Eq. 71)";
    line.name = "v_pf";
    line.dotted = true;  // as in the paper's Fig 11
    // From the pitchfork itself, (h_p, 0), where v_pf is born: the samples
    // alone would start where the square root has already risen.
    const double hp = analysis::pitchforkForce(base);
    if (std::isfinite(hp) && hp > d.x0 && hp < d.x1) line.points.emplace_back(hp, 0.0);
    for (int i = 0; i <= 600; ++i) {
      model::Parameters p = base;
      p.h = d.x0 + (d.x1 - d.x0) * i / 600;
      if (std::isfinite(hp) && p.h <= hp) continue;
      line.points.emplace_back(p.h, analysis::pitchforkSpeed(p));
    }
    d.y0 = std::min(d.y0, -pad);
    d.lines.push_back(std::move(line));
  }
  if (sweep.measure == analysis::Measure::kEta) {
    // The drift's zero, always in view: above it the particle drifts
    // against the force, below it with it.
    d.y0 = std::min(d.y0, -pad);
    d.y1 = std::max(d.y1, pad);
    frame::DiagramLine zero;
    zero.color = frame::palette::kGridAxis;
    zero.widthPt = 0.5;
    zero.points = {{d.x0, 0.0}, {d.x1, 0.0}};
    d.lines.insert(d.lines.begin(), std::move(zero));
  }
  return d;
}

std::vector<frame::DiagramLine> writeScanFigure(const scene::Sweep& sweep,
                                                const std::vector<SweepPoint>& points,
                                                const std::string& path, const FigureSize& size) {
  const frame::PhaseDiagram d = describeScan(sweep, points);
  renderFigure(d, path, size);
  return d.lines;
}

std::vector<frame::DiagramLine> analyticLines(const scene::Sweep& sweep) {
  std::vector<frame::DiagramLine> lines;
  if (!sweep.y || !isKey(sweep.x, &model::Parameters::gamma)) return lines;
  const model::Parameters p = sweep.runAt(0, 0, 0).parameters;
  if (isKey(*sweep.y, &model::Parameters::g)) {
    lines.push_back(overGamma(sweep, p, analysis::hopfForceGravity, frame::palette::kText, 1.5,
                              "g* (Eq. 48), Hopf", "g*"));
  } else if (isKey(*sweep.y, &model::Parameters::h)) {
    lines.push_back(overGamma(sweep, p, analysis::hopfForceElectric, frame::palette::kText, 1.5,
                              "$h_H$ = |b|(\u03b3 \u2212 \u03b3$_c$), Hopf", "h_H"));
    lines.push_back(overGamma(sweep, p, analysis::elongationFlipForce, frame::palette::kText, 1.5,
                              "h* = |b|\u03b3 (Eq. 67)", "h*"));
    lines.back().dotted = true;  // thick dotted, as in the paper's Fig 6
    lines.push_back(overGamma(sweep, p, analysis::pitchforkForce, frame::palette::kText, 0.75,
                              "$h_p$ (Eq. 70), pitchfork", "h_p"));
  }
  return lines;
}

bool straightByElongation(const scene::Sweep& sweep) {
  return diagramFor(sweep, sweep.runAt(0, 0, 0).parameters).straightByElongation;
}

frame::PhaseDiagram describeDiagram(const scene::Sweep& sweep,
                                    const std::vector<SweepPoint>& points,
                                    const std::vector<frame::DiagramLine>& lines) {
  const model::Parameters base = sweep.runAt(0, 0, 0).parameters;
  const scene::SweepAxis& y = *sweep.y;
  frame::PhaseDiagram d = diagramFor(sweep, base);
  d.title = sweep.displayTitle();
  d.xLabel = sweep.x.key.label;
  d.yLabel = y.key.label;
  const double dx = sweep.x.spacing();
  const double dy = y.spacing();
  d.cellX = dx;
  d.cellY = dy;
  d.x0 = sweep.x.from - 0.5 * dx;
  d.x1 = sweep.x.to + 0.5 * dx;
  d.y0 = y.from - 0.5 * dy;
  d.y1 = y.to + 0.5 * dy;
  for (const auto& [at, symbols] : symbolsAtPoints(points, d.straightByElongation)) {
    d.points.push_back({sweep.x.value(at.first), y.value(at.second), symbols});
  }
  for (const SweepPoint& p : points) {
    if (p.failure.empty()) d.motions.insert(p.result.motion);
  }
  d.lines = lines;
  return d;
}

std::map<std::pair<int, int>, std::vector<frame::DiagramSymbol>> symbolsAtPoints(
    const std::vector<SweepPoint>& points, bool straightByElongation) {
  // The distinct motions at each grid point, in a fixed order.
  std::map<std::pair<int, int>, std::vector<frame::DiagramSymbol>> found;
  for (const SweepPoint& p : points) {
    auto& list = found[{p.i, p.k}];
    const frame::DiagramSymbol s = p.failure.empty()
                                       ? frame::symbolOf(p.result, straightByElongation)
                                       : frame::DiagramSymbol::kUnclassified;
    if (std::find(list.begin(), list.end(), s) == list.end()) list.push_back(s);
  }
  for (auto& [at, symbols] : found) std::sort(symbols.begin(), symbols.end());
  return found;
}

void writeDiagramFigure(const frame::PhaseDiagram& diagram, const std::string& path,
                        const FigureSize& size) {
  renderFigure(diagram, path, size);
}

void writeLinesTable(const std::vector<frame::DiagramLine>& lines, const std::string& path) {
  output::AtomicFile file(path);
  std::FILE* out = file.handle();
  std::fputs("name,x,y\n", out);
  for (const frame::DiagramLine& l : lines) {
    if (l.name.empty()) continue;  // a reference line (eta's zero), no result
    // A break in a line is a row without numbers, so that plotting tools
    // (NaN) break it there too.
    bool broken = true;
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      const frame::Vec2& q = l.points[i];
      if (!q.allFinite()) {
        if (!broken) std::fprintf(out, "%s,,\n", l.name.c_str());
        broken = true;
        continue;
      }
      std::fprintf(out, "%s,%s,%s\n", l.name.c_str(), output::csvNumber(q.x()).c_str(),
                   output::csvNumber(q.y()).c_str());
      broken = false;
      if (l.segments && i % 2 == 1 && i + 1 < l.points.size()) {
        std::fprintf(out, "%s,,\n", l.name.c_str());
        broken = true;
      }
    }
  }
  file.commit();
}

}  // namespace spp::pipeline

#include "frame/captions.h"

#include "frame/palette.h"
#include "frame/text_format.h"
#include "model/forces.h"

namespace spp::frame {

std::string parameterLine(const RunCaption& caption) {
  const model::Parameters& p = caption.parameters;
  std::string line =
      "\u03b3 = " + formatNumber(p.gamma, 6) + "    \u03ba = " + formatNumber(p.kappa, 6);
  if (p.a != -1.0 || p.b != -0.5) {
    line += "    a = " + formatNumber(p.a) + "    b = " + formatNumber(p.b);
  }
  const std::vector<const model::ForceField*> on = model::activeForces(p);
  const std::vector<const model::ForceField*> shown =
      on.empty() ? std::vector{model::kForces.front()} : on;
  for (const model::ForceField* f : shown) {
    line += "    " + std::string(f->key) + " = " + formatNumber(p.*(f->strength), 6);
  }
  if (caption.equations != simulation::Equations::kFull) {
    line += "    (" + std::string(util::nameOf(simulation::kEquationNames, caption.equations)) +
            " equations)";
  }
  return line;
}

Label timeLabel(double t, const Vec2& at, double sizePx) {
  return {"t = " + formatFixed(t, 2), at, sizePx, palette::kText, Anchor::kRight};
}

}  // namespace spp::frame

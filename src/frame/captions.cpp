#include "frame/captions.h"

#include "frame/palette.h"
#include "frame/text_format.h"
#include "model/parameter_list.h"

namespace spp::frame {

std::string parameterLine(const RunCaption& caption) {
  std::string line;
  for (const model::ParameterInfo& info : model::kModelParameters) {
    const double value = info.of(caption.parameters);
    if (!info.alwaysInCaption && value == info.fallback()) continue;
    line +=
        (line.empty() ? "" : "    ") + std::string(info.symbol) + " = " + formatNumber(value, 6);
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

#include "cli/figure_options.h"

#include "cli/command.h"
#include "scene/input_error.h"

namespace spp::cli {
namespace {

std::optional<scene::FigureLength> lengthOption(const std::string& text, const char* option) {
  if (text.empty()) return std::nullopt;
  std::string why;
  std::optional<scene::FigureLength> length = scene::parseFigureLength(text, why);
  if (!length) throw scene::InputError({.origin = option}, "", why);
  return length;
}

}  // namespace

void addFigureOptions(CLI::App& command, FigureOptions& o, const std::string& defaults) {
  command
      .add_option(
          "--width", o.width,
          "Figure width: a length (8.6cm, 86mm, 3.4in, 244pt) or pixels (1400); " + defaults)
      ->type_name("LENGTH");
  command
      .add_option("--height", o.height,
                  "Figure height, as --width; alone or with it (the other side in proportion)")
      ->type_name("LENGTH");
  command.add_option("--size", o.size, "Figure size in pixels, both sides")->type_name("WxH");
  command
      .add_option("--dpi", o.dpi,
                  "Pixels an inch of a PNG whose size is a length (300); vector files are the "
                  "length itself")
      ->type_name("N");
  addScaleOption(command, o.scale);
}

pipeline::FigureSizeRequest figureRequest(const FigureOptions& o,
                                          const std::optional<scene::FigureLength>& fileWidth,
                                          const std::optional<scene::FigureLength>& fileHeight) {
  checkFigureScale(o.scale);
  if (o.dpi < scene::kMinDpi || o.dpi > scene::kMaxDpi) {
    throw scene::InputError({.origin = "--dpi"}, "",
                            "must be from " + std::to_string(scene::kMinDpi) + " to " +
                                std::to_string(scene::kMaxDpi) + ", got " + std::to_string(o.dpi));
  }
  pipeline::FigureSizeRequest r{
      .width = fileWidth, .height = fileHeight, .dpi = o.dpi, .scale = o.scale};
  const std::optional<scene::FigureLength> w = lengthOption(o.width, "--width");
  const std::optional<scene::FigureLength> h = lengthOption(o.height, "--height");
  // An option replaces the file's pair: --width alone keeps the figure's
  // proportions rather than the file's other side.
  if (w || h) {
    r.width = w;
    r.height = h;
  }
  if (!o.size.empty()) {
    if (w || h) {
      throw scene::InputError({.origin = "--size"}, "",
                              "gives both sides in pixels; leave out --width and --height");
    }
    const auto [pw, ph] = parseSize(o.size, "--size");
    r.width = scene::FigureLength::pixels(pw);
    r.height = scene::FigureLength::pixels(ph);
  }
  return r;
}

pipeline::FigureSize figureSize(const FigureOptions& o, const pipeline::FigureShape& shape,
                                const std::optional<scene::FigureLength>& fileWidth,
                                const std::optional<scene::FigureLength>& fileHeight) {
  const pipeline::FigureSizeRequest r = figureRequest(o, fileWidth, fileHeight);
  std::string why;
  const std::optional<pipeline::FigureSize> size = pipeline::resolveFigureSize(r, shape, why);
  if (!size) {
    const char* option = !o.width.empty() ? "--width" : !o.height.empty() ? "--height" : "--size";
    throw scene::InputError({.origin = option}, "", why);
  }
  return *size;
}

}  // namespace spp::cli

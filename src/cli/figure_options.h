#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "pipeline/figure_output.h"
#include "scene/figure_length.h"

// The size options of every command that writes a figure: --width and
// --height (pixels, or a length: 8.6cm, 86mm, 3.4in, 244pt), --size WxH
// (pixels), --dpi (a PNG of a physical size) and --scale (text, lines and
// markers).
namespace spp::cli {

struct FigureOptions {
  std::string width, height;  // as typed; empty: not given
  std::string size;           // WxH in pixels
  int dpi = 300;
  double scale = 1;
};

// `defaults` says the size a figure gets without them, for --help.
void addFigureOptions(CLI::App& command, FigureOptions& options, const std::string& defaults);

// What they ask for, over the sides a file gave (a scene's portrait.width
// and portrait.height); InputError naming the option at fault.
pipeline::FigureSizeRequest figureRequest(
    const FigureOptions& options, const std::optional<scene::FigureLength>& fileWidth = {},
    const std::optional<scene::FigureLength>& fileHeight = {});

// The figure's size: the request, a missing side from the shape.
pipeline::FigureSize figureSize(const FigureOptions& options, const pipeline::FigureShape& shape,
                                const std::optional<scene::FigureLength>& fileWidth = {},
                                const std::optional<scene::FigureLength>& fileHeight = {});

}  // namespace spp::cli

#pragma once

#include <functional>
#include <string>

#include "pipeline/figure_output.h"
#include "scene/figure_file.h"

namespace spp::pipeline {

// `spp figure`: every panel of a figure file computed (simulations, sweeps,
// scans), laid out in its grid at the size asked for (the file's width and
// height, replaced by the command line's), lettered, and written by
// writeFigure. The width defaults to a journal's column for one column of
// panels, its page for more; the height to the rows each as tall as its
// panels' kinds want at their width. `onPanel(i, n)` is told as each panel
// is computed. Returns the size written. Throws InputError,
// SimulationFailure, RenderError, IoError.
FigureSize writePanelFigure(const scene::FigureFile& file, const FigureSizeRequest& request,
                            const std::string& path,
                            const std::function<void(int, int)>& onPanel = {});

}  // namespace spp::pipeline

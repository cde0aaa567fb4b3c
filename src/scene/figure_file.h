#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/figure_length.h"
#include "scene/input_error.h"

// A figure file (TOML, `spp figure FILE.toml`): panels in a grid, each a
// scene or sweep drawn as one kind of plot, lettered (a), (b), ... as a
// journal letters them. docs/figure-format.md lists the keys.
namespace spp::scene {

enum class PanelKind { kTrace, kPortrait, kDiagram, kScan, kFrame };

struct Panel {
  PanelKind kind = PanelKind::kPortrait;
  std::string path;  // the scene (trace, portrait, frame) or sweep (diagram, scan), resolved
  std::optional<double> from, to;  // a trace's time window; absent: the scene's
  std::optional<double> at;        // a frame's time
  SourceLocation location;         // the [[panel]] table, for errors in what it names
};

struct FigureFile {
  std::string path;
  std::optional<FigureLength> width, height;  // absent: the column or page, rows in proportion
  int columns = 1;
  bool letters = true;  // (a), (b), ... over the panels, where there are several
  // Panels in a row share their y axis (its labels on the first alone), in
  // a column their x axis (on the bottom one): the paper's Figs 3 and 8.
  bool shareX = false, shareY = false;
  std::vector<Panel> panels;
};

// Reads and validates a figure file; InputError at the key at fault.
FigureFile loadFigureFile(const std::string& path);

}  // namespace spp::scene

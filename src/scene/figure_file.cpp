#include "scene/figure_file.h"

#include <filesystem>

#include "scene/toml_document.h"
#include "util/enum_names.h"

namespace spp::scene {
namespace {

inline constexpr util::NameTable<PanelKind, 5> kPanelKindNames{{
    {"trace", PanelKind::kTrace},
    {"portrait", PanelKind::kPortrait},
    {"diagram", PanelKind::kDiagram},
    {"scan", PanelKind::kScan},
    {"frame", PanelKind::kFrame},
}};

// A scene or sweep named relative to the figure file, and there.
std::string fileNamed(TableReader& r, std::string_view key, const std::string& figurePath) {
  const std::optional<std::string> name = r.string(key);
  if (!name) r.fail(key, "required key is missing");
  const std::string path =
      (std::filesystem::path(figurePath).parent_path() / *name).lexically_normal().string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    r.fail(key, "no file " + path + (error ? " (" + error.message() + ")" : ""));
  return path;
}

std::optional<double> timeIn(TableReader& r, std::string_view key) {
  const std::optional<double> t = r.number(key);
  if (t && !(*t >= 0 && *t <= 1e9)) r.fail(key, "must be a time from 0 to 1e9");
  return t;
}

}  // namespace

FigureFile loadFigureFile(const std::string& path) {
  toml::table doc = readToml(path, "figure file");
  FigureFile f;
  f.path = path;
  TableReader root(&doc, "", SourceLocation{.origin = path, .line = 1, .column = 1});
  root.expectOnly({"width", "height", "columns", "letters", "share_x", "share_y", "panel"});
  f.width = root.figureLength("width");
  f.height = root.figureLength("height");
  for (TableReader& p : root.tableArray("panel")) {
    Panel panel;
    panel.location = p.locationOf("kind");
    const std::optional<PanelKind> kind = p.enumeration("kind", kPanelKindNames);
    if (!kind)
      p.fail("kind", "required key is missing; one of " + util::quotedNames(kPanelKindNames));
    panel.kind = *kind;
    const bool sweep = panel.kind == PanelKind::kDiagram || panel.kind == PanelKind::kScan;
    panel.path = fileNamed(p, sweep ? "sweep" : "scene", path);
    if (panel.kind == PanelKind::kTrace) {
      panel.from = timeIn(p, "from");
      panel.to = timeIn(p, "to");
      if (panel.from && panel.to && !(*panel.to > *panel.from)) p.fail("to", "must be after from");
    }
    if (panel.kind == PanelKind::kFrame) {
      panel.at = timeIn(p, "t");
      if (!panel.at) p.fail("t", "required key is missing: the time of the frame");
    }
    p.finish();
    f.panels.push_back(std::move(panel));
  }
  if (f.panels.empty()) root.fail("panel", "a figure needs at least one [[panel]]");
  const int count = static_cast<int>(f.panels.size());
  const std::int64_t columns = root.integer("columns").value_or(count);
  if (columns < 1 || columns > count)
    root.fail("columns", "must be from 1 to the " + std::to_string(count) + " panels, got " +
                             std::to_string(columns));
  f.columns = static_cast<int>(columns);
  f.letters = root.boolean("letters").value_or(count > 1);
  f.shareX = root.boolean("share_x").value_or(false);
  f.shareY = root.boolean("share_y").value_or(false);
  root.finish();
  return f;
}

}  // namespace spp::scene

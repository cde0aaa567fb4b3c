#pragma once

#include <string>
#include <vector>

#include "support/shipped_scenes.h"

namespace spp::test {

// A golden image and the spp command that makes it: `args` run with the
// output folder or file `OUT` substituted, and `produced` the PNG it leaves
// there (relative to OUT, or empty when OUT is the PNG itself).
struct GoldenCase {
  std::string name;  // tests/golden/NAME.png
  std::string kind;  // frame, layout, portrait, diagram, scan, trace, figure, basins, continue,
                     // text
  std::string args;
  std::string produced;
};

inline void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

// Small sizes where the point allows (320x180 frames, 640x400 figures), so
// that the repository stays light; PNG level 9 for the same reason.
inline std::vector<GoldenCase> goldenCases() {
  const std::string scenes = std::string(SPP_SOURCE_DIR) + "/scenes/";
  const std::string here = std::string(SPP_SOURCE_DIR) + "/tests/golden/";
  const std::string still = " --set time.duration=0 --png-level 9";
  const std::string small = " --set render.width=320 --set render.height=180";
  std::vector<GoldenCase> cases;
  // One frame of every shipped motion, after its transient.
  for (const ShippedScene& s : shippedScenes()) {
    cases.push_back({"frame_" + testNameOf(s.path), "frame",
                     "render " + scenes + s.path + " -o OUT" + still + small, "frame_00000.png"});
  }
  const std::string mid = " --set render.width=640 --set render.height=360";
  cases.push_back({"layout_both", "layout",
                   "render " + scenes + "gravity/zigzag2.toml -o OUT" + still + mid +
                       " --set render.layout='\"both\"'",
                   "frame_00000.png"});
  cases.push_back({"layout_portrait", "layout",
                   "render " + scenes + "electric/zigzag1.toml -o OUT" + still + mid +
                       " --set render.layout='\"portrait\"'",
                   "frame_00000.png"});
  cases.push_back({"frame_msaa4", "frame",
                   "render " + scenes + "gravity/zigzag1.toml -o OUT" + still + small +
                       " --set render.antialias='\"msaa4\"'",
                   "frame_00000.png"});
  // The phase-portrait figures of Figs 3 and 8, one for each force: four
  // panels across a journal's page; the single figures at its column's
  // width. Physical sizes at a low resolution: the layout in points, the
  // files small.
  const std::string portrait = " --width 17.8cm --height 12cm --dpi 100";
  const std::string figure = " --width 8.6cm --height 6cm --dpi 150";
  cases.push_back({"portrait_gravity", "portrait",
                   "portrait " + scenes + "gravity/straight_falling.toml " + scenes +
                       "gravity/zigzag1.toml " + scenes + "gravity/zigzag2.toml " + scenes +
                       "gravity/circular_drift.toml -o OUT" + portrait,
                   ""});
  cases.push_back({"portrait_electric", "portrait",
                   "portrait " + scenes + "electric/straight.toml " + scenes +
                       "electric/zigzag1.toml " + scenes + "electric/zigzag2.toml " + scenes +
                       "electric/circular.toml -o OUT" + portrait,
                   ""});
  cases.push_back({"diagram_coarse", "diagram",
                   "diagram " + here + "sweeps/diagram_coarse.toml -o OUT" + figure, ""});
  cases.push_back(
      {"scan_coarse", "scan", "diagram " + here + "sweeps/scan_coarse.toml -o OUT" + figure, ""});
  // The real-space trace of Fig 2(d): loops that cross, snapshots, arrows
  // turning, the force with its strength.
  cases.push_back({"trace_circular_drift", "trace",
                   "trace " + scenes + "paper/fig2d_trace_circular_drift.toml -o OUT" + figure,
                   ""});
  // A figure file's panels lettered in a grid with shared axes (Fig 8).
  cases.push_back({"figure_fig8", "figure",
                   "figure " + scenes + "figures/fig8.toml -o OUT --width 12cm --dpi 100", ""});
  // The basins of the two zigzags of Fig 1(a) at gamma = 0.7, g = 0.15.
  cases.push_back({"basins_coexistence", "basins",
                   "basins " + scenes +
                       "gravity/zigzag1.toml --set model.gamma=0.7 --set model.g=0.15 "
                       "--set time.transient=1500 --set time.duration=500 --samples 64 -q -o OUT" +
                       figure,
                   ""});
  // The bifurcation diagram of spp continue: the straight fall's branch in g,
  // stable above its Hopf point and dashed below, the point marked and named.
  cases.push_back({"continue_falling", "continue",
                   "continue " + scenes +
                       "gravity/straight_falling.toml --param model.g --to 0.3 -o OUT" + figure,
                   ""});
  cases.push_back({"text_sample", "text",
                   "render " + here + "scenes/text_sample.toml -o OUT --png-level 9",
                   "frame_00000.png"});
  return cases;
}

}  // namespace spp::test

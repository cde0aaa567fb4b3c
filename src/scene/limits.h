#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "model/parameters.h"
#include "util/range.h"

// The ranges input values must lie in, each with its reason, shared by scene
// files, sweep files and command-line options so that they cannot disagree.
// docs/scene-format.md lists them for users.
namespace spp::scene {

using util::Range;

// "must be > 0 (...), got -1", "must be at most 100 (...), got 1000", or nothing.
std::optional<std::string> rangeProblem(double value, const Range& range);

// [model]: each number's range is in its description, model/parameter_list.h.
// [integrator]
inline constexpr Range kStep{0.0, 10.0, true, "the motions' time scales are of order one"};
inline constexpr Range kRelativeTolerance{1e-14, 0.1, false, "a tolerance is a small fraction"};
inline constexpr Range kAbsoluteTolerance{0.0, 1.0, true, "a tolerance is a small fraction"};
// An RK4 run beyond this many steps takes over half a day (46 ns a step).
inline constexpr double kMaxRk4Steps = 1e12;
// spp continue --max-step2: the largest step of a line in two parameters.
inline constexpr Range kLineMaxStep{1e-4, 1.0, false, "a larger step jumps across a whole diagram",
                                    "a smaller one takes over 10^4 points a unit of the line"};
// [time]: a billion time units is hours of integration even with dopri5.
inline constexpr Range kTimeSpan{0.0, 1e9, false, "a billion time units is hours of integration"};
// [render]
inline constexpr Range kFps{0.0, 1000.0, true, "video players show at most a few hundred"};
inline constexpr Range kSpeed{0.0, 1e6, true, "simulated time a second of video"};
inline constexpr Range kView{1e-3, 1e6, false, "world units across the image"};
inline constexpr Range kTrail{0.0, 1e6, false, "time units of trail"};
inline constexpr Range kBodyRadius{0.0, 1e3, true, "world units; the motions span tens"};
// exp(4 s) is already a needle for the deformations of the paper (s up to 5).
inline constexpr Range kDeformationScale{0.0, 4.0, false, "beyond it the body is a needle"};
inline constexpr Range kVelocityScale{0.0, 1e3, false, "world units an arrow a unit of speed"};

// An image side: at least a few pixels, at most the largest renderbuffer
// Mesa's llvmpipe offers here (GL_MAX_RENDERBUFFER_SIZE).
inline constexpr int kMinImageSide = 16;
// A figure's typographic scale (--scale): from a thumbnail to a poster.
inline constexpr Range kFigureScale{0.25, 8.0, false, "text 8 times its size at scale 1"};
inline constexpr int kMaxImageSide = 16384;
// [portrait] aspect: a phase plot's width over its height; 0 fills the panel.
inline constexpr Range kPlotAspect{0.0, 10.0, false, "a plot ten times wider than high is a line"};

// Counts derived from several values, checked in floating point before
// anything is cast or allocated.
// Frames of one render: ten million is over three days of video at 30 fps.
inline constexpr double kMaxFrames = 1e7;
// Samples held in memory for one curve or one trail (16 bytes a point).
inline constexpr double kMaxStoredSamples = 2e7;
// Runs of one sweep: each holds its classification in memory until the end.
inline constexpr double kMaxSweepRuns = 1e7;
// Rows of one `spp simulate` CSV: more is a mistyped --every.
inline constexpr double kMaxCsvRows = 1e9;
// Initial states of one `spp basins`.
inline constexpr double kMaxBasinSamples = 1e6;
// Worker threads: more than any machine has cores.
inline constexpr unsigned kMaxThreads = 1024;

// "must be from 16 to 16384, got 5", or nothing when the side is in range.
std::optional<std::string> imageSideProblem(std::int64_t side);

// Checks one --width/--height style option; throws InputError naming it.
void checkImageSideOption(std::string_view option, std::int64_t side);

// The first parameter out of its range, as ("kappa", why), or nothing. Each
// parameter's range is its own, so a sweep can check its axes one by one.
struct ParameterProblem {
  std::string_view key;  // under [model]
  std::string message;
};
std::optional<ParameterProblem> parameterProblem(const model::Parameters& p);

// A count for messages: "3.2e+08".
std::string formatCount(double x);

}  // namespace spp::scene

#include "cli/compare_command.h"

#include <cstdio>
#include <memory>

#include "compare/compare_files.h"
#include "compare/compare_report.h"
#include "output/progress.h"
#include "scene/input_error.h"
#include "util/exit_codes.h"

namespace spp::cli {
namespace {

struct CompareOptions {
  std::string expected;
  std::string actual;
  std::string diffDirectory;
  std::string report;
  compare::Thresholds thresholds;
};

int runCompare(const CompareOptions& o) {
  const compare::Thresholds& t = o.thresholds;
  if (t.maxDiff < 0 || t.maxDiff > 255)
    throw scene::InputError({.origin = "--max-diff"}, "", "must be from 0 to 255");
  if (!(t.fraction >= 0.0 && t.fraction <= 1.0))
    throw scene::InputError({.origin = "--fraction"}, "", "must be from 0 to 1");
  if (!(t.rms >= 0.0 && t.rms <= 255.0))
    throw scene::InputError({.origin = "--rms"}, "", "must be from 0 to 255");
  const std::vector<compare::FileComparison> results =
      compare::comparePaths(o.expected, o.actual, {t, o.diffDirectory});
  std::size_t differing = 0;
  for (const compare::FileComparison& r : results) {
    if (r.status == compare::FileComparison::Status::kSame) continue;
    ++differing;
    std::printf("%s\n", r.describe().c_str());
  }
  if (!o.report.empty()) {
    compare::writeHtmlReport(o.report, results, t, "spp compare " + o.expected + " " + o.actual);
  }
  if (output::Progress::quiet()) {
    // Only the differing images' lines.
  } else if (results.size() == 1) {
    if (differing == 0) std::printf("spp compare: %s\n", results.front().describe().c_str());
  } else {
    std::printf("spp compare: %zu of %zu images differ\n", differing, results.size());
  }
  // docs/commands.md: 1 when the images differ.
  return differing == 0 ? util::kExitOk : util::kExitFailure;
}

}  // namespace

void addCompareCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "Compare two PNGs, or two folders of frames, by their decoded pixels");
  command->add_option("A", options->expected, "The expected PNG, or folder of PNGs")->required();
  command->add_option("B", options->actual, "The actual PNG, or folder of PNGs")->required();
  command
      ->add_option("--diff", options->diffDirectory,
                   "Write a difference image of each differing pair here")
      ->type_name("DIR");
  command
      ->add_option("--report", options->report,
                   "Write an HTML page with expected, actual and difference side by side")
      ->type_name("FILE.html");
  command
      ->add_option("--max-diff", options->thresholds.maxDiff,
                   "A pixel differs when a colour channel differs by more than this (0-255)")
      ->default_val(options->thresholds.maxDiff);
  command
      ->add_option("--fraction", options->thresholds.fraction,
                   "The share of pixels that may differ (0-1)")
      ->default_val(options->thresholds.fraction);
  command
      ->add_option("--rms", options->thresholds.rms, "The largest rms difference, in levels of 255")
      ->default_val(options->thresholds.rms);
  addQuietOption(*command);
  command->footer(
      "Folders are matched by file name: a PNG in only one of them is a difference.\n\nExit "
      "codes: 0 the images match, 1 they differ, 2 invalid input (a file that is not a PNG, "
      "sizes that differ, a file against a folder).\nDocumentation: docs/golden-images.md.");
  command->callback([&action, options] { action = [options] { return runCompare(*options); }; });
}

}  // namespace spp::cli

#include "cli/app.h"

#include <cerrno>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/basins_command.h"
#include "cli/classify_command.h"
#include "cli/command.h"
#include "cli/compare_command.h"
#include "cli/continue_command.h"
#include "cli/diagram_command.h"
#include "cli/figure_command.h"
#include "cli/portrait_command.h"
#include "cli/render_command.h"
#include "cli/simulate_command.h"
#include "cli/trace_command.h"
#include "cli/usage_error.h"
#include "compare/compare_files.h"
#include "output/io_error.h"
#include "output/png_writer.h"
#include "output/video_writer.h"
#include "render/glyph_atlas.h"
#include "render/osmesa_context.h"
#include "render/render_error.h"
#include "scene/edit_distance.h"
#include "scene/input_error.h"
#include "simulation/run.h"
#include "util/exit_codes.h"
#include "util/stop.h"

namespace spp::cli {
namespace {

using util::kExitBrokenPipe;
using util::kExitFailure;
using util::kExitInvalidInput;
using util::kExitNumerical;
using util::kExitOk;

int report(const std::string& prefix, const char* message, int code) {
  std::fprintf(stderr, "%s%s\n", prefix.c_str(), message);
  return code;
}

std::string& storedCommandLine() {
  static std::string line;
  return line;
}

std::vector<std::string>& storedArguments() {
  static std::vector<std::string> arguments;
  return arguments;
}

constexpr int exitCodeOf(int signal) { return util::exitCodeOfSignal(signal); }

// The exit code and the one line for the failure being handled.
int reportFailure() {
  try {
    throw;
  } catch (const scene::InputError& e) {
    return report("", e.what(), kExitInvalidInput);
  } catch (const compare::CompareInputError& e) {
    return report("spp compare: error: ", e.what(), kExitInvalidInput);
  } catch (const simulation::SimulationFailure& e) {
    return report("spp: ", e.what(), kExitNumerical);
  } catch (const render::RenderError& e) {
    return report("spp: render error: ", e.what(), kExitFailure);
  } catch (const output::BrokenPipe&) {
    return kExitBrokenPipe;
  } catch (const output::OutputConflict& e) {
    return report("spp: error: ", e.what(), kExitInvalidInput);
  } catch (const output::IoError& e) {
    return report("spp: error: ", e.what(), kExitFailure);
  } catch (const std::exception& e) {
    return report("spp: internal error: ", e.what(), kExitFailure);
  }
}

}  // namespace

const std::string& commandLine() { return storedCommandLine(); }

const std::vector<std::string>& commandArguments() { return storedArguments(); }

void setCommandLine(int argc, char** argv) {
  std::string& line = storedCommandLine();
  line.clear();
  storedArguments().clear();
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789_-+=.,/:@%") == std::string::npos;
    if (!plain) {
      std::string quoted = "'";
      for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      arg = quoted + "'";
    }
    line += (i ? " " : "") + arg;
    if (i > 0) storedArguments().push_back(arg);
  }
}

int runApp(int argc, char** argv) {
  CLI::App app(
      "spp: a deformable self-propelled particle under external forcing\n"
      "(Tarama & Ohta, Eqs. 1-2): simulate and render its motion from a scene file.",
      "spp");
  // The versions of what draws and writes spp's output: what a bug report needs.
  app.set_version_flag("--version", [] {
    return "spp " + std::string(SPP_VERSION) + "\n  OpenGL " + render::glVersion() + "\n  libpng " +
           output::pngVersion() + "\n  FreeType " + render::freetypeVersion() + " (font " +
           render::defaultFontPath() + ")\n  ffmpeg " + output::ffmpegVersion();
  });
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 2 invalid input (and spp alone, which prints this help); 3 numerical "
      "failure; 1 other failure; 130 and 143 "
      "stopped by SIGINT and SIGTERM; 141 when a reader closes the output (| "
      "head).\nDocumentation: docs/commands.md, docs/scene-format.md, "
      "docs/sweep-format.md, docs/outputs.md.");
  Action action;
  addRenderCommand(app, action);
  addPortraitCommand(app, action);
  addTraceCommand(app, action);
  addFigureCommand(app, action);
  addClassifyCommand(app, action);
  addDiagramCommand(app, action);
  addBasinsCommand(app, action);
  addSimulateCommand(app, action);
  addCompareCommand(app, action);
  addContinueCommand(app, action);

  // No command at all: the help, as git does, with the exit code of bad usage
  // (a script whose command word came out empty has not succeeded).
  if (argc == 1) {
    std::fputs(app.help().c_str(), stdout);
    return kExitInvalidInput;
  }
  // A mistyped command is named, with the nearest one.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string given = argv[1];
    bool known = false;
    std::string nearest;
    std::size_t best = 3;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == given;
      const std::size_t d = scene::editDistance(sub->get_name(), given);
      if (d < best) best = d, nearest = sub->get_name();
    }
    if (!known) {
      const std::string message = "unknown command \"" + given + "\"" +
                                  (nearest.empty() ? "" : "; did you mean \"" + nearest + "\"?") +
                                  " (see spp --help)";
      return report("spp: error: ", message.c_str(), kExitInvalidInput);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string command = argc > 1 && argv[1][0] != '-' ? argv[1] : "";
    return report("", usageMessage(e, app, command).c_str(), kExitInvalidInput);
  }

  setCommandLine(argc, argv);
  try {
    const int code = action ? action() : kExitOk;
    // What is still buffered for a reader that has gone: stop quietly.
    if (std::fflush(stdout) != 0 && errno == EPIPE) return kExitBrokenPipe;
    return code;
  } catch (const util::Stopped& e) {
    return report("spp: ", e.what(), exitCodeOf(e.signal()));
  } catch (const std::exception& e) {
    // Whatever failed after a stop was asked for (a pipe to ffmpeg that the
    // same Ctrl-C closed) is the stop's doing.
    if (const int signal = util::stopSignal())
      return report("spp: ", util::Stopped(signal).what(), exitCodeOf(signal));
    return reportFailure();
  }
}

}  // namespace spp::cli

#include "cli/app.h"

#include <cstdio>
#include <exception>
#include <string>

#include "cli/classify_command.h"
#include "cli/command.h"
#include "cli/compare_command.h"
#include "cli/diagram_command.h"
#include "cli/portrait_command.h"
#include "cli/render_command.h"
#include "cli/simulate_command.h"
#include "compare/compare_files.h"
#include "output/io_error.h"
#include "render/render_error.h"
#include "scene/input_error.h"
#include "simulation/run.h"

namespace spp::cli {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitInvalidInput = 2;
constexpr int kExitNumerical = 3;

int report(const std::string& prefix, const char* message, int code) {
  std::fprintf(stderr, "%s%s\n", prefix.c_str(), message);
  return code;
}

}  // namespace

int runApp(int argc, char** argv) {
  CLI::App app(
      "spp: a deformable self-propelled particle under external forcing\n"
      "(Tarama & Ohta, eqs 1.1-1.2): simulate and render its motion from a scene file.",
      "spp");
  app.set_version_flag("--version", std::string(SPP_VERSION));
  app.require_subcommand(1);
  Action action;
  addRenderCommand(app, action);
  addPortraitCommand(app, action);
  addClassifyCommand(app, action);
  addDiagramCommand(app, action);
  addSimulateCommand(app, action);
  addCompareCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return report("spp: error: ", (std::string(e.what()) + " (see spp --help)").c_str(),
                  kExitInvalidInput);
  }

  try {
    return action ? action() : kExitOk;
  } catch (const scene::InputError& e) {
    return report("", e.what(), kExitInvalidInput);
  } catch (const compare::CompareInputError& e) {
    return report("spp compare: error: ", e.what(), kExitInvalidInput);
  } catch (const simulation::SimulationFailure& e) {
    return report("spp: ", e.what(), kExitNumerical);
  } catch (const render::RenderError& e) {
    return report("spp: render error: ", e.what(), kExitFailure);
  } catch (const output::IoError& e) {
    return report("spp: error: ", e.what(), kExitFailure);
  } catch (const std::exception& e) {
    return report("spp: internal error: ", e.what(), kExitFailure);
  }
}

}  // namespace spp::cli

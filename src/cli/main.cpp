#include <csignal>

#include "cli/app.h"

int main(int argc, char** argv) {
  // A closed pipe (ffmpeg gone, `| head`) is a write error to report, not a
  // reason to die silently.
  std::signal(SIGPIPE, SIG_IGN);
  return spp::cli::runApp(argc, argv);
}

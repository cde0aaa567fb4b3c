#include <csignal>

#include "cli/app.h"
#include "util/stop.h"

int main(int argc, char** argv) {
  // A closed pipe (ffmpeg gone, `| head`) is a write error to handle, not a
  // reason to die; a file beyond `ulimit -f` a write error to report, not a
  // signal that kills.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  // Ctrl-C and SIGTERM stop cleanly: whole files only, no temporary left.
  spp::util::installStopHandlers();
  return spp::cli::runApp(argc, argv);
}

#include <csignal>

#include "cli/app.h"
#include "util/allocator.h"
#include "util/exit_codes.h"
#include "util/stop.h"
#ifdef SPP_HAVE_MPI
#include "distributed/session.h"
#endif

int main(int argc, char** argv) {
  spp::util::tuneAllocator();
  // A closed pipe (ffmpeg gone, `| head`) is a write error to handle, not a
  // reason to die; a file beyond `ulimit -f` a write error to report, not a
  // signal that kills.
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
  // Ctrl-C and SIGTERM stop cleanly: whole files only, no temporary left.
  spp::util::installStopHandlers();
#ifdef SPP_HAVE_MPI
  // Under mpirun every rank runs this command line and the commands share
  // their work (src/distributed); started otherwise, nothing of MPI runs.
  spp::distributed::Session session(argc, argv);
  if (session.sitsOut(argc, argv)) return session.finish(spp::util::kExitOk);
  // A worker rank's process ends within a shared command, once its part is
  // done (distributed::leave).
  return session.finish(spp::cli::runApp(argc, argv));
#else
  return spp::cli::runApp(argc, argv);
#endif
}

#include "distributed/session.h"

#include <fcntl.h>
#include <mpi.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <thread>

#include "distributed/wire.h"
#include "output/io_error.h"
#include "util/elapsed.h"
#include "util/worker_pool.h"

namespace spp::distributed {
namespace {

struct World {
  bool initialized = false;
  int rank = 0;
  int size = 1;
  int localSize = 1;  // ranks on this node
  bool jobStarted = false;
  bool rankLost = false;
  int savedStderr = -1;           // a worker's own standard error
  std::FILE* captured = nullptr;  // where its stderr goes meanwhile
  std::string where;
};

World& world() {
  static World w;
  return w;
}

// Started by mpirun (Open MPI), by a PMIx launcher (srun --mpi=pmix, Open MPI
// 5) or by a PMI one (MPICH's hydra, srun --mpi=pmi2). Without one, MPI_Init
// would make a singleton job, which on some clusters is refused or slow.
bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "?";
  return name;
}

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw output::IoError(std::string("MPI ") + what + " failed: " + std::string(text, length));
}

// A worker's captured standard error, for rank 0 to print.
std::string capturedText() {
  World& w = world();
  if (!w.captured) return "";
  std::fflush(stderr);
  std::string text;
  std::rewind(w.captured);
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, w.captured)) > 0) text.append(buffer, n);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

// Session::finish, also for a worker that leaves from within a command.
int finishJob(int code) {
  World& w = world();
  if (!w.initialized) return code;
  std::fflush(stdout);
  std::fflush(stderr);
  if (w.size > 1 && w.rank == 0 && !w.jobStarted) {
    // The command ended before dealing anything (bad input, a command that
    // is not shared): the workers waiting for a job leave with its code.
    Writer out;
    out.i64(code);
    for (int r = 1; r < w.size; ++r)
      MPI_Send(out.bytes().data(), static_cast<int>(out.bytes().size()), MPI_BYTE, r, kQuit,
               MPI_COMM_WORLD);
  }
  if (w.size > 1 && w.rank != 0 && code != 0 && !w.jobStarted) {
    // Failed before joining, alone or not: rank 0 tells which.
    Writer out;
    out.str(capturedText());
    MPI_Send(out.bytes().data(), static_cast<int>(out.bytes().size()), MPI_BYTE, 0, kFailed,
             MPI_COMM_WORLD);
  }
  if (w.rankLost) {
    std::fflush(nullptr);
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  MPI_Finalize();
  return code;
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  if (!launchedByMpi()) return;
  World& w = world();
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    std::fprintf(stderr, "spp: MPI_Init_thread failed: running as one process\n");
    return;
  }
  w.initialized = true;
  // A failing call returns its error to spp, which names the rank, instead
  // of ending every process of the job.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size);
  MPI_Comm local;
  if (MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &local) ==
      MPI_SUCCESS) {
    MPI_Comm_size(local, &w.localSize);
    MPI_Comm_free(&local);
  }
  w.where = hostName() + " pid " + std::to_string(::getpid());
  if (w.rank != 0 && w.size > 1) {
    std::fflush(stdout);
    std::fflush(stderr);
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) {
      ::dup2(null, 1);
      ::close(null);
    }
    w.captured = std::tmpfile();
    if (w.captured) {
      w.savedStderr = ::dup(2);
      ::dup2(::fileno(w.captured), 2);
    }
  }
}

Session::~Session() {
  World& w = world();
  if (w.initialized) {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
  }
}

bool Session::sitsOut(int argc, char** argv) {
  if (!active()) return false;
  const std::string command = argc > 1 ? argv[1] : "";
  if (command == "diagram" || command == "basins" || command == "render") return false;
  // Rank 0 does it alone: no worker waits for a job.
  markJobStarted();
  return !isRoot();
}

int Session::finish(int code) { return finishJob(code); }

void leave(int code) { std::exit(finishJob(code)); }

bool active() { return world().initialized && world().size > 1; }
int rank() { return world().rank; }
int size() { return world().size; }
bool isRoot() { return world().rank == 0; }
std::string whereAmI() { return world().where; }

unsigned threadsFor(unsigned requested) {
  if (requested > 0) return requested;
  const unsigned cores = util::WorkerPool::hardwareThreads();
  return std::max(1u, cores / static_cast<unsigned>(std::max(1, world().localSize)));
}

void takeWholeNode() {
  cpu_set_t all;
  CPU_ZERO(&all);
  const long cores = ::sysconf(_SC_NPROCESSORS_CONF);
  for (long c = 0; c < cores && c < CPU_SETSIZE; ++c) CPU_SET(static_cast<int>(c), &all);
  // Failing, it leaves the binding as it was: slower, not wrong.
  ::sched_setaffinity(0, sizeof all, &all);
}

void markJobStarted() { world().jobStarted = true; }
bool jobStarted() { return world().jobStarted; }
void markRankLost() { world().rankLost = true; }

std::chrono::duration<double> silenceLimit(double longestSeconds) {
  if (const char* text = std::getenv("SPP_MPI_TIMEOUT")) {
    char* end = nullptr;
    const double s = std::strtod(text, &end);
    if (end != text && s > 0) return std::chrono::duration<double>(s);
  }
  return std::chrono::duration<double>(std::max(120.0, 10.0 * longestSeconds));
}

void injectFaultOnWork() {
  static bool done = false;
  const char* fault = std::getenv("SPP_MPI_FAULT");
  if (done || !fault) return;
  done = true;
  const std::string_view f(fault);
  const auto colon = f.find(':');
  if (colon == std::string_view::npos) return;
  if (std::atoi(std::string(f.substr(colon + 1)).c_str()) != rank()) return;
  if (f.substr(0, colon) == "kill") std::raise(SIGKILL);
  if (f.substr(0, colon) == "hang") std::raise(SIGSTOP);
}

void send(int destination, Tag tag, const std::string& bytes) {
  check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag,
                 MPI_COMM_WORLD),
        "send");
}

std::optional<Message> poll(int source) {
  int flag = 0;
  MPI_Status status;
  check(
      MPI_Iprobe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status),
      "probe");
  if (!flag) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  Message m;
  m.source = status.MPI_SOURCE;
  m.tag = static_cast<Tag>(status.MPI_TAG);
  m.bytes.resize(static_cast<std::size_t>(count));
  check(
      MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
      "receive");
  return m;
}

std::chrono::microseconds Backoff::next() const {
  const auto waited =
      std::chrono::duration_cast<std::chrono::microseconds>(util::SteadyClock::now() - since_);
  return std::clamp(waited / 4, std::chrono::microseconds(200), std::chrono::microseconds(10000));
}

std::optional<Message> receive(int source, std::chrono::duration<double> limit) {
  const auto start = util::SteadyClock::now();
  Backoff backoff;
  while (true) {
    if (std::optional<Message> m = poll(source)) return m;
    const std::chrono::duration<double> left = limit - (util::SteadyClock::now() - start);
    if (left <= left.zero()) return std::nullopt;
    std::this_thread::sleep_for(std::min<std::chrono::duration<double>>(backoff.next(), left));
  }
}

void workerLog(const std::string& line) {
  const int fd = world().savedStderr >= 0 ? world().savedStderr : 2;
  const std::string text = "spp (rank " + std::to_string(rank()) + "): " + line + "\n";
  [[maybe_unused]] const ssize_t n = ::write(fd, text.data(), text.size());
}

}  // namespace spp::distributed

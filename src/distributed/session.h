#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "util/elapsed.h"

// spp under mpirun (or srun): every rank runs the same command line; rank 0
// does what one process does and deals the runs or frames out, the others
// (workers) take their share and leave once it is done. A process started
// without an MPI launcher never calls MPI: the MPI build then runs as the
// one-machine build does.
namespace spp::distributed {

// One for the process, made first thing in main().
class Session {
 public:
  // MPI_Init_thread (MPI_THREAD_FUNNELED: only the main thread calls MPI)
  // when an MPI launcher started the process. A worker's standard output
  // goes to /dev/null and its standard error is kept aside: every rank reads
  // the same input, so rank 0's message stands for all; a worker that fails
  // alone has its message sent to rank 0.
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  // Whether this rank leaves the command to rank 0: a worker's, for a
  // command that is not shared (portrait, classify, simulate, compare: one
  // process does them in seconds).
  bool sitsOut(int argc, char** argv);
  // The process's exit code, after MPI_Finalize, or MPI_Abort where a rank
  // is lost (a hung rank would keep MPI_Finalize waiting).
  int finish(int code);
};

// A worker whose part is done, or whom rank 0 told to leave, ends the process
// here with `code`, as main() does after Session::finish: the command it runs
// has nothing left for a worker (rank 0 writes every output), so it does not
// return there. Call it with no thread of the worker's own still running.
[[noreturn]] void leave(int code);

// Several ranks: the commands share their work.
bool active();
int rank();
int size();
bool isRoot();
// "host pid 1234" of this process, for messages that name a rank.
std::string whereAmI();

// Threads for this rank: `requested`, or (0) the cores shared by the ranks
// on this node.
unsigned threadsFor(unsigned requested);

// mpirun binds each rank to its own cores. Once the workers are done,
// rank 0 takes every core of its node back, as a one-process run has them:
// for what follows the shared work (a diagram's computed lines and figure,
// a video's encoder, whose bytes depend on its thread count). The kernel
// keeps it within a batch job's cpuset.
void takeWholeNode();

// Rank 0 has started dealing (or the command needs no dealing): at the end,
// no worker waits for a job.
void markJobStarted();
bool jobStarted();
// A rank stopped answering: MPI_Finalize would wait for it.
void markRankLost();

// The silence after which a rank holding work is taken for dead:
// SPP_MPI_TIMEOUT seconds where set, else max(120 s, 10 x the longest piece
// of work seen so far).
std::chrono::duration<double> silenceLimit(double longestSeconds);

// Test-only faults (SPP_MPI_FAULT=kill:R or hang:R): rank R kills itself
// (SIGKILL) or freezes (SIGSTOP) on receiving its first piece of work.
void injectFaultOnWork();

// Message tags.
enum Tag : int {
  kReady = 1,  // worker -> 0: joined; fingerprint, threads, where
  kWant,       // worker -> 0: more work, please
  kWork,       // 0 -> worker: task indices, or a frame range
  kResult,     // worker -> 0: a task's result; a frame drawn
  kFinished,   // worker -> 0: a frame range drawn
  kFailed,     // worker -> 0: a message; the worker leaves
  kDone,       // 0 -> worker: nothing more; say goodbye
  kBye,        // worker -> 0
  kPing,       // 0 -> worker: still here
  kQuit,       // 0 -> worker: the job ended (its exit code)
};

// Blocking send of bytes (small messages leave at once: MPI's eager sends).
void send(int destination, Tag tag, const std::string& bytes);
struct Message {
  int source = 0;
  Tag tag = kPing;
  std::string bytes;
};
// A message from `source` (-1: any), if one has arrived.
std::optional<Message> poll(int source = -1);

// How long a rank waiting for a message sleeps before its next look: a
// quarter of the time it has waited so far (since reset(), when something
// last happened), from 0.2 ms up to 10 ms. Open MPI's blocking probe and
// receive spin a core for as long as they wait, so a waiting rank looks with
// MPI_Iprobe and sleeps in between: idle for long, it looks 100 times a
// second; a message that comes after a wait of T is seen about T / 4 later.
// Looking more often takes CPU from the threads computing on the same core;
// sleeping as long as the wait so far lets the two sides of a round trip
// lengthen each other's waits (30 ms a round trip, measured).
class Backoff {
 public:
  std::chrono::microseconds next() const;
  void reset() { since_ = util::SteadyClock::now(); }

 private:
  util::SteadyClock::time_point since_ = util::SteadyClock::now();
};

// The next message from `source` (-1: any) within `limit`, or none.
std::optional<Message> receive(
    int source, std::chrono::duration<double> limit = std::chrono::duration<double>::max());

// A line on the worker's own standard error (its usual one is kept aside).
void workerLog(const std::string& line);

}  // namespace spp::distributed

#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

// Independent tasks (the points of a sweep, the states of a basin count)
// shared by the ranks of a job. Every rank knows the tasks from the same
// command line, so only their indices and results travel. Rank 0 deals
// them out on demand, in order, in chunks that shrink as the work runs out
// (so that the last runs, however long, leave no rank idle for long), and
// runs its own share on its threads meanwhile; a worker asks for its next
// chunk before its threads run dry.
//
// A rank that stops answering while it holds tasks (killed, hung, its node
// gone: silent for silenceLimit()) has its unfinished tasks dealt again,
// to rank 0 itself if no other is left; if it answers later, its results
// are taken as any other's. The results are the same whichever rank runs a
// task, so the output is the one-process output.
namespace spp::distributed {

struct Farm {
  std::size_t count = 0;
  // Of the inputs every rank read: a rank whose differs is refused.
  std::uint64_t fingerprint = 0;
  // Runs task i on this rank (any of its threads) and returns its result.
  std::function<std::string(std::size_t i)> run;
  // Rank 0, main thread: the result of task i, once per task, in any order.
  std::function<void(std::size_t i, const std::string& result)> accept;
  // Rank 0: task i in words, for messages ("γ = 1.5, g = 0.3, initial state 1").
  std::function<std::string(std::size_t i)> describe;
  std::string unit = "runs";
};

// Every rank calls it with the same tasks. Rank 0 returns once every task
// is accepted; a worker's process ends there (leave()) once told that all
// are. On rank 0 a stop (SIGINT, SIGTERM: mpirun's, when a rank died and the
// job ends) or a failure rethrows with what each rank held unfinished.
void runFarm(const Farm& farm, unsigned threads);

// "#3-7, #9": task indices in ranges.
std::string indexRanges(const std::vector<std::size_t>& sorted);

}  // namespace spp::distributed

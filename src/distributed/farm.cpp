#include "distributed/farm.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "distributed/peers.h"
#include "distributed/session.h"
#include "distributed/wire.h"
#include "output/io_error.h"
#include "output/progress.h"
#include "util/elapsed.h"
#include "util/exit_codes.h"
#include "util/stop.h"
#include "util/warn.h"

namespace spp::distributed {
namespace {

using Clock = util::SteadyClock;
using util::secondsSince;

// This rank's threads. Not util::WorkerPool: the main thread must never
// block on a full queue, since it is the one that answers MPI.
class LocalRunner {
 public:
  struct Finished {
    std::size_t task;
    std::string result;
    double seconds;
  };

  LocalRunner(unsigned threads, const std::function<std::string(std::size_t)>& run) : run_(run) {
    for (unsigned i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
  }
  ~LocalRunner() {
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
      queue_.clear();
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  LocalRunner(const LocalRunner&) = delete;
  LocalRunner& operator=(const LocalRunner&) = delete;

  void add(std::size_t task) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(task);
    }
    wake_.notify_one();
  }
  // Tasks queued or running.
  std::size_t pending() const {
    std::lock_guard lock(mutex_);
    return queue_.size() + running_;
  }
  // What finished since the last call; rethrows a task's failure.
  std::vector<Finished> take() {
    std::lock_guard lock(mutex_);
    if (failure_) std::rethrow_exception(failure_);
    std::vector<Finished> out;
    out.swap(finished_);
    return out;
  }
  // Until a task finishes or `wait` passes.
  void waitFor(std::chrono::microseconds wait) {
    std::unique_lock lock(mutex_);
    done_.wait_for(lock, wait, [&] { return !finished_.empty() || failure_; });
  }

 private:
  void work() {
    while (true) {
      std::size_t task;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return closing_ || !queue_.empty(); });
        if (closing_) return;
        task = queue_.front();
        queue_.pop_front();
        ++running_;
      }
      Finished f{.task = task, .result = {}, .seconds = 0};
      std::exception_ptr failure;
      const auto start = Clock::now();
      try {
        f.result = run_(task);
      } catch (...) {
        failure = std::current_exception();
      }
      f.seconds = secondsSince(start);
      {
        std::lock_guard lock(mutex_);
        --running_;
        if (failure && !failure_) failure_ = failure;
        if (!failure) finished_.push_back(std::move(f));
      }
      done_.notify_all();
    }
  }

  const std::function<std::string(std::size_t)>& run_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::deque<std::size_t> queue_;
  std::size_t running_ = 0;
  std::vector<Finished> finished_;
  std::exception_ptr failure_;
  bool closing_ = false;
  std::vector<std::thread> threads_;  // last: they stop before the rest goes
};

// A rank's part of the farm, beside what Peer says of it.
struct Share {
  bool wants = false;
  bool failed = false;  // said why it leaves: never dealt to again
  std::set<std::size_t> holding;
  // For the summary: tasks it ran first, their seconds, and (its own count,
  // sent with its goodbye) the seconds its threads all stood idle for work.
  std::size_t ran = 0;
  double busy = 0;
  double idle = 0;
};

std::string fixed(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds);
  return text;
}

class Dealer {
 public:
  Dealer(const Farm& farm, unsigned threads)
      : farm_(farm),
        threads_(threads),
        shares_(static_cast<std::size_t>(size())),
        done_(farm.count, false) {
    peers_[0].threads = threads;
  }

  void run() {
    markJobStarted();
    const auto start = Clock::now();
    for (int r = 0; r < size(); ++r) peers_[r].heard = start;
    LocalRunner local(threads_, farm_.run);
    auto lastPing = start;
    Backoff backoff;
    while (accepted_ < farm_.count) {
      util::throwIfStopped();
      bool busy = false;
      for (LocalRunner::Finished& f : local.take()) {
        busy = true;
        shares_[0].holding.erase(f.task);
        finish(0, f.task, f.result, f.seconds);
      }
      // Rank 0's own threads: a chunk in hand beyond what runs.
      while (local.pending() < 2 * threads_) {
        const std::vector<std::size_t> chunk = takeChunk(threads_);
        if (chunk.empty()) break;
        for (const std::size_t t : chunk) {
          shares_[0].holding.insert(t);
          local.add(t);
        }
      }
      while (const std::optional<Message> m = poll()) {
        busy = true;
        handle(*m);
      }
      for (int r = 1; r < size(); ++r) deal(r);
      checkSilence(start);
      if (secondsSince(lastPing) > 5) {
        lastPing = Clock::now();
        for (int r = 1; r < size(); ++r) {
          if (peers_[r].joined && !peers_[r].lost) send(r, kPing, "");
        }
      }
      // A task of rank 0's that finishes wakes it at once; a message waits
      // for the next look.
      if (busy) {
        backoff.reset();
      } else {
        local.waitFor(backoff.next());
      }
    }
    // A worker's goodbye carries its idle seconds, for the summary.
    peers_.farewell(kDone, "", std::min(30.0, silenceLimit(longest_).count()),
                    [&](const Message& m) {
                      Reader in(m.bytes);
                      if (m.tag == kBye && !in.done()) shares_[m.source].idle = in.f64();
                    });
  }

  // After a failure here: the workers leave (they would wait for work),
  // also one whose kReady was not read yet. They write nothing, so none is
  // waited for.
  void quit(int code) {
    Writer out;
    out.i64(code);
    peers_.tell(kQuit, out.bytes());
  }

  // What every rank held unfinished, for a message.
  std::string unfinished() const {
    std::string text;
    for (int r = 0; r < size(); ++r) {
      std::vector<std::size_t> held;
      for (const std::size_t t : shares_[r].holding) {
        if (!done_[t]) held.push_back(t);
      }
      if (held.empty()) continue;
      text += (text.empty() ? "" : "; ") + peers_.name(r) + " held " + std::to_string(held.size()) +
              " " + farm_.unit + " unfinished, " + indexRanges(held) + " (" +
              farm_.describe(held.front()) +
              (held.size() > 1 ? " ... " + farm_.describe(held.back()) : "") + ")";
    }
    std::size_t undealt = farm_.count - next_;
    for (const std::size_t t : again_) undealt += !done_[t];
    if (undealt > 0)
      text += (text.empty() ? "" : "; ") + std::to_string(undealt) + " " + farm_.unit +
              " not dealt yet";
    return text;
  }

  std::size_t accepted() const { return accepted_; }

  // Who ran what: for the scaling table (docs/mpi.md) and a job's log.
  std::string summary() const {
    std::string text = "spp: " + std::to_string(farm_.count) + " " + farm_.unit + " shared by " +
                       std::to_string(size()) + " ranks:";
    double busy = 0;
    std::size_t ran = 0;
    for (int r = 0; r < size(); ++r) {
      const Peer& p = peers_[r];
      const Share& s = shares_[r];
      char line[160];
      std::snprintf(line, sizeof line, "%s rank %d %zu (%u thread%s, %.2f s of runs%s)",
                    r ? "," : "", r, s.ran, p.threads, p.threads == 1 ? "" : "s", s.busy,
                    r && p.bye ? (", " + fixed(s.idle) + " s idle for work").c_str() : "");
      text += line;
      busy += s.busy;
      ran += s.ran;
    }
    char tail[160];
    std::snprintf(tail, sizeof tail,
                  "; a task %.3g s on average, %.3g s at most; rank 0 took the results in %.3g s",
                  ran ? busy / static_cast<double>(ran) : 0.0, longest_, accepting_);
    return text + tail;
  }

 private:
  void finish(int r, std::size_t task, const std::string& result, double seconds) {
    longest_ = std::max(longest_, seconds);
    busy_ += seconds;
    ++finished_;
    if (done_[task]) return;  // a task dealt again and finished twice
    Share& s = shares_[r];
    ++s.ran;
    s.busy += seconds;
    const auto start = Clock::now();
    farm_.accept(task, result);
    accepting_ += secondsSince(start);
    done_[task] = true;
    ++accepted_;
  }

  unsigned liveThreads() const {
    unsigned n = 0;
    for (int r = 0; r < size(); ++r) {
      if (peers_[r].joined && !peers_[r].lost) n += peers_[r].threads;
    }
    return std::max(1u, n);
  }

  // Tasks dealt again first, then the next ones in order: a quarter of this
  // rank's share of what is left (so the chunks shrink towards the end), at
  // most 0.2 s of its threads' work at the tasks' mean time so far (a chunk
  // lost is little lost), at least 1 and at most 64 a thread.
  std::vector<std::size_t> takeChunk(unsigned threads) {
    std::size_t left = farm_.count - next_;
    for (const std::size_t t : again_) left += !done_[t];
    const double share = static_cast<double>(left) * threads / liveThreads() / 4.0;
    const double mean = finished_ > 0 ? busy_ / static_cast<double>(finished_) : 0.0;
    const double worth = mean > 0 ? 0.2 * threads / mean : static_cast<double>(threads);
    const std::size_t size = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::min(share, worth) + 0.999), 1, 64 * threads);
    std::vector<std::size_t> chunk;
    while (chunk.size() < size && !again_.empty()) {
      const std::size_t t = again_.front();
      again_.pop_front();
      if (!done_[t]) chunk.push_back(t);
    }
    while (chunk.size() < size && next_ < farm_.count) chunk.push_back(next_++);
    return chunk;
  }

  void deal(int r) {
    Peer& p = peers_[r];
    Share& s = shares_[r];
    if (!p.joined || p.lost || s.failed || !s.wants) return;
    const std::vector<std::size_t> chunk = takeChunk(p.threads);
    if (chunk.empty()) return;
    Writer out;
    out.u64(chunk.size());
    for (const std::size_t t : chunk) {
      out.u64(t);
      s.holding.insert(t);
    }
    send(r, kWork, out.bytes());
    s.wants = false;
    // Silence counts from the deal, not from the last word before it.
    p.heard = Clock::now();
  }

  void handle(const Message& m) {
    Peer& p = peers_[m.source];
    Share& s = shares_[m.source];
    p.heard = Clock::now();
    Reader in(m.bytes);
    if (p.lost && !s.failed && m.tag != kFailed) {
      p.lost = false;
      util::warn(peers_.name(m.source) + " answers again: it gets work again");
    }
    switch (m.tag) {
      case kReady:
        peers_.admit(m, farm_.fingerprint, "other inputs");
        s.wants = true;
        break;
      case kWant:
        s.wants = true;
        break;
      case kResult: {
        for (std::size_t n = in.u64(); n > 0; --n) {
          const std::size_t task = in.u64();
          const double seconds = in.f64();
          const std::string result = in.str();
          if (task >= farm_.count) throw WireError("a task out of range");
          s.holding.erase(task);
          finish(m.source, task, result, seconds);
        }
        break;
      }
      case kFailed: {
        const std::string why = in.str();
        s.failed = true;
        lose(m.source, peers_.name(m.source) + " failed: " + why);
        break;
      }
      default:
        break;  // a late goodbye or an answer to a ping
    }
  }

  void lose(int r, const std::string& why) {
    Share& s = shares_[r];
    std::vector<std::size_t> held;
    for (const std::size_t t : s.holding) {
      if (!done_[t]) held.push_back(t);
    }
    peers_[r].lost = true;
    s.wants = false;
    s.holding.clear();
    // Dealt again before anything new: these are the oldest unfinished.
    for (auto it = held.rbegin(); it != held.rend(); ++it) again_.push_front(*it);
    util::warn(why + (held.empty()
                          ? ""
                          : "; its " + std::to_string(held.size()) + " " + farm_.unit +
                                " unfinished (" + indexRanges(held) + ") are dealt again"));
  }

  void checkSilence(Clock::time_point start) {
    const double limit = silenceLimit(longest_).count();
    for (int r = 1; r < size(); ++r) {
      Peer& p = peers_[r];
      if (p.lost) continue;
      if (!p.joined && secondsSince(start) > limit) {
        p.lost = true;
        util::warn(peers_.name(r) + " did not join within " +
                   std::to_string(static_cast<int>(limit)) + " s: the others share its part");
      } else if (p.joined && !shares_[r].holding.empty() && secondsSince(p.heard) > limit) {
        char text[64];
        std::snprintf(text, sizeof text, "%.0f s", secondsSince(p.heard));
        lose(r, peers_.name(r) + " silent for " + text + " while holding work (dead or hung)");
      }
    }
  }

  const Farm& farm_;
  unsigned threads_;
  Peers peers_;
  std::vector<Share> shares_;  // a rank's, by its number
  std::vector<bool> done_;
  std::deque<std::size_t> again_;
  std::size_t next_ = 0;
  std::size_t accepted_ = 0;
  double longest_ = 0;
  double busy_ = 0;       // seconds of every task finished, duplicates too
  double accepting_ = 0;  // rank 0 taking the results (the table rows)
  std::size_t finished_ = 0;
};

// A worker's part, until rank 0 says the work is done: the exit code.
int serveTasks(const Farm& farm, unsigned threads) {
  try {
    LocalRunner local(threads, farm.run);
    bool wanting = true;  // kReady asks for the first chunk
    double idle = 0;      // seconds with every thread waiting for work
    auto since = Clock::now();
    Backoff backoff;
    while (true) {
      if (local.pending() == 0) idle += secondsSince(since);
      since = Clock::now();
      bool busy = false;
      // What finished since the last look, in one message: at 10^6 runs the
      // messages, not the runs, would keep rank 0 busy.
      if (std::vector<LocalRunner::Finished> finished = local.take(); !finished.empty()) {
        busy = true;
        Writer out;
        out.u64(finished.size());
        for (const LocalRunner::Finished& f : finished)
          out.u64(f.task).f64(f.seconds).str(f.result);
        send(0, kResult, out.bytes());
      }
      // The next chunk is asked for while this one still has a task a
      // thread queued: the answer's round trip is hidden behind them.
      if (!wanting && local.pending() < 2 * threads) {
        send(0, kWant, "");
        wanting = true;
      }
      while (const std::optional<Message> m = poll(0)) {
        busy = true;
        Reader in(m->bytes);
        if (m->tag == kWork) {
          injectFaultOnWork();
          const std::size_t n = in.u64();
          for (std::size_t i = 0; i < n; ++i) local.add(in.u64());
          wanting = false;
        } else if (m->tag == kDone) {
          Writer bye;
          bye.f64(idle);
          send(0, kBye, bye.bytes());
          return util::kExitOk;
        } else if (m->tag == kQuit) {
          return static_cast<int>(in.i64());
        }
      }
      if (busy) {
        backoff.reset();
      } else {
        local.waitFor(backoff.next());
      }
    }
  } catch (const util::Stopped&) {
    throw;
  } catch (const std::exception& e) {
    // Rank 0 deals this rank's tasks again and the job goes on: the job's
    // exit code is rank 0's.
    Writer out;
    out.str(e.what());
    send(0, kFailed, out.bytes());
    workerLog(std::string(e.what()) + " (rank 0 deals its work again)");
    return util::kExitOk;
  }
}

// Its threads are joined before the process ends.
[[noreturn]] void serve(const Farm& farm, unsigned threads) {
  joinJob(farm.fingerprint, threads);
  leave(serveTasks(farm, threads));
}

}  // namespace

std::string indexRanges(const std::vector<std::size_t>& sorted) {
  std::string text;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1) ++j;
    text += (text.empty() ? "#" : ", #") + std::to_string(sorted[i]);
    if (j > i) text += "-" + std::to_string(sorted[j]);
    i = j + 1;
  }
  return text;
}

void runFarm(const Farm& farm, unsigned threads) {
  threads = threadsFor(threads);
  if (!isRoot()) serve(farm, threads);
  Dealer dealer(farm, threads);
  try {
    dealer.run();
    takeWholeNode();
    if (!output::Progress::quiet()) std::fprintf(stderr, "%s\n", dealer.summary().c_str());
  } catch (const util::Stopped& e) {
    dealer.quit(util::exitCodeOfSignal(e.signal()));
    throw util::Stopped(e.signal(), "after " + std::to_string(dealer.accepted()) + " of " +
                                        std::to_string(farm.count) + " " + farm.unit + "; " +
                                        dealer.unfinished());
  } catch (const output::IoError& e) {
    dealer.quit(util::kExitFailure);
    throw output::IoError(std::string(e.what()) + "; " + dealer.unfinished());
  } catch (...) {
    dealer.quit(util::kExitFailure);
    throw;
  }
}

}  // namespace spp::distributed

#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace spp::util {

// A fixed set of threads running tasks from a bounded queue: what sweeps,
// scans and the frame encoders share. A task's exception is captured and
// rethrown on the caller's thread, by the next submit() or by wait(); after a
// failure the tasks still queued are dropped (they would only add to it).
// The destructor drops what is queued, waits for what runs, and joins every
// thread, so that no path leaves a thread behind.
class WorkerPool {
 public:
  // threads 0: one a core. capacity 0: two queued tasks a thread, enough to
  // keep every thread busy while the caller prepares the next.
  explicit WorkerPool(unsigned threads = 0, std::size_t capacity = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Queues a task, waiting while the queue is full; rethrows an earlier
  // task's failure instead of queueing.
  void submit(std::function<void()> task);
  // Waits until every submitted task has run; rethrows the first failure.
  void wait();

  unsigned threads() const { return static_cast<unsigned>(workers_.size()); }
  static unsigned hardwareThreads();

 private:
  void work();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> queue_;
  std::size_t capacity_;
  std::size_t running_ = 0;
  bool closing_ = false;
  std::exception_ptr failure_;
  std::vector<std::thread> workers_;
};

// Runs body(i) for every i in [0, n), handed out in order of i to the pool's
// threads, and waits for all of them; rethrows the first failure.
void parallelFor(WorkerPool& pool, std::size_t n, const std::function<void(std::size_t)>& body);

}  // namespace spp::util

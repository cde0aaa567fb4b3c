#include "util/worker_pool.h"

#include <algorithm>

namespace spp::util {

unsigned WorkerPool::hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

WorkerPool::WorkerPool(unsigned threads, std::size_t capacity) {
  if (threads == 0) threads = hardwareThreads();
  capacity_ = capacity > 0 ? capacity : 2 * static_cast<std::size_t>(threads);
  workers_.reserve(threads);
  try {
    for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
  } catch (...) {
    // A thread that could not start: stop the ones that did.
    {
      std::lock_guard lock(mutex_);
      closing_ = true;
    }
    changed_.notify_all();
    for (std::thread& w : workers_) w.join();
    throw;
  }
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::submit(std::function<void()> task) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || failure_; });
  if (failure_) std::rethrow_exception(failure_);
  queue_.push_back(std::move(task));
  lock.unlock();
  changed_.notify_all();
}

void WorkerPool::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && running_ == 0; });
  if (failure_) std::rethrow_exception(failure_);
}

void WorkerPool::work() {
  while (true) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;
    std::function<void()> task = std::move(queue_.front());
    queue_.pop_front();
    ++running_;
    lock.unlock();
    changed_.notify_all();
    std::exception_ptr error;
    try {
      task();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    --running_;
    if (error && !failure_) {
      failure_ = error;
      queue_.clear();
    }
    lock.unlock();
    changed_.notify_all();
  }
}

void parallelFor(WorkerPool& pool, std::size_t n, const std::function<void(std::size_t)>& body) {
  // The tasks hold `body` by reference: whatever happens, wait for every
  // running one before leaving.
  std::exception_ptr submitFailure;
  try {
    for (std::size_t i = 0; i < n; ++i) pool.submit([&body, i] { body(i); });
  } catch (...) {
    submitFailure = std::current_exception();
  }
  pool.wait();
  if (submitFailure) std::rethrow_exception(submitFailure);
}

}  // namespace spp::util

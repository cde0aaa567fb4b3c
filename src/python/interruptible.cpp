#include "python/interruptible.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "util/stop.h"

namespace spp::python {
namespace {

constexpr auto kSlice = std::chrono::milliseconds(50);

bool onMainThread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

// The job's thread and the waiting thread share this; the job never touches Python.
struct Shared {
  std::mutex mutex;
  std::condition_variable done;
  bool finished = false;
  std::exception_ptr error;
  std::atomic<double> reached{0}, total{0};
  std::atomic<bool> moved{false};
};

}  // namespace

void runInterruptibly(const py::object& progress, const std::function<void(const Report&)>& job) {
  const bool watchSignals = onMainThread();
  Shared shared;
  const Report report = [&shared](double done, double total) {
    shared.reached.store(done, std::memory_order_relaxed);
    shared.total.store(total, std::memory_order_relaxed);
    shared.moved.store(true, std::memory_order_release);
  };
  std::thread worker([&] {
    std::exception_ptr error;
    try {
      job(report);
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(shared.mutex);
    shared.error = error;
    shared.finished = true;
    shared.done.notify_all();
  });
  // Waits for the job with the GIL released; true once it has finished.
  const auto waitSlice = [&](std::optional<std::chrono::milliseconds> slice) {
    const py::gil_scoped_release release;
    std::unique_lock lock(shared.mutex);
    if (!slice) {
      shared.done.wait(lock, [&] { return shared.finished; });
      return true;
    }
    return shared.done.wait_for(lock, *slice, [&] { return shared.finished; });
  };
  // What Python raised meanwhile (Ctrl-C, the callback's own error): raised
  // once the job has stopped, never while its thread still runs.
  std::optional<py::error_already_set> raised;
  bool askedToStop = false;
  const bool callProgress = !progress.is_none();
  while (!waitSlice(kSlice)) {
    if (watchSignals && !raised && PyErr_CheckSignals() != 0) {
      raised.emplace();
      util::requestStop(SIGINT);
      askedToStop = true;
      waitSlice(std::nullopt);
      break;
    }
    if (callProgress && !raised && shared.moved.exchange(false, std::memory_order_acquire)) {
      try {
        progress(shared.reached.load(std::memory_order_relaxed),
                 shared.total.load(std::memory_order_relaxed));
      } catch (py::error_already_set& e) {
        // Raised where the job is at: the job is asked to stop, as by Ctrl-C.
        raised.emplace(std::move(e));
        util::requestStop(SIGINT);
        askedToStop = true;
        waitSlice(std::nullopt);
        break;
      }
    }
  }
  {
    const py::gil_scoped_release release;
    worker.join();
  }
  if (askedToStop) util::clearStop();
  if (raised) throw std::move(*raised);
  if (shared.error) std::rethrow_exception(shared.error);
  // The last word of a job that finished between two slices.
  if (callProgress && shared.moved.load(std::memory_order_acquire))
    progress(shared.reached.load(std::memory_order_relaxed),
             shared.total.load(std::memory_order_relaxed));
}

}  // namespace spp::python

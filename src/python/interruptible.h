#pragma once

#include <functional>

#include "python/bindings.h"

namespace spp::python {

// What a job says of how far it got: (done, total), in its own units (time,
// runs, frames). Safe to call from any thread, as often as it likes.
using Report = std::function<void(double done, double total)>;

// Runs `job` on a thread of its own with the GIL released, so that other
// Python threads run meanwhile (two sweeps at once). The calling thread
// waits in slices of 50 ms; between them it takes the GIL to call
// `progress(done, total)` where one is given (not None) and, on the main
// thread, to let Python handle its signals: a Ctrl-C there asks the job to
// stop (util::requestStop, as spp's own handler would), waits for it to
// unwind (its files removed or left whole) and raises KeyboardInterrupt.
// The job's exception is rethrown on the calling thread.
void runInterruptibly(const py::object& progress, const std::function<void(const Report&)>& job);

}  // namespace spp::python

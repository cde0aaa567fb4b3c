#include <pybind11/numpy.h>

#include <array>
#include <cmath>
#include <memory>

#include "python/bindings.h"
#include "python/interruptible.h"
#include "python/scene_handle.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "simulation/run.h"

// spp.simulate: the samples of `spp simulate --csv`, one numpy array a column,
// each a view of the vector the run filled (no copy: a capsule owns them).
namespace spp::python {
namespace {

constexpr std::array<const char*, 12> kColumns{"t",   "x", "y",   "v1", "v2",    "S11",
                                               "S12", "v", "phi", "s",  "theta", "psi"};

struct Columns {
  std::array<std::vector<double>, kColumns.size()> data;

  void reserve(std::size_t n) {
    for (auto& c : data) c.reserve(n);
  }
  // In the CSV writer's order (output/csv_writer.cpp).
  void add(const simulation::Sample& s) {
    const double values[] = {s.t,   s.x,       s.y,         s.v1,      s.v2,          s.s11,
                             s.s12, s.polar.v, s.polar.phi, s.polar.s, s.polar.theta, s.polar.psi};
    for (std::size_t i = 0; i < data.size(); ++i) data[i].push_back(values[i]);
  }
};

py::dict simulate(const SceneHandle& h, double every, const py::object& progress) {
  // The checks of `spp simulate`, naming the argument instead of --every.
  if (!(every > 0.0) || !std::isfinite(every))
    throw scene::InputError({.origin = "every"}, "", "must be a finite number > 0");
  const simulation::TimeSettings& time = h.scene.run.time;
  if (!(time.duration / every <= scene::kMaxCsvRows)) {
    throw scene::InputError(h.scene.where("time.duration"), "time.duration",
                            "every = " + std::to_string(every) + " gives more than 1e9 samples");
  }
  auto columns = std::make_unique<Columns>();
  columns->reserve(static_cast<std::size_t>(time.duration / every) + 2);
  runInterruptibly(progress, [&](const Report& report) {
    const double end = simulation::endTime(h.scene.run);
    simulation::RunCallbacks callbacks;
    callbacks.onSample = [&](const simulation::Sample& s) { columns->add(s); };
    callbacks.onProgress = [&](double t) { report(t, end); };
    simulation::run(h.scene.run, every, callbacks);
  });
  Columns* owned = columns.release();
  const py::capsule owner(owned, [](void* p) { delete static_cast<Columns*>(p); });
  py::dict out;
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    std::vector<double>& c = owned->data[i];
    py::array_t<double> column({static_cast<py::ssize_t>(c.size())},
                               {static_cast<py::ssize_t>(sizeof(double))}, c.data(), owner);
    out[kColumns[i]] = column;
  }
  return out;
}

}  // namespace

void bindSimulate(py::module_& m) {
  m.def("simulate", &simulate, py::arg("scene"), py::arg("every"), py::arg("progress"));
}

}  // namespace spp::python

#include "built_for.h"
#include "python/bindings.h"

// spp._core: the compiled half of `import spp`. The package's __init__.py
// turns Python values into scene overrides and JSON text into dicts; what
// runs is the pipeline the command line runs.
PYBIND11_MODULE(_core, m) {
  m.doc() = "spp's pipeline (scenes, runs, classifications, sweeps, renders) for Python";
  m.attr("built_for") = SPP_PYTHON_BUILT_FOR;
  spp::python::bindErrors(m);
  spp::python::bindScene(m);
  spp::python::bindSimulate(m);
  spp::python::bindAnalysis(m);
  spp::python::bindSweep(m);
  spp::python::bindRender(m);
}

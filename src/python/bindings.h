#pragma once

#include <pybind11/pybind11.h>

// The parts of the spp module, one file each; module.cpp calls them in order
// (the exceptions first: the others' docstrings name them).
namespace spp::python {

namespace py = pybind11;

void bindErrors(py::module_& m);
void bindScene(py::module_& m);
void bindSimulate(py::module_& m);
void bindAnalysis(py::module_& m);
void bindSweep(py::module_& m);
void bindRender(py::module_& m);

}  // namespace spp::python

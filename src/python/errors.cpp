#include <pybind11/stl.h>

#include <cmath>

#include "output/io_error.h"
#include "python/bindings.h"
#include "render/render_error.h"
#include "scene/input_error.h"
#include "simulation/run.h"
#include "util/stop.h"

// spp's failures as the Python exceptions a script catches: bad input is a
// ValueError (spp.InputError, with where and which key), a blown-up run is
// spp.NumericalFailure (with its time and state), a stop is KeyboardInterrupt.
namespace spp::python {

void bindErrors(py::module_& m) {
  // Made once and kept for the interpreter's life, as pybind11 does its own.
  static py::handle inputError =
      py::exception<scene::InputError>(m, "InputError", PyExc_ValueError).release();
  static py::handle numericalFailure =
      py::exception<simulation::SimulationFailure>(m, "NumericalFailure", PyExc_RuntimeError)
          .release();
  py::setattr(inputError, "__doc__",
              py::str("Invalid input: spp's one-line message (where, which key, what), as "
                      "the command line prints it. Attributes: origin, line, column, key, "
                      "message."));
  py::setattr(numericalFailure, "__doc__",
              py::str("The state blew up or the equations became singular. Attributes: time "
                      "(nan where not known) and state (a dict by variable name)."));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scene::InputError& e) {
      py::object error = inputError(e.what());
      error.attr("origin") = e.where().origin;
      error.attr("line") = e.where().line;
      error.attr("column") = e.where().column;
      error.attr("key") = e.key();
      error.attr("message") = e.message();
      PyErr_SetObject(inputError.ptr(), error.ptr());
    } catch (const simulation::SimulationFailure& e) {
      py::object error = numericalFailure(e.what());
      error.attr("time") = e.time();
      py::dict state;
      for (const auto& [name, value] : e.state()) state[py::str(name)] = value;
      error.attr("state") = state;
      PyErr_SetObject(numericalFailure.ptr(), error.ptr());
    } catch (const util::Stopped& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const output::OutputConflict& e) {
      PyErr_SetString(PyExc_FileExistsError, e.what());
    } catch (const output::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const render::RenderError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("render error: ") + e.what()).c_str());
    }
  });
}

}  // namespace spp::python

// _flock2: the compiled half of the Python module flock2 (python/flock2/ is the other).
#include <chrono>

#include "bindings.hpp"
#include "flock2/scene/scene_loader.hpp"
#include "flock2/version.hpp"

namespace flock2::python {

void stepReleasingGil(SceneRun& run, long steps) {
  run.checkStep(steps);
  using Clock = std::chrono::steady_clock;
  py::gil_scoped_release release;
  auto checked = Clock::now();
  for (long k = 0; k < steps; ++k) {
    run.step(1);
    if (Clock::now() - checked > std::chrono::milliseconds(100)) {
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      checked = Clock::now();
    }
  }
}

py::array readOnlyView(const double* data, std::size_t count, std::size_t columns,
                       std::size_t stride, py::handle owner) {
  py::array a(py::dtype::of<double>(), {py::ssize_t(count), py::ssize_t(columns)},
              {py::ssize_t(stride), py::ssize_t(sizeof(double))}, data, owner);
  makeReadOnly(a);
  return a;
}

void makeReadOnly(py::array& a) {
  a.attr("flags").attr("writeable") = false;
}

void bindErrors(py::module_& m) {
  static py::exception<SceneError> scene_error(m, "SceneError", PyExc_ValueError);
  static py::exception<NonFiniteError> non_finite(m, "NonFiniteError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      // The CLI's text (file:line:column: [table] key: ...), one message a line, and the list.
      py::list messages;
      for (const std::string& line : e.messages()) messages.append(line);
      py::object error = py::reinterpret_borrow<py::object>(scene_error.ptr())(py::str(e.what()));
      py::setattr(error, "messages", messages);
      PyErr_SetObject(scene_error.ptr(), error.ptr());
    } catch (const NonFiniteError& e) {
      PyErr_SetString(non_finite.ptr(), e.what());
    } catch (const std::out_of_range& e) {  // past the recorded end: a bad argument
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::logic_error& e) {  // stepping a finished run
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace flock2::python

PYBIND11_MODULE(_flock2, m) {
  namespace p = flock2::python;
  m.doc() = "The compiled part of flock2; use the flock2 package, which documents the API.";
  m.attr("__version__") = flock2::kVersion;
  m.attr("commit") = flock2::commitId();
  p::bindErrors(m);
  p::bindScene(m);
  p::bindSimulation(m);
  p::bindTrajectory(m);
  p::bindAnalysis(m);
  p::bindRun(m);
}

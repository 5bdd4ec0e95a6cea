#pragma once
// The parts of the _flock2 extension module (one source each) and what they share. The
// documented Python API is the flock2 package (python/flock2/), which wraps these.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "flock2/run/scene_run.hpp"

namespace flock2::python {

namespace py = pybind11;

void bindErrors(py::module_& m);      // SceneError, NonFiniteError
void bindScene(py::module_& m);       // Scene, load_scene
void bindSimulation(py::module_& m);  // Simulation
void bindTrajectory(py::module_& m);  // reading trajectory.h5 and trajectory.csv
void bindAnalysis(py::module_& m);    // field observables, flock metrics, spectrum, events
void bindRun(py::module_& m);         // run: what `flock2 run` does

/// Flies `steps` steps of `run` with the GIL released, taking it back about every 0.1 s of
/// wall time to let Python handle signals: Ctrl-C raises KeyboardInterrupt between two steps
/// (the run stays consistent and can be stepped on or finished). Throws what SceneRun::step
/// throws, before flying anything where it can (SceneRun::checkStep).
void stepReleasingGil(SceneRun& run, long steps);

/// A read-only NumPy view of `count` x `columns` doubles at `data` (row stride `stride` bytes)
/// that keeps `owner` alive.
py::array readOnlyView(const double* data, std::size_t count, std::size_t columns,
                       std::size_t stride, py::handle owner);

/// A run's RunResult as a dict (steps, interrupted, wall_s, ..., energy: {P_mech_W, ...}).
py::dict resultDict(const RunResult& r);

/// Makes an array read-only (NumPy's WRITEABLE flag off).
void makeReadOnly(py::array& a);

}  // namespace flock2::python

// The Python module's parts: each Bind* adds one group of functions to the
// extension module `_cmotion` (the `cmotion` package wraps them).
#pragma once

#include <functional>

#include <pybind11/pybind11.h>

namespace cmotion::py_module {

namespace py = pybind11;

/// synth and write (frames to a folder or video as the CLI writes them).
void BindSynth(py::module_& m);
/// correspond, manifold, evaluate.
void BindAnalysis(py::module_& m);
/// silhouettes.
void BindSilhouettes(py::module_& m);
/// animate, animate_frames.
void BindAnimate(py::module_& m);
/// repair.
void BindRepair(py::module_& m);

/// `callback` (None, or a callable(done, total)) as a progress function the
/// library may call from any thread without the GIL: it takes the GIL, and a
/// KeyboardInterrupt or an exception the callback raises stops the run.
/// `callback` must outlive the library call (it is borrowed).
std::function<void(int, int)> ProgressOf(const py::object& callback);

}  // namespace cmotion::py_module

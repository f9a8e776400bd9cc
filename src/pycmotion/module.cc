// `import cmotion`: the library's animate, repair and analysis functions
// on numpy arrays (the extension module `_cmotion`; src/pycmotion/cmotion/
// is the package around it).
#include <malloc.h>

#include <pybind11/pybind11.h>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "bindings.h"
#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/version.h"

namespace cmotion::py_module {
namespace {

// An InputError as the CLI's one line: a missing file as FileNotFoundError,
// any other bad input as ValueError.
void TranslateErrors(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const InputError& e) {
    const bool missing = e.problem() == "no such file" || e.problem() == "does not exist";
    PyErr_SetString(missing ? PyExc_FileNotFoundError : PyExc_ValueError, e.what());
  } catch (const cv::Exception& e) {
    PyErr_SetString(PyExc_ValueError, ("OpenCV: " + e.err).c_str());
  } catch (const CheckError& e) {
    PyErr_SetString(PyExc_RuntimeError, (std::string("internal error: ") + e.what()).c_str());
  }
}

}  // namespace

std::function<void(int, int)> ProgressOf(const py::object& callback) {
  if (callback.is_none()) return {};
  PyObject* borrowed = callback.ptr();
  return [borrowed](int done, int total) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    const py::handle callable(borrowed);
    callable(done, total);
  };
}

}  // namespace cmotion::py_module

PYBIND11_MODULE(_cmotion, m) {
  namespace pm = cmotion::py_module;
  m.doc() = "cmotion's library on numpy arrays (use the cmotion package around it)";
  // As the command line sets them (exe/cmotion.cc): large temporaries kept
  // in the heap rather than fresh mappings, and OpenCV's own log silent.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  pybind11::register_exception_translator(pm::TranslateErrors);
  m.attr("__version__") = CMOTION_VERSION;
  pm::BindSynth(m);
  pm::BindAnalysis(m);
  pm::BindSilhouettes(m);
  pm::BindAnimate(m);
  pm::BindRepair(m);
}

// The compiled core of the Python module `cac` (cac._cac): one bind_* function per binding file,
// and the mapping of the library's errors to Python's (UsageError -> ValueError, RuntimeFailure
// -> RuntimeError), so Python sees the CLI's one-line messages.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cac/base/data_dir.h"
#include "cac/base/error.h"

namespace py = pybind11;

PYBIND11_MODULE(_cac, m) {
  m.doc() = "cac: the Bullet cart-pole and the connectionist actor-critic (compiled core)";
  // CMake's project version, as `cac --version` prints it.
  m.attr("__version__") = CAC_VERSION;
  // The run-time data folder (presets/ inside), as the binary finds it: CAC_DATA_DIR, else
  // share/cac beside the installed module, else the source tree (base/data_dir.h).
  m.def("data_dir", [] { return cac::data_dir().string(); });
  // By value: pybind11 takes a plain `void (*)(std::exception_ptr)`.
  // NOLINTNEXTLINE(performance-unnecessary-value-param)
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cac::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const cac::RuntimeFailure& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  cac::python::bind_env(m);
  cac::python::bind_vector(m);
  cac::python::bind_agent(m);
  cac::python::bind_experiments(m);
  cac::python::bind_render(m);
  cac::python::bind_rbf(m);
}

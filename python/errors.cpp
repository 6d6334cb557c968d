// How C++ errors reach Python: pybind11 already maps std::invalid_argument to ValueError,
// std::out_of_range to IndexError and other std::exception to RuntimeError. The project's own
// error types carry the file and reason of a bad config or checkpoint (ValueError: the input is
// wrong) or of a failed write (OSError).
#include "idl/files/config_loader.hpp"
#include "idl/files/file_write.hpp"
#include "learner/checkpoint_error.hpp"
#include "python/bindings.hpp"

namespace swarm::python {

void BindErrors(py::module_& /*m*/) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const runfiles::ConfigError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const learner::CheckpointError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const runfiles::WriteError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
}

}  // namespace swarm::python

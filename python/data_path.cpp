// The project's data-path rule (cli/data_path.hpp) for Python: bnl_swarm.data_path applies the
// rule the C++ programs apply, from the folder they run from, so both find the same file.
#include "cli/data_path.hpp"
#include "python/bindings.hpp"

namespace swarm::python {

void BindDataPath(py::module_& m) {
  m.def("project_data_folders", &cli::ProjectDataFolders, py::arg("exe_dir"),
        "The folders a relative project path is looked up in, in order, for programs in exe_dir "
        "(cli/data_path.hpp).");
  m.def("resolve_data_path",
        py::overload_cast<const std::filesystem::path&, const std::filesystem::path&>(
            &cli::ResolveDataPath),
        py::arg("path"), py::arg("exe_dir"),
        "path itself when it exists or is absolute; else the first of project_data_folders(exe_dir) "
        "that holds it; else path unchanged.");
}

}  // namespace swarm::python

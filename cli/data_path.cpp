#include "cli/data_path.hpp"

#include <system_error>

namespace swarm::cli {

namespace fs = std::filesystem;

fs::path ExecutableDir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

std::vector<fs::path> ProjectDataFolders(const fs::path& exe_dir) {
  // The install prefix first: an installed bin/../.. is an arbitrary folder (/ for /usr/bin).
  return {exe_dir / ".." / "share" / "bnl-swarm", exe_dir / ".." / ".."};
}

fs::path FindProjectFile(const fs::path& relative, const fs::path& exe_dir) {
  std::error_code ec;
  for (const fs::path& folder : ProjectDataFolders(exe_dir)) {
    const fs::path candidate = folder / relative;
    if (fs::exists(candidate, ec)) return candidate.lexically_normal();
  }
  return {};
}

fs::path ResolveDataPath(const fs::path& path, const fs::path& exe_dir) {
  std::error_code ec;
  if (path.empty() || path.is_absolute() || fs::exists(path, ec)) return path;
  const fs::path found = FindProjectFile(path, exe_dir);
  return found.empty() ? path : found;
}

fs::path ResolveDataPath(const fs::path& path) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? path : ResolveDataPath(path, exe.parent_path());
}

}  // namespace swarm::cli

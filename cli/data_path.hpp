#pragma once
/// Where the programs find the project's own files (configs/, models/, data/, tools/) when the
/// user names them relative to the source tree, from any folder: a build tree
/// (<source>/<build>/bin/PROGRAM) or an install prefix (<prefix>/bin/PROGRAM with the files in
/// <prefix>/share/bnl-swarm/, cmake/install.cmake). One rule, shared by `swarm` (configs,
/// checkpoints), `bnl-bench` (the Mushroom dataset) and the plot scripts both run.

#include <filesystem>
#include <vector>

namespace swarm::cli {

/// The rule in words, for --help texts.
inline constexpr const char* kDataPathRule =
    "a relative path that does not exist in the current folder is looked up in the install "
    "prefix's share/bnl-swarm/, then in the source tree of the build";

/// The folder of the running executable (/proc/self/exe). Throws
/// std::filesystem::filesystem_error when /proc is not readable.
std::filesystem::path ExecutableDir();

/// The folders a relative project path is looked up in, in order, for an executable in
/// `exe_dir`: exe_dir/../share/bnl-swarm (an install prefix), then exe_dir/../.. (the source
/// tree holding a build folder). They need not exist.
std::vector<std::filesystem::path> ProjectDataFolders(const std::filesystem::path& exe_dir);

/// The file or folder `relative` (e.g. "tools/plot_trajectories.py") in the first of
/// ProjectDataFolders(exe_dir) that holds it, lexically normalised; empty when none does. The
/// current folder is not searched (the programs' own scripts, not the user's). Never throws.
std::filesystem::path FindProjectFile(const std::filesystem::path& relative,
                                      const std::filesystem::path& exe_dir);

/// `path` itself when it exists or is absolute or empty; else FindProjectFile(path, exe_dir)
/// when that finds it; else `path` unchanged (so that the
/// caller's "cannot read" names what the user typed). Never throws.
std::filesystem::path ResolveDataPath(const std::filesystem::path& path,
                                      const std::filesystem::path& exe_dir);

/// ResolveDataPath for the running executable (its ExecutableDir(); `path` unchanged when that
/// cannot be read).
std::filesystem::path ResolveDataPath(const std::filesystem::path& path);

}  // namespace swarm::cli

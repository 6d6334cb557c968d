#include "bench/bnl_bench/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "cli/data_path.hpp"

extern char** environ;

namespace swarm::bench {
namespace {

namespace fs = std::filesystem;

// Runs argv to completion with stdout and stderr appended to `log`; returns the exit status
// (-1 if it could not start or did not exit normally).
int RunLogged(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

}  // namespace

bool PlotRun(const std::string& script, const fs::path& out_dir) {
  const fs::path python = "/usr/bin/python3";
  const fs::path found = cli::FindProjectFile(fs::path("tools") / script, cli::ExecutableDir());
  const fs::path log = out_dir / "plot.log";
  if (!fs::exists(python) || found.empty()) {
    std::fprintf(stderr, "bnl-bench: no plot (%s or tools/%s missing)\n", python.c_str(),
                 script.c_str());
    std::ofstream(log, std::ios::app) << "plot skipped: " << python.string() << " or tools/"
                                      << script << " missing\n";
    return false;
  }
  if (RunLogged({python.string(), "-c", "import matplotlib"}, log) != 0) {
    std::fprintf(stderr, "bnl-bench: no plot (matplotlib is not importable by %s)\n",
                 python.c_str());
    std::ofstream(log, std::ios::app) << "plot skipped: matplotlib is not importable by "
                                      << python.string() << "\n";
    return false;
  }
  if (RunLogged({python.string(), fs::canonical(found).string(), out_dir.string()}, log) != 0) {
    std::fprintf(stderr, "bnl-bench: plotting failed, see %s\n", log.c_str());
    return false;
  }
  return true;
}

}  // namespace swarm::bench

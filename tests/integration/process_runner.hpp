#pragma once
/// Test helper: runs a command with a time limit and captures its output.

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swarm::integration {

struct ProcessResult {
  int exit_code{-1};   ///< exit status, or -signal, or -1000 on timeout (the process is killed)
  std::string output;  ///< stdout and stderr interleaved
};

/// A started process whose output goes to a temporary file.
class Process {
 public:
  explicit Process(const std::vector<std::string>& argv);
  ~Process();  ///< kills (SIGKILL) and reaps it if still running
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  pid_t pid() const { return pid_; }
  /// Waits at most `timeout`; kills the process on timeout.
  ProcessResult Wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_{-1};
  bool reaped_{false};
  std::string output_path_;
};

/// Runs to completion (bounded by `timeout`).
ProcessResult RunProcess(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

/// Pids of the direct children of `parent` whose command line contains every one of `words`.
std::vector<pid_t> ChildPids(pid_t parent, const std::vector<std::string>& words);

/// Whole file as a string ("" if missing).
std::string ReadFile(const std::string& path);

/// A JSON file parsed (a failed expectation and null if missing or empty).
nlohmann::json ReadJson(const std::string& path);

/// A fresh empty directory under the system temp dir, named bnl-<tag>-XXXXXX. The caller removes
/// it; TempDir below does that itself.
std::string MakeTempDir(const std::string& tag);

/// A fresh empty directory (MakeTempDir) that is removed with all it holds when the object goes,
/// so a test that keeps nothing after it ends leaves nothing in /tmp, passed or failed.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) : path_(MakeTempDir(tag)) {}
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Waits until `file` holds `text`; a failed assertion after `timeout`.
void WaitForText(const std::string& file, const std::string& text,
                 std::chrono::milliseconds timeout);

/// The DDS domain and run id of a running run, from its world's log ("world: domain D, run R,").
struct RunIds {
  int domain{-1};
  std::uint64_t run_id{0};
};
/// Waits until the world of the run in `run_dir` logged them; domain -1 after `timeout`.
RunIds WaitForRunIds(const std::string& run_dir, std::chrono::milliseconds timeout);

}  // namespace swarm::integration

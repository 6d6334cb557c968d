// A run on a disk that fills up (issue 21): every write fails loudly. Each test mounts a small
// tmpfs of its own on a fresh folder (the tests run as root; a machine that refuses the mount
// fails the test, it does not pass it) and runs `swarm run` into it until the disk is full. The
// run must end non-zero with the system's words ("No space left on device") in its own output,
// not only in a log on that disk, leave no partial row in any CSV file, and leave metrics.json of
// the finished episodes when it fits (else say why not); a learning run must never end well
// without its checkpoints.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/mount.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";
const std::string kNoSpace = std::strerror(ENOSPC);  // "No space left on device"

// A tmpfs of `kib` KiB mounted on a fresh temporary folder for the test's lifetime; unmounted
// and removed at the end, a failed test included.
class SmallDisk {
 public:
  explicit SmallDisk(int kib) {
    std::string tmpl = (fs::temp_directory_path() / "bnl-disk-full-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) {
      error_ = std::string("mkdtemp: ") + std::strerror(errno);
      return;
    }
    path_ = tmpl;
    const std::string options = "size=" + std::to_string(kib) + "k,mode=0755";
    if (mount("tmpfs", path_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0) {
      error_ = "cannot mount a " + std::to_string(kib) + " KiB tmpfs on " + path_.string() + ": " +
               std::strerror(errno) +
               " (this test needs root, or CAP_SYS_ADMIN, to fill a disk of its own)";
      return;
    }
    mounted_ = true;
  }
  ~SmallDisk() {
    if (mounted_) umount2(path_.c_str(), MNT_DETACH);
    if (!path_.empty()) fs::remove_all(path_);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  /// Empty when mounted; else why not.
  const std::string& Error() const { return error_; }
  std::string Path() const { return path_.string(); }

 private:
  fs::path path_;
  bool mounted_{false};
  std::string error_;
};

// formation_no_obstacles with a learned policy and a small, fast learner that checkpoints after
// every 2 episodes and waits at most 2 s for a missing robot's experience.
std::string LearningConfig(const std::string& dir) {
  std::string text = ReadFile(kSmall);
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: bnl-ids");
  text +=
      "learning:\n  hidden_sizes: [32, 32]\n  batch_size: 32\n  learning_starts: 50\n"
      "  replay_capacity: 5000\n  refit_samples: 2000\n  publish_every_episodes: 1\n"
      "  checkpoint_every_episodes: 2\n  sync_timeout_s: 2\n";
  const std::string path = dir + "/learn.yaml";
  std::ofstream(path) << text;
  return path;
}

// Every CSV file of the run folder ends in a whole row with as many cells as its header, and
// trajectories.csv holds rows of committed episodes (those in episodes.csv) only.
void ExpectNoPartialRows(const std::string& run) {
  std::set<std::string> committed;
  for (const std::string name :
       {"episodes.csv", "trajectories.csv", "decisions.csv", "logs/episode_times.csv"}) {
    const std::string path = run + "/" + name;
    if (!fs::exists(path)) continue;
    const std::string text = ReadFile(path);
    if (text.empty()) continue;
    EXPECT_EQ(text.back(), '\n') << path << " ends in a partial row";
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    const auto cells = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
    const auto header_cells = cells(line);
    while (std::getline(in, line)) {
      EXPECT_EQ(cells(line), header_cells) << path << ": row '" << line << "'";
      const std::string episode = line.substr(0, line.find(','));
      if (name == "episodes.csv") committed.insert(episode);
      if (name == "trajectories.csv") {
        EXPECT_TRUE(committed.count(episode) == 1)
            << path << " holds rows of episode " << episode << ", which episodes.csv lacks";
      }
    }
  }
}

// The run fails with the reason in its output; no partial row stays.
void ExpectLoudFailure(const ProcessResult& r, const std::string& run) {
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.exit_code, -1000) << "timed out: " << r.output;
  EXPECT_NE(r.output.find(kNoSpace), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot write " + run), std::string::npos) << r.output;
  ExpectNoPartialRows(run);
  // metrics.json of the finished episodes when its small write fitted, else the reason why not.
  if (fs::exists(run + "/metrics.json")) {
    const nlohmann::json m = ReadJson(run + "/metrics.json");
    EXPECT_TRUE(m["failure"].is_string()) << m.dump();
    std::istringstream rows(ReadFile(run + "/episodes.csv"));
    std::string line;
    int episodes = -1;  // the header
    while (std::getline(rows, line)) ++episodes;
    EXPECT_EQ(m["episodes"].get<int>(), std::max(episodes, 0)) << m.dump();
  } else {
    EXPECT_NE(r.output.find("metrics.json not written: cannot write " + run +
                            "/metrics.json: " + kNoSpace),
              std::string::npos)
        << r.output;
  }
}

// 192 KiB hold the config, the logs and about two episodes of trajectories (4 robots, ~150
// ticks: ~50 KB each); the run asks for 40.
TEST(SwarmDiskFull, ScriptedRunOverDdsFailsWithTheReasonAndNoPartialRow) {
  const SmallDisk disk(192);
  ASSERT_TRUE(disk.Error().empty()) << disk.Error();
  const std::string run = disk.Path() + "/run";
  const ProcessResult r = RunProcess({kSwarm, "run", kSmall, "--out", run, "--progress", "off",
                                      "--episodes", "40", "--policy", "scripted"},
                                     seconds(120));
  ExpectLoudFailure(r, run);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  // The world was restarted once into the full disk, not three times.
  EXPECT_NE(r.output.find("world could not write its results"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("after 1 restart;"), std::string::npos) << r.output;
}

TEST(SwarmDiskFull, ScriptedRunInProcessFailsWithTheReasonAndNoPartialRow) {
  const SmallDisk disk(192);
  ASSERT_TRUE(disk.Error().empty()) << disk.Error();
  const std::string run = disk.Path() + "/run";
  const ProcessResult r =
      RunProcess({kSwarm, "run", kSmall, "--out", run, "--progress", "off", "--episodes", "40",
                  "--policy", "scripted", "--transport", "inproc"},
                 seconds(60));
  ExpectLoudFailure(r, run);
  EXPECT_EQ(r.exit_code, 1) << r.output;
}

// 1 MiB holds a few episodes but not the learner's checkpoints (its replay buffer alone is
// larger): the run must not end well, as it did before issue 21 with checkpoints/ empty.
void ExpectLearningRunFailsWithoutItsCheckpoints(const std::string& transport) {
  const SmallDisk disk(1024);
  ASSERT_TRUE(disk.Error().empty()) << disk.Error();
  const std::string config_dir = MakeTempDir("disk-full-config");
  const std::string run = disk.Path() + "/run";
  const ProcessResult r =
      RunProcess({kSwarm, "run", LearningConfig(config_dir), "--out", run, "--progress", "off",
                  "--episodes", "6", "--transport", transport},
                 seconds(180));
  fs::remove_all(config_dir);
  ExpectLoudFailure(r, run);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("checkpoint"), std::string::npos) << r.output;
}

TEST(SwarmDiskFull, LearningRunOverDdsNeverEndsWellWithoutItsCheckpoints) {
  ExpectLearningRunFailsWithoutItsCheckpoints("dds");
}

TEST(SwarmDiskFull, LearningRunInProcessNeverEndsWellWithoutItsCheckpoints) {
  ExpectLearningRunFailsWithoutItsCheckpoints("inproc");
}

}  // namespace
}  // namespace swarm::integration

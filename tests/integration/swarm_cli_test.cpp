// `swarm` refuses bad command-line values and run folders before it creates or starts anything
// (issue 8): exit 2, one line naming the option and the problem, no run folder written, no
// process started. A folder in use by another run is refused naming the holder's pid, even with
// --force; --force overwrites a folder that holds an earlier run.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";
const std::string kShipped = std::string(BNL_SOURCE_DIR) + "/models/bnl_ids_formation.ckpt";

// The refusal contract: exit 2 and exactly one line that contains every one of `words`.
void ExpectRefused(const ProcessResult& r, const std::vector<std::string>& words,
                   const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << ": " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << what << ": " << r.output;
  EXPECT_TRUE(!r.output.empty() && r.output.back() == '\n') << what << ": " << r.output;
  for (const std::string& w : words) {
    EXPECT_NE(r.output.find(w), std::string::npos) << what << ": '" << w << "' not in " << r.output;
  }
}

// Every path under `dir` (recursively), relative to it.
std::set<std::string> Listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    names.insert(fs::relative(e.path(), dir).string());
  }
  return names;
}

std::size_t Occurrences(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(SwarmCli, BadValuesAndFoldersExitTwoWithOneLineAndCreateNothing) {
  const std::string dir = MakeTempDir("cli-values");
  const std::string fresh = dir + "/fresh";  // must still not exist after every refusal

  // --out "": from a folder of its own, which must stay empty.
  const std::string cwd = dir + "/cwd";
  fs::create_directories(cwd);
  const ProcessResult empty_out = RunProcess(
      {"/bin/sh", "-c",
       "cd '" + cwd + "' && exec '" + kSwarm + "' run '" + kSmall + "' --out '' --progress off"},
      seconds(60));
  ExpectRefused(empty_out, {"--out", "empty"}, "--out ''");
  EXPECT_TRUE(fs::is_empty(cwd)) << "something was written into the current folder";

  // --out naming a regular file, or a path below one.
  const std::string file = dir + "/a_file";
  std::ofstream(file) << "keep\n";
  ExpectRefused(Swarm({"run", kSmall, "--out", file}), {"--out", "not a folder"}, "--out FILE");
  ExpectRefused(Swarm({"run", kSmall, "--out", file + "/run"}), {"--out", "not a folder"},
                "--out FILE/run");
  EXPECT_EQ(ReadFile(file), "keep\n");

  // --seed: negative, not a number, too large; --episodes: negative, zero, not a number.
  for (const std::string seed : {"-1", "abc", "18446744073709551616"}) {
    ExpectRefused(Swarm({"run", kSmall, "--out", fresh, "--seed", seed}), {"--seed", seed},
                  "run --seed " + seed);
    ExpectRefused(
        Swarm({"eval", kSmall, "--checkpoint", kShipped, "--out", fresh, "--seed", seed}),
        {"--seed", seed}, "eval --seed " + seed);
  }
  for (const std::string episodes : {"-3", "0", "many"}) {
    ExpectRefused(Swarm({"run", kSmall, "--out", fresh, "--episodes", episodes}), {"--episodes"},
                  "--episodes " + episodes);
  }
  EXPECT_FALSE(fs::exists(fresh)) << "a refused run created its folder";

  // A folder holding an earlier run (and a file of the user's): refused without --force...
  const std::string earlier = dir + "/earlier";
  fs::create_directories(earlier + "/logs");
  std::ofstream(earlier + "/config.yaml") << "stale\n";
  std::ofstream(earlier + "/logs/world.log") << "stale\n";
  std::ofstream(earlier + "/notes.txt") << "mine\n";
  const std::set<std::string> before = Listing(earlier);
  ExpectRefused(Swarm({"run", kSmall, "--out", earlier}), {"--out", "not empty", "--force"},
                "non-empty --out");
  ExpectRefused(Swarm({"eval", kSmall, "--checkpoint", kShipped, "--out", earlier}),
                {"--out", "not empty", "--force"}, "eval into a non-empty --out");
  EXPECT_EQ(Listing(earlier), before) << "a refused run wrote into the folder";

  // ...and overwritten with it: the earlier run's outputs are replaced, the user's file stays.
  const ProcessResult forced = Swarm(
      {"run", kSmall, "--out", earlier, "--force", "--episodes", "1", "--transport", "inproc"});
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(ReadJson(earlier + "/metrics.json")["episodes"], 1);
  EXPECT_NE(ReadFile(earlier + "/config.yaml"), "stale\n");
  EXPECT_FALSE(fs::exists(earlier + "/logs/world.log"));
  EXPECT_EQ(ReadFile(earlier + "/notes.txt"), "mine\n");
  fs::remove_all(dir);
}

TEST(SwarmCli, FolderInUseIsRefusedNamingTheHolderEvenWithForce) {
  const std::string out = MakeTempDir("cli-busy");
  Process first({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "100000"});
  const std::string world_log = out + "/logs/world.log";
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  while (ReadFile(world_log).find("matched and ready") == std::string::npos) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "world never became ready";
    std::this_thread::sleep_for(milliseconds(50));
  }
  const std::string holder = std::to_string(first.pid());
  EXPECT_EQ(ReadFile(out + "/.swarm.lock"), holder + "\n");
  const std::string config = ReadFile(out + "/config.yaml");
  std::vector<pid_t> children = ChildPids(first.pid(), {"swarm-"});
  std::sort(children.begin(), children.end());
  EXPECT_EQ(children.size(), 5u);  // world + 4 agents

  const std::vector<std::vector<std::string>> second_runs = {
      {"run", kSmall, "--out", out},
      {"run", kSmall, "--out", out, "--force", "--transport", "inproc"},
      {"eval", kSmall, "--checkpoint", kShipped, "--out", out, "--force"},
      {"run", "--resume", out},
  };
  for (const std::vector<std::string>& args : second_runs) {
    std::string what = "swarm";
    for (const std::string& a : args) what += " " + a;
    ExpectRefused(Swarm(args), {out, "in use", holder}, what);
  }
  // Nothing of the refused runs reached the folder or started: one config, one world.
  EXPECT_EQ(ReadFile(out + "/config.yaml"), config);
  EXPECT_EQ(ReadFile(out + "/.swarm.lock"), holder + "\n");
  EXPECT_EQ(Occurrences(ReadFile(world_log), "matched and ready"), 1u);
  std::vector<pid_t> children_after = ChildPids(first.pid(), {"swarm-"});
  std::sort(children_after.begin(), children_after.end());
  EXPECT_EQ(children_after, children);

  ASSERT_EQ(kill(first.pid(), SIGTERM), 0);
  const ProcessResult r = first.Wait(seconds(20));
  EXPECT_EQ(r.exit_code, 130) << r.output;
  fs::remove_all(out);
}

}  // namespace
}  // namespace swarm::integration

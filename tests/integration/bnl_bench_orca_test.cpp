// `bnl-bench orca` as a user runs it: a short circle run writes its contract files, and every kind
// of bad input gets one clear line and exit status 2, never a crash, and leaves no output folder.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "process_runner.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kBench = std::string(BNL_BINARY_DIR) + "/bin/bnl-bench";

ProcessResult Orca(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kBench, "orca"};
  argv.insert(argv.end(), args.begin(), args.end());
  return RunProcess(argv, seconds(60));
}

TEST(BnlBenchOrca, ShortCircleRunWritesTrajectoriesAndSummary) {
  const TempDir out_dir("orca_ok");
  const fs::path out = fs::path(out_dir.path()) / "run";
  const ProcessResult r = Orca({"--scenario", "circle", "--agents", "6", "--circle-radius", "15",
                                "--perturb", "0.1", "--seed", "3", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const nlohmann::json s = nlohmann::json::parse(ReadFile((out / "summary.json").string()));
  EXPECT_EQ(s.at("scenario"), "circle");
  EXPECT_EQ(s.at("agents"), 6);
  EXPECT_EQ(s.at("variant"), "safe");
  EXPECT_TRUE(s.at("finished").get<bool>());
  const int steps = s.at("steps").get<int>();
  EXPECT_GT(steps, 30.0 / 0.25 * 0.9);  // 30 m at (at most) 1 m/s, dt 0.25
  EXPECT_LT(steps, 10000);
  EXPECT_EQ(s.at("overlap_pair_steps"), 0);
  EXPECT_GE(s.at("min_pair_distance").get<double>(), 0.0);
  EXPECT_GT(s.at("agent_steps_per_second").get<double>(), 0.0);

  // Every agent at every step 0..steps, in order; positions read back exactly, so the last row
  // of agent i is within its radius (1.5 m) of its antipodal goal.
  std::istringstream csv(ReadFile((out / "trajectories.csv").string()));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "step,t,id,x,y");
  int rows = 0;
  std::map<int, std::pair<double, double>> last;
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string step, t, id, x, y;
    std::getline(fields, step, ',');
    std::getline(fields, t, ',');
    std::getline(fields, id, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    EXPECT_EQ(std::stoi(step), rows / 6) << line;
    EXPECT_EQ(std::stoi(id), rows % 6) << line;
    EXPECT_DOUBLE_EQ(std::stod(t), 0.25 * std::stoi(step)) << line;
    last[std::stoi(id)] = {std::stod(x), std::stod(y)};
    ++rows;
  }
  EXPECT_EQ(rows, 6 * (steps + 1));
  for (const auto& [id, p] : last) {
    const double angle = 2.0 * std::numbers::pi * id / 6;
    EXPECT_LE(std::hypot(p.first + 15.0 * std::cos(angle), p.second + 15.0 * std::sin(angle)), 1.5)
        << "agent " << id;
  }

  const TempDir plain_dir("orca_plain");
  const fs::path plain = fs::path(plain_dir.path()) / "run";
  const ProcessResult rp =
      Orca({"--scenario", "crossing", "--plain", "--steps", "500", "--out", plain.string()});
  ASSERT_EQ(rp.exit_code, 0) << rp.output;
  const nlohmann::json sp = nlohmann::json::parse(ReadFile((plain / "summary.json").string()));
  EXPECT_EQ(sp.at("variant"), "plain");
  EXPECT_EQ(sp.at("agents"), 8);
  EXPECT_TRUE(sp.at("finished").get<bool>());
}

// Issue 22: a circle of 8-50 discs that jams in a ring used to end at --steps with only
// "finished=false". A perfectly symmetric ring (no perturbation) of 20 discs on a 20 m circle
// is jammed long before step 600; the run names the deadlock, its mechanism and the remedy, and
// summary.json says why it stopped. A run cut short while the discs still move says that.
TEST(BnlBenchOrca, ARunThatDoesNotFinishSaysWhy) {
  const fs::path dir = MakeTempDir("orca_stop");
  const ProcessResult jam =
      Orca({"--scenario", "circle", "--agents", "20", "--circle-radius", "20", "--perturb", "0",
            "--steps", "600", "--out", (dir / "jam").string()});
  ASSERT_EQ(jam.exit_code, 0) << jam.output;
  EXPECT_NE(jam.output.find("orca: not finished after 600 steps (--steps 600): 0 of 20 agents at "
                            "their goals"),
            std::string::npos)
      << jam.output;
  EXPECT_NE(jam.output.find("a symmetric deadlock"), std::string::npos) << jam.output;
  EXPECT_NE(jam.output.find("A larger --perturb often breaks the ring"), std::string::npos)
      << jam.output;
  const nlohmann::json j = nlohmann::json::parse(ReadFile((dir / "jam" / "summary.json").string()));
  EXPECT_EQ(j.at("stopped"), "deadlock");
  EXPECT_EQ(j.at("agents_at_goal"), 0);
  EXPECT_EQ(j.at("progress_window_steps"), 300);
  // Below the 1.5 m disc radius, the deadlock threshold: a free disc covers 75 m in 300 steps.
  EXPECT_LT(j.at("recent_progress_m").get<double>(), 1.5);

  const ProcessResult cut = Orca({"--scenario", "circle", "--agents", "20", "--perturb", "0.1",
                                  "--steps", "100", "--out", (dir / "cut").string()});
  ASSERT_EQ(cut.exit_code, 0) << cut.output;
  EXPECT_NE(cut.output.find("they are still moving: pass more --steps"), std::string::npos)
      << cut.output;
  EXPECT_EQ(nlohmann::json::parse(ReadFile((dir / "cut" / "summary.json").string())).at("stopped"),
            "step limit");

  const ProcessResult done = Orca({"--scenario", "circle", "--agents", "6", "--circle-radius", "15",
                                   "--perturb", "0.1", "--out", (dir / "done").string()});
  ASSERT_EQ(done.exit_code, 0) << done.output;
  EXPECT_EQ(done.output.find("not finished"), std::string::npos) << done.output;
  EXPECT_EQ(nlohmann::json::parse(ReadFile((dir / "done" / "summary.json").string())).at("stopped"),
            "all at goal");
  fs::remove_all(dir);
}

struct BadInput {
  std::string name;
  std::vector<std::string> args;
  std::string message;  // a part of the one-line error
};

TEST(BnlBenchOrca, BadInputIsAClearErrorWithExitTwoAndNoOutput) {
  const fs::path dir = MakeTempDir("orca_bad");
  const fs::path out = dir / "out";
  const std::vector<BadInput> cases = {
      {"unknown scenario", {"--scenario", "spiral", "--out", out}, "unknown scenario 'spiral'"},
      {"missing scenario", {"--out", out}, "--scenario"},
      {"zero agents", {"--scenario", "circle", "--agents", "0", "--out", out}, "--agents"},
      {"negative agents", {"--scenario", "circle", "--agents", "-3", "--out", out}, "--agents"},
      {"crossing agents", {"--scenario", "crossing", "--agents", "5", "--out", out}, "8 agents"},
      {"NaN radius",
       {"--scenario", "circle", "--circle-radius", "nan", "--out", out},
       "--circle-radius must be finite and >= 0"},
      {"negative radius",
       {"--scenario", "circle", "--circle-radius", "-1", "--out", out},
       "--circle-radius must be finite and >= 0"},
      {"infinite perturbation",
       {"--scenario", "circle", "--perturb", "inf", "--out", out},
       "--perturb must be finite and >= 0"},
      {"negative perturbation",
       {"--scenario", "circle", "--perturb", "-0.1", "--out", out},
       "--perturb must be finite and >= 0"},
      {"zero steps",
       {"--scenario", "circle", "--steps", "0", "--out", out},
       "--steps must be >= 1"},
      {"non-numeric steps", {"--scenario", "circle", "--steps", "many", "--out", out}, "--steps"},
      {"missing out", {"--scenario", "circle"}, "--out"},
  };
  for (const BadInput& c : cases) {
    const ProcessResult r = Orca(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.name << ":\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ":\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": an output folder was written";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration

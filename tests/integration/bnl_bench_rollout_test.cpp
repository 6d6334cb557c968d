// `bnl-bench rollout` as a user runs it: a replay prints the state after every action at full
// precision (checked against the envs.md formulas worked in this test), and every kind of bad
// input gets exit status 2, one line of explanation and no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kBench = std::string(BNL_BINARY_DIR) + "/bin/bnl-bench";

ProcessResult Rollout(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kBench, "rollout"};
  argv.insert(argv.end(), args.begin(), args.end());
  return RunProcess(argv, seconds(30));
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) fields.push_back(cell);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

TEST(BnlBenchRollout, CartPoleReplayMatchesTheEulerFormulas) {
  const fs::path dir = MakeTempDir("rollout_cartpole");
  WriteFile(dir / "actions.csv", "index,action\n0,1\n1,0\n2,1\n");
  const ProcessResult r = Rollout({"--env", "CartPole-v1", "--state", "0.01,-0.02,0.03,0.04",
                                   "--actions", (dir / "actions.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = ParseCsv(r.output);
  ASSERT_EQ(rows.size(), 5u) << r.output;
  EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "action", "reward", "terminated",
                                               "truncated", "x", "x_dot", "theta", "theta_dot"}));
  // Row 0: the initial state at %.17g.
  EXPECT_EQ(rows[1], (std::vector<std::string>{"0", "", "0", "0", "0", "0.01", "-0.02",
                                               "0.029999999999999999", "0.040000000000000001"}));
  // envs.md "CartPole-v1": explicit Euler with tau = 0.02 s, force +-10 N.
  double x = 0.01, x_dot = -0.02, theta = 0.03, theta_dot = 0.04;
  const int actions[] = {1, 0, 1};
  for (int k = 0; k < 3; ++k) {
    const double force = actions[k] == 1 ? 10.0 : -10.0;
    const double c = std::cos(theta), s = std::sin(theta);
    const double temp = (force + 0.05 * (theta_dot * theta_dot) * s) / 1.1;
    const double theta_acc = (9.8 * s - c * temp) / (0.5 * (4.0 / 3.0 - 0.1 * (c * c) / 1.1));
    const double x_acc = temp - 0.05 * theta_acc * c / 1.1;
    x = x + 0.02 * x_dot;
    x_dot = x_dot + 0.02 * x_acc;
    theta = theta + 0.02 * theta_dot;
    theta_dot = theta_dot + 0.02 * theta_acc;
    const std::vector<std::string>& row = rows[static_cast<std::size_t>(k) + 2];
    ASSERT_EQ(row.size(), 9u);
    EXPECT_EQ(row[0], std::to_string(k + 1));
    EXPECT_EQ(row[1], std::to_string(actions[k]));
    EXPECT_EQ(row[2], "1");
    EXPECT_EQ(row[3], "0");
    EXPECT_EQ(row[4], "0");
    // %.17g reads back to the same double.
    EXPECT_NEAR(std::stod(row[5]), x, 1e-15);
    EXPECT_NEAR(std::stod(row[6]), x_dot, 1e-15);
    EXPECT_NEAR(std::stod(row[7]), theta, 1e-15);
    EXPECT_NEAR(std::stod(row[8]), theta_dot, 1e-15);
  }
  fs::remove_all(dir);
}

TEST(BnlBenchRollout, PendulumReplayWritesTheOutFileWithNegativeStateValues) {
  const fs::path dir = MakeTempDir("rollout_pendulum");
  WriteFile(dir / "actions.csv", "index,action\r\n0,1.5\r\n1,-2\r\n");
  const fs::path out = dir / "rollout.csv";
  // A leading minus in the value is a number, not an option.
  const ProcessResult r = Rollout({"--env", "Pendulum-v1", "--state", "-0.5,0.25", "--actions",
                                   (dir / "actions.csv").string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = ParseCsv(ReadFile(out.string()));
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "action", "reward", "terminated",
                                               "truncated", "theta", "theta_dot"}));
  // envs.md "Pendulum-v1": reward from the old state, then semi-implicit Euler, dt = 0.05 s.
  double theta = -0.5, theta_dot = 0.25;
  const double torques[] = {1.5, -2.0};
  for (int k = 0; k < 2; ++k) {
    const double u = torques[k];
    const double wrapped = std::fmod(theta + std::numbers::pi, 2 * std::numbers::pi);
    const double angle =
        (wrapped < 0 ? wrapped + 2 * std::numbers::pi : wrapped) - std::numbers::pi;
    const double reward = -(angle * angle + 0.1 * theta_dot * theta_dot + 0.001 * u * u);
    theta_dot = std::clamp(theta_dot + (15.0 * std::sin(theta) + 3.0 * u) * 0.05, -8.0, 8.0);
    theta = theta + theta_dot * 0.05;
    const std::vector<std::string>& row = rows[static_cast<std::size_t>(k) + 2];
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(std::stod(row[1]), u);
    EXPECT_NEAR(std::stod(row[2]), reward, 1e-14);
    EXPECT_EQ(row[3], "0");
    EXPECT_EQ(row[4], "0");
    EXPECT_NEAR(std::stod(row[5]), theta, 1e-14);
    EXPECT_NEAR(std::stod(row[6]), theta_dot, 1e-14);
  }
  fs::remove_all(dir);
}

TEST(BnlBenchRollout, MountainCarReplayStopsAtTheLeftWallAndCountsTheTimeLimit) {
  const fs::path dir = MakeTempDir("rollout_mountaincar");
  std::string actions = "index,action\n";
  for (int k = 0; k < 201; ++k) actions += std::to_string(k) + ",0\n";
  WriteFile(dir / "actions.csv", actions);
  const ProcessResult r = Rollout({"--env", "MountainCar-v0", "--state=-1.19,-0.05", "--actions",
                                   (dir / "actions.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rows = ParseCsv(r.output);
  ASSERT_EQ(rows.size(), 203u);
  // Step 1: v = -0.05 - 0.001 - 0.0025 cos(-3.57) -> p clamps to -1.2, the wall sets v = 0.
  EXPECT_EQ(rows[2][5], "-1.2");
  EXPECT_EQ(rows[2][6], "0");
  EXPECT_EQ(rows[2][2], "-1");
  EXPECT_EQ(rows[200][4], "0");
  EXPECT_EQ(rows[201][4], "1");  // step 200: truncated
  EXPECT_EQ(rows[202][4], "1");  // and it stays so, as Gymnasium's TimeLimit counts on
  fs::remove_all(dir);
}

// Gymnasium takes a continuous action outside its box (issue 22): the dynamics clip it, and
// MountainCarContinuous's reward charges the raw value, so a recorded episode with such actions
// replays. Same start, forces 1 and 2.5: the states after the step are equal (the force is
// clamped to 1), the rewards -0.1 a^2 are -0.1 and -0.625 (envs.md; exact in binary up to the
// last bit of 0.1, hence 1e-15).
TEST(BnlBenchRollout, ContinuousActionsOutsideTheBoxAreClippedByTheDynamicsNotRefused) {
  const fs::path dir = MakeTempDir("rollout_outside_box");
  WriteFile(dir / "inside.csv", "index,action\n0,1\n");
  WriteFile(dir / "outside.csv", "index,action\n0,2.5\n");
  const auto replay = [&](const char* file) {
    const ProcessResult r = Rollout({"--env", "MountainCarContinuous-v0", "--state=-0.5,0",
                                     "--actions", (dir / file).string()});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ParseCsv(r.output);
  };
  const auto inside = replay("inside.csv");
  const auto outside = replay("outside.csv");
  ASSERT_EQ(inside.size(), 3u);
  ASSERT_EQ(outside.size(), 3u);
  EXPECT_EQ(outside[2][1], "2.5");
  EXPECT_EQ(std::vector<std::string>(outside[2].begin() + 5, outside[2].end()),
            std::vector<std::string>(inside[2].begin() + 5, inside[2].end()));
  EXPECT_NEAR(std::stod(inside[2][2]), -0.1, 1e-15);
  EXPECT_NEAR(std::stod(outside[2][2]), -0.625, 1e-15);
  // Pendulum: a torque of -7 moves the pendulum exactly as -2 does.
  WriteFile(dir / "torque.csv", "index,action\n0,-7\n");
  WriteFile(dir / "limit.csv", "index,action\n0,-2\n");
  const auto pendulum = [&](const char* file) {
    const ProcessResult r = Rollout(
        {"--env", "Pendulum-v1", "--state=0.5,0.25", "--actions", (dir / file).string()});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return ParseCsv(r.output);
  };
  const auto torque = pendulum("torque.csv");
  const auto limit = pendulum("limit.csv");
  ASSERT_EQ(torque.size(), 3u);
  ASSERT_EQ(limit.size(), 3u);
  EXPECT_EQ(std::vector<std::string>(torque[2].begin() + 5, torque[2].end()),
            std::vector<std::string>(limit[2].begin() + 5, limit[2].end()));
  fs::remove_all(dir);
}

TEST(BnlBenchRollout, HelpListsTheOptions) {
  const ProcessResult r = Rollout({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* option :
       {"--env", "--state", "--actions", "--out", "Acrobot-v1", "MoreSparsePendulum-v1"}) {
    EXPECT_NE(r.output.find(option), std::string::npos) << option << "\n" << r.output;
  }
}

struct BadInput {
  std::string name;
  std::string env;
  std::string state;
  std::string actions;  // file name under the test folder
  std::string message;  // a part of the one-line error
};

TEST(BnlBenchRollout, BadInputIsOneClearLineWithExitTwoAndNoOutput) {
  const fs::path dir = MakeTempDir("rollout_bad");
  WriteFile(dir / "ok.csv", "index,action\n0,1\n");
  WriteFile(dir / "three.csv", "index,action\n0,3\n");
  WriteFile(dir / "negative.csv", "index,action\n0,-1\n");
  WriteFile(dir / "fraction.csv", "index,action\n0,1.5\n");
  WriteFile(dir / "nan.csv", "index,action\n0,nan\n");
  WriteFile(dir / "empty.csv", "");
  WriteFile(dir / "header_only.csv", "index,action\n");
  WriteFile(dir / "bad_header.csv", "step,force\n0,1\n");
  WriteFile(dir / "three_fields.csv", "index,action\n0,1\n1,0,1\n");
  WriteFile(dir / "bad_index.csv", "index,action\n0,1\n2,0\n");
  WriteFile(dir / "blank_line.csv", "index,action\n0,1\n\n1,0\n");
  WriteFile(dir / "binary.csv", std::string("\x00\xb1\x02!\xcc\x03", 6) + "\n");
  fs::create_directory(dir / "folder.csv");

  const std::string cp = "CartPole-v1";
  const std::string s4 = "0,0,0,0";
  const std::vector<BadInput> cases = {
      {"unknown env", "CartPole-v9", s4, "ok.csv", "unknown env 'CartPole-v9'"},
      {"short state", cp, "0,0,0", "ok.csv", "needs 4 values (x,x_dot,theta,theta_dot), got 3"},
      {"long state", cp, "0,0,0,0,0", "ok.csv", "got 5"},
      {"NaN state", cp, "0,nan,0,0", "ok.csv", "--state value 2 'nan' is not finite"},
      {"infinite state", cp, "0,0,inf,0", "ok.csv", "--state value 3 'inf' is not finite"},
      {"text state", cp, "0,0,zero,0", "ok.csv", "'zero' is not a number"},
      {"empty state value", cp, "0,,0,0", "ok.csv", "value 2 '' is not a number"},
      {"action too large", cp, s4, "three.csv", "line 2: action '3' is not an integer in [0, 2)"},
      {"negative action", cp, s4, "negative.csv", "action '-1' is not an integer in [0, 2)"},
      {"fractional action", cp, s4, "fraction.csv", "action '1.5' is not an integer"},
      {"NaN torque", "SparsePendulum-v1", "0,0", "nan.csv", "action 'nan' is not a finite number"},
      {"missing file", cp, s4, "missing.csv", "cannot be read"},
      {"directory", cp, s4, "folder.csv", "is a directory"},
      {"empty file", cp, s4, "empty.csv", "is empty"},
      {"header only", cp, s4, "header_only.csv", "has a header but no actions"},
      {"bad header", cp, s4, "bad_header.csv", "line 1: expected the header 'index,action'"},
      {"three fields", cp, s4, "three_fields.csv", "line 3: expected 'index,action'"},
      {"wrong index", cp, s4, "bad_index.csv", "line 3: index '2' should be 1"},
      {"blank line", cp, s4, "blank_line.csv", "line 3: expected 'index,action', got ''"},
      {"binary file", cp, s4, "binary.csv",
       "line 1: expected the header 'index,action', got 6 "
       "bytes of binary data"},
  };
  const fs::path out = dir / "out.csv";
  for (const BadInput& c : cases) {
    const ProcessResult r = Rollout({"--env", c.env, "--state=" + c.state, "--actions",
                                     (dir / c.actions).string(), "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << c.name << ":\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ":\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.name << ":\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": an output file was written";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration

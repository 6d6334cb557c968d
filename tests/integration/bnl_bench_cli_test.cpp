// `bnl-bench bandit` as a user runs it: a short run writes its contract files (DESIGN.md §5), and
// every kind of bad input gets one clear line and exit status 2, never a crash or a hang, and
// leaves no output folder behind.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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
const std::string kDataset = std::string(BNL_SOURCE_DIR) + "/data/mushroom/agaricus-lepiota.data";

ProcessResult Bandit(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kBench, "bandit"};
  argv.insert(argv.end(), args.begin(), args.end());
  return RunProcess(argv, seconds(60));
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(BnlBenchCli, ShortRunWritesSummaryAndRegretCurve) {
  const fs::path out = fs::path(MakeTempDir("bench_ok")) / "run";
  const ProcessResult r = Bandit({"--algo", "bnl-ids", "--steps", "300", "--seeds", "2",
                                  "--threads", "2", "--dataset", kDataset, "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const nlohmann::json s = nlohmann::json::parse(ReadFile((out / "summary.json").string()));
  EXPECT_EQ(s.at("algo"), "bnl-ids");
  EXPECT_EQ(s.at("env"), "mushroom");
  EXPECT_EQ(s.at("steps"), 300);
  EXPECT_EQ(s.at("seeds"), 2);
  // Pseudo-regret per step is 0, 1 (skipped edible) or 3 (eaten poisonous).
  EXPECT_GE(s.at("final_mean").get<double>(), 0.0);
  EXPECT_LE(s.at("final_mean").get<double>(), 3.0 * 300);
  EXPECT_GE(s.at("final_std").get<double>(), 0.0);
  EXPECT_GT(s.at("wall_seconds_mean").get<double>(), 0.0);

  std::istringstream csv(ReadFile((out / "regret.csv").string()));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("step,mean,std", 0), 0u) << line;
  int rows = 0;
  double previous = 0.0;
  double last = 0.0;
  while (std::getline(csv, line)) {
    ++rows;
    std::istringstream fields(line);
    std::string step, mean;
    std::getline(fields, step, ',');
    std::getline(fields, mean, ',');
    EXPECT_EQ(std::stoi(step), rows);
    last = std::stod(mean);
    EXPECT_GE(last, previous) << "cumulative pseudo-regret decreased at step " << rows;
    previous = last;
  }
  EXPECT_EQ(rows, 300);
  EXPECT_DOUBLE_EQ(last, s.at("final_mean").get<double>());
  fs::remove_all(out.parent_path());
}

struct BadInput {
  std::string name;
  std::vector<std::string> args;
  std::string message;  // a part of the one-line error
};

TEST(BnlBenchCli, BadInputIsAClearErrorWithExitTwoAndNoOutput) {
  const fs::path dir = MakeTempDir("bench_bad");
  const std::string full = ReadFile(kDataset);
  ASSERT_GT(full.size(), 10000u);
  WriteFile(dir / "empty.data", "");
  WriteFile(dir / "truncated.data", full.substr(0, 5000));  // cut in the middle of a line
  WriteFile(dir / "garbled.data", full.substr(0, 46 * 100) + "e,x,s,ZZ\n");
  WriteFile(dir / "binary.data", std::string("\x00\xb1\x02!\xcc\x03", 6) + "\n");

  const std::vector<BadInput> cases = {
      {"missing dataset", {"--dataset", (dir / "missing.data").string()}, "not found"},
      {"directory as dataset", {"--dataset", dir.string()}, "is a directory"},
      {"empty dataset", {"--dataset", (dir / "empty.data").string()}, "is empty"},
      {"truncated dataset", {"--dataset", (dir / "truncated.data").string()}, "truncated"},
      {"garbled dataset", {"--dataset", (dir / "garbled.data").string()}, "line 101"},
      {"binary dataset", {"--dataset", (dir / "binary.data").string()}, "line 1"},
      {"unknown algorithm", {"--algo", "nope"}, "unknown algorithm 'nope'"},
      {"zero steps", {"--steps", "0"}, "--steps must be > 0"},
      {"negative steps", {"--steps", "-5"}, "--steps must be > 0"},
      {"zero seeds", {"--seeds", "0"}, "--seeds must be > 0"},
      {"negative seeds", {"--seeds", "-2"}, "--seeds must be > 0"},
      {"NaN lambda", {"--lambda", "nan"}, "--lambda must be finite and >= 0"},
      {"infinite lambda", {"--lambda", "inf"}, "--lambda must be finite and >= 0"},
      {"negative lambda", {"--lambda", "-1"}, "--lambda must be finite and >= 0"},
      {"non-numeric steps", {"--steps", "abc"}, "--steps"},
  };
  for (const BadInput& c : cases) {
    const fs::path out = dir / "out";
    // Valid defaults for every option the case does not set itself (options may not repeat).
    std::vector<std::string> args = c.args;
    for (const auto& [option, value] : std::vector<std::pair<std::string, std::string>>{
             {"--steps", "50"}, {"--seeds", "1"}, {"--dataset", kDataset}, {"--out", out}}) {
      if (c.args[0] != option) args.insert(args.end(), {option, value});
    }
    const ProcessResult r = Bandit(args);
    EXPECT_EQ(r.exit_code, 2) << c.name << ":\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ":\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.name << ": an output folder was written";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration

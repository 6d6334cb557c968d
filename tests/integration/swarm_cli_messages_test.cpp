// The command lines as a new user meets them (issue 10): a missing or unknown command lists the
// commands, a misspelt one or a misspelt option is named with "did you mean", choices read
// "a | b", help shows the defaults and the exit statuses, every executable has --version, and
// choice options refuse other words. Every refusal is exit 2 and creates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/version.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kSmall =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_no_obstacles.yaml";

ProcessResult Exec(const std::string& exe, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kBin + exe};
  argv.insert(argv.end(), args.begin(), args.end());
  return RunProcess(argv, seconds(30));
}

bool Has(const ProcessResult& r, const std::string& part) {
  return r.output.find(part) != std::string::npos;
}

long Lines(const ProcessResult& r) { return std::count(r.output.begin(), r.output.end(), '\n'); }

TEST(CliMessages, NoCommandListsTheCommandsWithTheirDescriptions) {
  const ProcessResult swarm = Exec("swarm", {});
  EXPECT_EQ(swarm.exit_code, 2) << swarm.output;
  EXPECT_TRUE(Has(swarm, "swarm: a command is required")) << swarm.output;
  for (const char* line : {"run               run a scenario and write the run folder",
                           "eval              evaluate a frozen learned policy",
                           "validate          check a run config and exit", "report  ",
                           "config-reference  print the run config reference"}) {
    EXPECT_TRUE(Has(swarm, line)) << line << " not in\n" << swarm.output;
  }
  const ProcessResult bench = Exec("bnl-bench", {});
  EXPECT_EQ(bench.exit_code, 2) << bench.output;
  for (const char* line : {"bandit   Mushroom contextual bandit", "mdp      discrete-action MDPs",
                           "orca  ", "rollout  "}) {
    EXPECT_TRUE(Has(bench, line)) << line << " not in\n" << bench.output;
  }
}

TEST(CliMessages, UnknownCommandIsNamedWithTheClosestOne) {
  const ProcessResult far = Exec("swarm", {"frobnicate"});
  EXPECT_EQ(far.exit_code, 2) << far.output;
  EXPECT_TRUE(Has(far, "swarm: unknown command 'frobnicate'\n")) << far.output;
  EXPECT_TRUE(Has(far, "  validate ")) << far.output;  // the list follows
  const ProcessResult near = Exec("swarm", {"rn", kSmall});
  EXPECT_EQ(near.exit_code, 2) << near.output;
  EXPECT_TRUE(Has(near, "swarm: unknown command 'rn'; did you mean 'run'?")) << near.output;
  const ProcessResult bench = Exec("bnl-bench", {"bandt", "--steps", "3"});
  EXPECT_EQ(bench.exit_code, 2) << bench.output;
  EXPECT_TRUE(Has(bench, "bnl-bench: unknown command 'bandt'; did you mean 'bandit'?"))
      << bench.output;
}

TEST(CliMessages, MisspeltOptionIsNamedWithTheClosestOneAndNothingIsCreated) {
  const TempDir dir("cli-typo");
  const std::string out = dir.path() + "/run";
  const ProcessResult r = Exec("swarm", {"run", kSmall, "--out", out, "--episdoes", "3"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(Lines(r), 1) << r.output;
  EXPECT_TRUE(Has(r, "swarm run: unknown option '--episdoes'; did you mean '--episodes'?"))
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  const ProcessResult bench = Exec("bnl-bench", {"mdp", "--sedes", "2", "--out", out});
  EXPECT_EQ(bench.exit_code, 2) << bench.output;
  EXPECT_TRUE(Has(bench, "bnl-bench mdp: unknown option '--sedes'; did you mean '--seeds'?"))
      << bench.output;
  EXPECT_FALSE(fs::exists(out));
  // Values that start with '-' are values, not options: --seed -1 is refused for its value.
  const ProcessResult seed = Exec("swarm", {"run", kSmall, "--out", out, "--seed", "-1"});
  EXPECT_EQ(seed.exit_code, 2) << seed.output;
  EXPECT_TRUE(Has(seed, "--seed")) << seed.output;
  EXPECT_FALSE(Has(seed, "unknown option")) << seed.output;
}

TEST(CliMessages, ChoicesReadAsWordsInHelpAndErrors) {
  const ProcessResult help = Exec("swarm", {"run", "--help"});
  EXPECT_EQ(help.exit_code, 0) << help.output;
  EXPECT_FALSE(Has(help, "->")) << help.output;
  EXPECT_TRUE(Has(help, "--transport dds | inproc")) << help.output;
  EXPECT_TRUE(Has(help, "(default: dds)")) << help.output;
  EXPECT_TRUE(Has(help, "--progress auto | on | off")) << help.output;
  EXPECT_TRUE(Has(help, "consensus | scripted | orca | bnl-ids | bnl-ts | dqn")) << help.output;
  const TempDir dir("cli-choice");
  const std::string out = dir.path() + "/run";
  const ProcessResult bad = Exec("swarm", {"run", kSmall, "--out", out, "--transport", "foo"});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_EQ(Lines(bad), 1) << bad.output;
  EXPECT_TRUE(Has(bad, "--transport: must be one of dds | inproc, not 'foo'")) << bad.output;
  EXPECT_FALSE(Has(bad, "->")) << bad.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliMessages, HelpSaysWhichDefaultsComeFromTheConfig) {
  for (const char* command : {"run", "eval"}) {
    const ProcessResult help = Exec("swarm", {command, "--help"});
    EXPECT_EQ(help.exit_code, 0) << help.output;
    EXPECT_TRUE(Has(help, "default: the config's run.episodes")) << command << help.output;
    EXPECT_TRUE(Has(help, "default: the config's run.seed")) << command << help.output;
  }
  EXPECT_TRUE(Has(Exec("swarm", {"run", "--help"}), "default: the config's run.policy"));
  const ProcessResult bench = Exec("bnl-bench", {"bandit", "--help"});
  EXPECT_TRUE(Has(bench, "--steps INT=4000")) << bench.output;
}

TEST(CliMessages, EveryHelpEndsWithTheExitStatuses) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> helps = {
      {"swarm", {"--help"}},
      {"swarm", {"run", "--help"}},
      {"swarm", {"eval", "--help"}},
      {"swarm", {"validate", "--help"}},
      {"swarm", {"report", "--help"}},
      {"swarm", {"config-reference", "--help"}},
      {"bnl-bench", {"--help"}},
      {"bnl-bench", {"bandit", "--help"}},
      {"bnl-bench", {"mdp", "--help"}},
      {"bnl-bench", {"orca", "--help"}},
      {"bnl-bench", {"rollout", "--help"}},
      {"swarm-world", {"--help"}},
      {"swarm-agent", {"--help"}},
      {"swarm-learner", {"--help"}}};
  for (const auto& [exe, args] : helps) {
    const ProcessResult r = Exec(exe, args);
    EXPECT_EQ(r.exit_code, 0) << exe << " " << args[0] << r.output;
    for (const char* status :
         {"Exit status:", "0    ok", "1    run failure", "2    bad input", "130  interrupted"}) {
      EXPECT_TRUE(Has(r, status)) << exe << " " << args[0] << ": " << status << "\n" << r.output;
    }
  }
  EXPECT_TRUE(Has(Exec("swarm", {"--help"}), "3    DDS discovery timed out"));
}

TEST(CliMessages, EveryExecutableHasTheOneVersion) {
  std::string expected = cli::kProjectVersion;
  if (!std::string(cli::kGitDescribe).empty())
    expected += std::string(" (git ") + cli::kGitDescribe + ")";
  for (const char* exe : {"swarm", "bnl-bench", "swarm-world", "swarm-agent", "swarm-learner"}) {
    const ProcessResult r = Exec(exe, {"--version"});
    EXPECT_EQ(r.exit_code, 0) << exe << r.output;
    EXPECT_EQ(r.output, std::string(exe) + " " + expected + "\n") << exe;
  }
  const ProcessResult sub = Exec("swarm", {"run", "--version"});
  EXPECT_EQ(sub.exit_code, 0) << sub.output;
  EXPECT_EQ(sub.output, "swarm " + expected + "\n");
}

TEST(CliMessages, BooleanLikeOptionsRefuseOtherWords) {
  const TempDir dir("cli-bool");
  const std::string out = dir.path() + "/out";
  const std::string dataset = std::string(BNL_SOURCE_DIR) + "/data/mushroom/agaricus-lepiota.data";
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"bnl-bench",
       {"bandit", "--progress", "maybe", "--steps", "5", "--seeds", "1", "--dataset", dataset,
        "--out", out}},
      {"bnl-bench", {"mdp", "--progress", "maybe", "--steps", "5", "--seeds", "1", "--out", out}},
      {"bnl-bench",
       {"bandit", "--optimizer", "sgd", "--steps", "5", "--seeds", "1", "--dataset", dataset,
        "--out", out}},
      {"bnl-bench", {"mdp", "--reward-noise=maybe", "--steps", "5", "--out", out}},
      {"bnl-bench", {"orca", "--scenario", "crossing", "--plain=maybe", "--out", out}},
      {"swarm", {"run", kSmall, "--out", out, "--progress", "maybe"}},
      {"swarm", {"run", kSmall, "--out", out, "--force=maybe"}},
      {"swarm", {"run", kSmall, "--out", out, "--secure=maybe"}},
      {"swarm", {"validate", kSmall, "--explain=maybe"}},
  };
  for (const auto& [exe, args] : cases) {
    const ProcessResult r = Exec(exe, args);
    EXPECT_EQ(r.exit_code, 2) << exe << " " << args[0] << " " << args[1] << ": " << r.output;
    EXPECT_EQ(Lines(r), 1) << exe << " " << args[1] << ": " << r.output;
    EXPECT_TRUE(Has(r, "maybe") || Has(r, "sgd")) << r.output;
    EXPECT_FALSE(fs::exists(out)) << exe << " " << args[1];
  }
}

TEST(CliMessages, ValidateExplainPrintsTheResolvedConfigWithDefaultsMarked) {
  const ProcessResult r = Exec("swarm", {"validate", kSmall, "--explain"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(Has(r, "  # default\n")) << r.output;
  EXPECT_TRUE(Has(r, "name: \"formation_no_obstacles\"\n")) << r.output;  // from the file
  EXPECT_TRUE(Has(r, "# summary: 4 robots in 1 formation (leader_follower")) << r.output;
  EXPECT_TRUE(Has(r, " graph), 0 obstacles, 0 static boxes; ")) << r.output;
  EXPECT_TRUE(Has(r, " episodes of policy ")) << r.output;
  EXPECT_TRUE(Has(r, kSmall + ": ok\n")) << r.output;
  // Without --explain: the one line.
  EXPECT_EQ(Exec("swarm", {"validate", kSmall}).output, kSmall + ": ok\n");
}

}  // namespace
}  // namespace swarm::integration

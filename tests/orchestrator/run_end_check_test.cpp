// orchestrator/run_end_check.hpp with tiny shell children standing in for the world, an agent and
// the learner: a learner that ended 0 but left no report, a stale one or no checkpoints fails the
// run; the world's stop status counts as a good end only when the run was interrupted; an agent's
// bad end is a note; a process killed after the grace period is named as such.
#include "orchestrator/run_end_check.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "learner/checkpoint.hpp"
#include "learner/learner_report.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

constexpr std::uint64_t kRunId = 42;

class RunEndCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "bnl-run-end-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
    fs::create_directories(dir_ / "logs");
  }
  void TearDown() override { fs::remove_all(dir_); }

  ProcessSpec Shell(const std::string& name, const std::string& script) const {
    ProcessSpec spec;
    spec.name = name;
    spec.argv = {"/bin/sh", "-c", script};
    spec.log_file = dir_ / "logs" / (name + ".log");
    return spec;
  }

  // world, agent_0 and learner ending with these scripts; all ended when it returns.
  void Run(Supervisor* s, const std::string& world, const std::string& agent,
           const std::string& learner) const {
    s->Spawn(Shell("world", world));
    s->Spawn(Shell("agent_0", agent));
    s->Spawn(Shell("learner", learner));
    ASSERT_TRUE(s->WaitAll(milliseconds(5000)));
  }

  RunEndContext Context() const {
    return {.world_index = 0,
            .learner_index = 2,
            .learner_trains = true,
            .interrupted = false,
            .outlived_grace = {},
            .grace = milliseconds(60000),
            .out_dir = dir_,
            .run_id = kRunId};
  }

  void WriteResults(std::uint64_t run_id) const {
    learner::LearnerReport report;
    report.run_id = run_id;
    learner::WriteLearnerReport(report, dir_ / "logs" / "learner_stats.json");
    fs::create_directories(dir_ / "checkpoints");
    std::ofstream(learner::TrainingCheckpointPath(dir_)) << "x";
    std::ofstream(learner::PolicyCheckpointPath(dir_)) << "x";
  }

  fs::path dir_;
};

TEST_F(RunEndCheckTest, ALearningRunEndsWellOnlyWithThisRunsReportAndItsCheckpoints) {
  Supervisor s;
  Run(&s, "exit 0", "exit 0", "exit 0");
  RunEndCheck check = CheckRunEnd(s, Context());
  EXPECT_EQ(check.exit_code, 1);
  ASSERT_EQ(check.failures.size(), 1u);
  EXPECT_NE(check.failures[0].find("learner ended without its final report"), std::string::npos)
      << check.failures[0];

  WriteResults(kRunId + 1);  // an earlier run's
  check = CheckRunEnd(s, Context());
  EXPECT_EQ(check.exit_code, 1);
  ASSERT_EQ(check.failures.size(), 1u);
  EXPECT_NE(check.failures[0].find("is stale"), std::string::npos) << check.failures[0];

  WriteResults(kRunId);
  fs::remove(learner::PolicyCheckpointPath(dir_));
  check = CheckRunEnd(s, Context());
  ASSERT_EQ(check.failures.size(), 1u);
  EXPECT_NE(check.failures[0].find("without its checkpoint " +
                                   learner::PolicyCheckpointPath(dir_).string()),
            std::string::npos)
      << check.failures[0];

  WriteResults(kRunId);
  check = CheckRunEnd(s, Context());
  EXPECT_EQ(check.exit_code, 0);
  EXPECT_TRUE(check.failures.empty());
  ASSERT_TRUE(check.learner.has_value());
  EXPECT_EQ(check.learner->run_id, kRunId);
}

TEST_F(RunEndCheckTest, ALearnerThatCouldNotWriteFailsTheRunWithItsReason) {
  Supervisor s;
  WriteResults(kRunId);  // left by the learner's previous start: not a good end of this one
  Run(&s, "exit 0", "exit 0",
      "echo 'swarm-learner: cannot write learner.ckpt: No space left on device' >&3; exit 5");
  const RunEndCheck check = CheckRunEnd(s, Context());
  EXPECT_EQ(check.exit_code, 1);
  ASSERT_EQ(check.failures.size(), 1u);
  EXPECT_EQ(check.failures[0],
            "learner ended with exit status 5: swarm-learner: cannot write learner.ckpt: No space "
            "left on device; see " +
                (dir_ / "logs" / "learner.log").string());
  EXPECT_FALSE(check.learner.has_value());
}

TEST_F(RunEndCheckTest, TheWorldsStopStatusIsAGoodEndOnlyForAnInterruptedRun) {
  Supervisor s;
  WriteResults(kRunId);
  Run(&s, "exit 4", "exit 1", "exit 0");
  RunEndContext context = Context();
  RunEndCheck check = CheckRunEnd(s, context);
  EXPECT_EQ(check.exit_code, 1);
  ASSERT_EQ(check.failures.size(), 1u);
  EXPECT_EQ(check.failures[0].rfind("world ended with exit status 4", 0), 0u) << check.failures[0];
  ASSERT_EQ(check.notes.size(), 1u);  // the agent: noted, not fatal
  EXPECT_EQ(check.notes[0].rfind("agent_0 ended with exit status 1", 0), 0u) << check.notes[0];

  context.interrupted = true;
  check = CheckRunEnd(s, context);
  EXPECT_EQ(check.exit_code, 0);
  EXPECT_TRUE(check.failures.empty());
}

TEST_F(RunEndCheckTest, AProcessKilledAfterTheGraceIsNamedAsSuch) {
  Supervisor s;
  WriteResults(kRunId);
  Run(&s, "exit 0", "exit 0", "exit 0");
  RunEndContext context = Context();
  context.outlived_grace = {2};
  const RunEndCheck check = CheckRunEnd(s, context);
  EXPECT_EQ(check.exit_code, 1);
  ASSERT_EQ(check.failures.size(), 1u);
  EXPECT_EQ(check.failures[0].rfind("learner did not end within 60 s of STOP and was killed", 0),
            0u)
      << check.failures[0];
}

TEST_F(RunEndCheckTest, ADiscoveryTimeoutKeepsItsExitStatus) {
  Supervisor s;
  Run(&s, "exit 3", "exit 0", "exit 0");
  RunEndContext context = Context();
  context.learner_index = -1;
  const RunEndCheck check = CheckRunEnd(s, context);
  EXPECT_EQ(check.exit_code, 3);
}

}  // namespace
}  // namespace swarm::orchestrator

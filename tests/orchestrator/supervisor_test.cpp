// The Supervisor's restart policy with tiny shell children: exit 2 and 3 are final, a crash is
// restarted after its backoff (measured), restarts stop at the maximum, a crash loop is reported,
// and a required process that stays down is reported; a process that cannot write is restarted
// once, and the line it leaves on its failure-note pipe is kept.
#include "orchestrator/supervisor.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>

#include "cli/command_line.hpp"
#include "cli/failure_note.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class SupervisorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "bnl-supervisor-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // /bin/sh -c SCRIPT, restarted on a crash with "again" as $1.
  ProcessSpec Shell(const std::string& name, const std::string& script) const {
    ProcessSpec spec;
    spec.name = name;
    spec.argv = {"/bin/sh", "-c", script, "sh"};
    spec.log_file = dir_ / (name + ".log");
    spec.restart_on_crash = true;
    spec.restart_args = {"again"};
    return spec;
  }

  std::string Log(const std::string& name) const {
    std::ifstream in(dir_ / (name + ".log"));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

// Polls (with restarts) every 2 ms until `done` or `timeout`; returns whether `done` came true.
bool PollUntil(Supervisor& s, const std::function<bool()>& done,
               milliseconds timeout = milliseconds(3000)) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    s.Poll(/*allow_restart=*/true);
    if (done()) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(milliseconds(2));
  }
}

// Keeps polling for `span` (so that any due restart would happen).
void PollFor(Supervisor& s, milliseconds span) {
  PollUntil(s, [] { return false; }, span);
}

TEST_F(SupervisorTest, ExitTwoAndThreeAreFinalAndNeverRestarted) {
  SupervisorConfig config;
  config.first_backoff = milliseconds(5);
  Supervisor s(config);
  const int bad_config = s.Spawn(Shell("bad_config", "exit 2"));
  const int discovery = s.Spawn(Shell("discovery", "exit 3"));
  ASSERT_TRUE(PollUntil(s, [&] { return s.AllEnded(); }));
  PollFor(s, milliseconds(100));  // 20 backoffs long
  for (const int i : {bad_config, discovery}) {
    EXPECT_EQ(s.State(i), ChildState::kCrashed) << s.Name(i);
    EXPECT_EQ(s.RestartsOf(i), 0) << s.Name(i);
    EXPECT_EQ(s.GaveUp(i), GiveUp::kFinalStatus) << s.Name(i);
  }
  EXPECT_EQ(s.ExitStatus(bad_config), 2);
  EXPECT_EQ(s.ExitStatus(discovery), 3);
  EXPECT_EQ(s.Restarts(), 0);
  EXPECT_NE(s.GiveUpReason(bad_config).find("exit status 2"), std::string::npos);
  // Neither is required, and a final answer is not a crash loop.
  EXPECT_FALSE(s.Unrecoverable().has_value());
}

TEST_F(SupervisorTest, CleanExitIsNotRestarted) {
  Supervisor s;
  ProcessSpec spec = Shell("done", "exit 0");
  spec.argv = {"/bin/true"};
  const int i = s.Spawn(spec);
  ASSERT_TRUE(PollUntil(s, [&] { return s.AllEnded(); }));
  PollFor(s, milliseconds(150));  // longer than the first backoff
  EXPECT_EQ(s.State(i), ChildState::kExited);
  EXPECT_EQ(s.ExitStatus(i), 0);
  EXPECT_EQ(s.RestartsOf(i), 0);
  EXPECT_EQ(s.GaveUp(i), GiveUp::kNone);
}

TEST_F(SupervisorTest, CrashIsRestartedAfterTheBackoffNotBeforeAndTheBackoffDoubles) {
  SupervisorConfig config;
  config.first_backoff = milliseconds(200);
  config.max_restarts_per_process = 2;
  config.crash_loop_crashes = 10;  // not under test here
  Supervisor s(config);
  // Each run logs its arguments and kills itself with SIGKILL.
  const int i = s.Spawn(Shell("crasher", "echo \"run $*\"; kill -9 $$"));

  milliseconds expected = config.first_backoff;
  for (int restart = 1; restart <= 2; ++restart) {
    // `crashed`: taken before the Poll() that saw the crash, so no later than the crash was seen.
    Clock::time_point crashed;
    const auto deadline = Clock::now() + milliseconds(3000);
    for (;;) {
      crashed = Clock::now();
      s.Poll(/*allow_restart=*/true);
      if (s.State(i) == ChildState::kRestartPending) break;
      ASSERT_LT(crashed, deadline) << "restart " << restart << ": no crash seen";
      std::this_thread::sleep_for(milliseconds(2));
    }
    EXPECT_EQ(s.ExitStatus(i), -9);
    // Poll() does not wait for the backoff: it returns at once and the restart is still due.
    const auto poll_started = Clock::now();
    s.Poll(/*allow_restart=*/true);
    EXPECT_LT(Clock::now() - poll_started, milliseconds(50));
    EXPECT_EQ(s.State(i), ChildState::kRestartPending);
    EXPECT_FALSE(s.AllEnded());
    ASSERT_TRUE(PollUntil(s, [&] { return s.RestartsOf(i) == restart; }));
    const auto waited = Clock::now() - crashed;
    EXPECT_GE(waited, expected) << "restart " << restart;
    EXPECT_LT(waited, expected + milliseconds(1000)) << "restart " << restart;
    expected *= 2;
  }
  ASSERT_TRUE(PollUntil(s, [&] { return s.State(i) == ChildState::kCrashed; }));
  EXPECT_EQ(s.GaveUp(i), GiveUp::kRestartsUsedUp);
  EXPECT_EQ(Log("crasher"), "run \nrun again\nrun again\n");  // restart_args on restarts only
}

TEST_F(SupervisorTest, RestartsStopAtTheMaximumAndOnlyARequiredProcessIsUnrecoverable) {
  SupervisorConfig config;
  config.first_backoff = milliseconds(1);
  config.max_backoff = milliseconds(4);
  config.crash_loop_crashes = 100;  // isolated crashes, not a loop
  Supervisor s(config);
  const int agent = s.Spawn(Shell("agent", "exit 1"));
  ProcessSpec learner = Shell("learner", "exit 1");
  learner.required = true;
  const int required = s.Spawn(learner);
  ASSERT_TRUE(PollUntil(s, [&] { return s.AllEnded(); }));
  PollFor(s, milliseconds(50));
  for (const int i : {agent, required}) {
    EXPECT_EQ(s.State(i), ChildState::kCrashed) << s.Name(i);
    EXPECT_EQ(s.RestartsOf(i), config.max_restarts_per_process) << s.Name(i);
    EXPECT_EQ(s.GaveUp(i), GiveUp::kRestartsUsedUp) << s.Name(i);
  }
  EXPECT_EQ(s.Restarts(), 2 * config.max_restarts_per_process);
  ASSERT_TRUE(s.Unrecoverable().has_value());
  EXPECT_EQ(*s.Unrecoverable(), required);
  EXPECT_NE(s.GiveUpReason(required).find("3 restarts"), std::string::npos)
      << s.GiveUpReason(required);
}

TEST_F(SupervisorTest, CrashesRightAfterEachStartAreACrashLoopLateOnesAreNot) {
  SupervisorConfig config;
  config.first_backoff = milliseconds(5);
  Supervisor loops(config);  // crash_loop_window 2 s: 'exit 1' always dies inside it
  const int cannot_start = loops.Spawn(Shell("cannot_start", "exit 1"));
  config.crash_loop_window = milliseconds(20);
  Supervisor late(config);  // each run lives 100 ms, longer than the window
  const int runs_a_while = late.Spawn(Shell("runs_a_while", "sleep 0.1; exit 1"));
  ASSERT_TRUE(PollUntil(late, [&] {
    loops.Poll(/*allow_restart=*/true);
    return loops.AllEnded() && late.AllEnded();
  }));

  EXPECT_EQ(loops.GaveUp(cannot_start), GiveUp::kCrashLoop);
  // Three crashes: the first run and two restarts; the third restart is not made.
  EXPECT_EQ(loops.RestartsOf(cannot_start), config.crash_loop_crashes - 1);
  ASSERT_TRUE(loops.Unrecoverable().has_value());  // reported although not required
  EXPECT_EQ(*loops.Unrecoverable(), cannot_start);
  EXPECT_NE(loops.GiveUpReason(cannot_start).find("3 times in a row within 2000 ms"),
            std::string::npos)
      << loops.GiveUpReason(cannot_start);

  EXPECT_EQ(late.GaveUp(runs_a_while), GiveUp::kRestartsUsedUp);
  EXPECT_EQ(late.RestartsOf(runs_a_while), config.max_restarts_per_process);
  EXPECT_FALSE(late.Unrecoverable().has_value());
}

// A process that cannot write its results (exit 5) is restarted once, not three times: a full
// disk does not heal by restarting. Its failure note (fd 3, cli/failure_note.hpp) is kept and
// named in the reason, although its log file would be on the full disk.
TEST_F(SupervisorTest, ACannotWriteExitIsRestartedOnceAndItsLastWordsAreKept) {
  SupervisorConfig config;
  config.first_backoff = milliseconds(1);
  config.crash_loop_crashes = 100;  // not under test here
  Supervisor s(config);
  ProcessSpec world = Shell("world", "echo \"run $*\"; "
                                     "echo \"swarm-world: cannot write x.csv: run $* \" >&3; "
                                     "exit " + std::to_string(cli::kExitCannotWrite));
  world.required = true;
  const int i = s.Spawn(world);
  ASSERT_TRUE(PollUntil(s, [&] { return s.AllEnded(); }));
  PollFor(s, milliseconds(50));  // 50 backoffs long
  EXPECT_EQ(s.State(i), ChildState::kCrashed);
  EXPECT_EQ(s.RestartsOf(i), 1);
  EXPECT_EQ(s.GaveUp(i), GiveUp::kCannotWrite);
  EXPECT_EQ(Log("world"), "run \nrun again\n");
  EXPECT_EQ(s.LastWords(i), "swarm-world: cannot write x.csv: run again ");  // the last end's
  const std::string reason = s.GiveUpReason(i);
  EXPECT_NE(reason.find("could not write its results (exit status 5, after 1 restart"),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find(s.LastWords(i)), std::string::npos) << reason;
  ASSERT_TRUE(s.Unrecoverable().has_value());
}

// The note pipe is the child's own: a child that writes nothing leaves no words, and the
// environment names the descriptor.
TEST_F(SupervisorTest, EveryChildGetsItsOwnFailureNotePipe) {
  Supervisor s;
  ProcessSpec quiet_spec = Shell("quiet", "echo \"$SWARM_FAILURE_NOTE_FD\"; exit 1");
  ProcessSpec talks_spec = Shell("talks", "echo 'why' >&3; exit 1");
  quiet_spec.restart_on_crash = talks_spec.restart_on_crash = false;
  const int quiet = s.Spawn(quiet_spec);
  const int talks = s.Spawn(talks_spec);
  ASSERT_TRUE(PollUntil(s, [&] { return s.AllEnded(); }));
  EXPECT_EQ(s.LastWords(quiet), "");
  EXPECT_EQ(s.LastWords(talks), "why");
  EXPECT_EQ(Log("quiet"), std::to_string(cli::kFailureNoteFd) + "\n");
  EXPECT_NE(s.GiveUpReason(talks).find("exit status 1: why"), std::string::npos)
      << s.GiveUpReason(talks);
}

TEST_F(SupervisorTest, ShutdownCancelsAPendingRestart) {
  SupervisorConfig config;
  config.first_backoff = milliseconds(10000);
  config.max_backoff = milliseconds(10000);
  Supervisor s(config);
  const int i = s.Spawn(Shell("crasher", "kill -9 $$"));
  ASSERT_TRUE(PollUntil(s, [&] { return s.State(i) == ChildState::kRestartPending; }));
  EXPECT_FALSE(s.AllEnded());
  s.Poll(/*allow_restart=*/false);
  EXPECT_EQ(s.State(i), ChildState::kCrashed);
  EXPECT_EQ(s.RestartsOf(i), 0);
  EXPECT_TRUE(s.AllEnded());
  EXPECT_TRUE(s.WaitAll(milliseconds(100)));
}

}  // namespace
}  // namespace swarm::orchestrator

// End-to-end runs of `swarm` over loopback DDS (issue 3): convergence, inproc/DDS equivalence,
// restart after kill -9, isolation of concurrent runs, refusal of bad configs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "idl/domain_claim.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kScenarios = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/";
const std::string kSmall = kScenarios + "formation_no_obstacles.yaml";

// Column `name` of every data row of a CSV file.
std::vector<double> CsvColumn(const std::string& path, const std::string& name) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::size_t col = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) col = i;
  }
  EXPECT_LT(col, header.size()) << name << " not in " << path;
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t i = 0; i <= col && std::getline(ls, cell, ','); ++i) {
    }
    values.push_back(std::stod(cell));
  }
  return values;
}

ProcessResult SwarmRun(const std::string& config, const std::string& out,
                       const std::vector<std::string>& extra, seconds timeout = seconds(120)) {
  std::vector<std::string> argv = {kSwarm, "run", config, "--out", out, "--progress", "off"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return RunProcess(argv, timeout);
}

TEST(SwarmDds, FourAgentsConvergeToFormation) {
  const std::string out = MakeTempDir("converge");
  const ProcessResult r = SwarmRun(kSmall, out, {"--episodes", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_EQ(m["transport"], "dds");
  EXPECT_EQ(m["episodes"], 3);
  EXPECT_EQ(m["processes"], 5);  // world + 4 agents
  EXPECT_EQ(m["restarts"], 0);
  EXPECT_EQ(m["dds"]["held_commands"], 0);
  EXPECT_EQ(m["dds"]["missed_neighbour_states"], 0);
  EXPECT_GT(m["ticks_per_second"].get<double>(), 0.0);
  const std::vector<double> final_error =
      CsvColumn(out + "/episodes.csv", "final_formation_error_m");
  ASSERT_EQ(final_error.size(), 3u);
  for (double e : final_error) EXPECT_LT(e, 0.05);
  for (const char* f : {"config.yaml", "trajectories.csv", "logs/world.log", "logs/agent_0.log",
                        "logs/agent_3.log"}) {
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  }
  fs::remove_all(out);
}

TEST(SwarmDds, TrajectoriesByteIdenticalToInproc) {
  for (const std::string& scenario : {kSmall, kScenarios + "formation_opposite.yaml"}) {
    const std::string dds = MakeTempDir("eq-dds");
    const std::string inproc = MakeTempDir("eq-inproc");
    const std::vector<std::string> args = {"--episodes", "2", "--seed", "7"};
    std::vector<std::string> inproc_args = args;
    inproc_args.insert(inproc_args.end(), {"--transport", "inproc"});
    const ProcessResult a = SwarmRun(scenario, dds, args);
    const ProcessResult b = SwarmRun(scenario, inproc, inproc_args);
    ASSERT_EQ(a.exit_code, 0) << a.output;
    ASSERT_EQ(b.exit_code, 0) << b.output;
    const nlohmann::json m = ReadJson(dds + "/metrics.json");
    EXPECT_EQ(m["dds"]["held_commands"], 0)
        << "a timed-out command breaks equivalence; the machine is overloaded";
    EXPECT_EQ(m["dds"]["missed_neighbour_states"], 0)
        << "a neighbour state that came too late breaks equivalence";
    // The other honest counters: nothing refused, restarted, unresponsive or held at the end.
    EXPECT_EQ(m["dds"]["dropped_samples"], 0);
    EXPECT_EQ(m["agent_restarts"], 0);
    EXPECT_EQ(m["dds"]["unresponsive_events"], 0);
    EXPECT_TRUE(m["dds"]["safe_hold_robots"].empty());
    const std::string ta = ReadFile(dds + "/trajectories.csv");
    const std::string tb = ReadFile(inproc + "/trajectories.csv");
    EXPECT_GT(ta.size(), 100u);
    EXPECT_TRUE(ta == tb) << scenario << ": trajectories.csv differ (" << ta.size() << " vs "
                          << tb.size() << " bytes)";
    EXPECT_EQ(ReadFile(dds + "/episodes.csv"), ReadFile(inproc + "/episodes.csv"));
    fs::remove_all(dds);
    fs::remove_all(inproc);
  }
}

TEST(SwarmDds, KilledAgentIsRestartedAndRunFinishes) {
  const std::string out = MakeTempDir("kill");
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "40"});
  // Wait until the world ticks (the barrier passed), then kill agent 1.
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  while (ReadFile(out + "/logs/world.log").find("matched and ready") == std::string::npos) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "world never became ready";
    std::this_thread::sleep_for(milliseconds(50));
  }
  std::this_thread::sleep_for(milliseconds(200));
  const std::vector<pid_t> victims = ChildPids(swarm.pid(), {"swarm-agent", "--robot-id 1 "});
  ASSERT_EQ(victims.size(), 1u);
  ASSERT_EQ(kill(victims[0], SIGKILL), 0);
  const ProcessResult r = swarm.Wait(seconds(150));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  EXPECT_GE(m["restarts"].get<int>(), 1);
  EXPECT_EQ(m["episodes"], 40);
  EXPECT_NE(ReadFile(out + "/logs/agent_1.log").find("rejoining"), std::string::npos);
  fs::remove_all(out);
}

// The threads of `pid` that run an agent's ticks (robot_agent/agent_host_node.hpp, "Where a tick
// runs"): the loop's (the main thread) and Cyclone's receive thread of user data ("recvUC").
std::vector<pid_t> TickThreads(pid_t pid) {
  std::vector<pid_t> out;
  for (const auto& task : fs::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
    const pid_t tid = std::stoi(task.path().filename().string());
    std::string comm = ReadFile(task.path().string() + "/comm");
    while (!comm.empty() && comm.back() == '\n') comm.pop_back();
    if (tid == pid || comm == "recvUC") out.push_back(tid);
  }
  return out;
}

// Stalls the tick threads of `pid` for `how_long` with ptrace interrupts (state t), as a loop
// that stops answering while its process runs: the other DDS threads (discovery, timed events)
// still announce it and its lease. False if this machine forbids ptrace here.
bool StallTickThreads(pid_t pid, milliseconds how_long) {
  std::vector<pid_t> stopped;
  bool ok = true;
  for (pid_t tid : TickThreads(pid)) {
    if (ptrace(PTRACE_SEIZE, tid, nullptr, nullptr) != 0 ||
        ptrace(PTRACE_INTERRUPT, tid, nullptr, nullptr) != 0) {
      ok = false;
      break;
    }
    int status = 0;
    waitpid(tid, &status, __WALL);  // the interrupt stop
    stopped.push_back(tid);
  }
  if (ok) std::this_thread::sleep_for(how_long);
  for (pid_t tid : stopped) ok = ptrace(PTRACE_DETACH, tid, nullptr, nullptr) == 0 && ok;
  return ok && !stopped.empty();
}

TEST(SwarmDds, StalledAgentIsCountedInMetricsNotOnlyLogged) {
  const std::string out = MakeTempDir("stall");
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "40"});
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  while (ReadFile(out + "/logs/world.log").find("matched and ready") == std::string::npos) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "world never became ready";
    std::this_thread::sleep_for(milliseconds(50));
  }
  // The leader (robot 0) is every follower's in-neighbour: stall its ticks for 1.5 s. Not with
  // SIGSTOP: a stopped process is replaced within 100 ms (orchestrator/hung_agent_watch.hpp).
  // The ptrace stop is a debugger's (state t), which the no-progress rule leaves alone; it is a
  // hang only once the world has flagged its robot held for 1.5 s, which takes at least 2.5 s
  // here (2 missed ticks of 500 ms first): 1 s of margin.
  const std::vector<pid_t> victims = ChildPids(swarm.pid(), {"swarm-agent", "--robot-id 0 "});
  ASSERT_EQ(victims.size(), 1u);
  if (!StallTickThreads(victims[0], milliseconds(1500))) {
    kill(swarm.pid(), SIGKILL);
    GTEST_SKIP() << "ptrace is not permitted here: " << std::strerror(errno);
  }
  const ProcessResult r = swarm.Wait(seconds(150));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(out + "/metrics.json");
  // The world held the leader's commands, and the followers left its state out of Eq. 13: both
  // are in metrics.json, so the run is visibly not the in-process twin.
  EXPECT_GT(m["dds"]["held_commands"].get<int>(), 0);
  EXPECT_GT(m["dds"]["missed_neighbour_states"].get<int>(), 0);
  EXPECT_EQ(m["agent_restarts"], 0) << "a stall shorter than the hang rule was killed";
  fs::remove_all(out);
}

// Starts a long run and waits until its world ticks; returns the pids of its world and agents.
std::vector<pid_t> StartLongRun(Process& swarm, const std::string& out) {
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  while (ReadFile(out + "/logs/world.log").find("matched and ready") == std::string::npos) {
    if (std::chrono::steady_clock::now() >= deadline) return {};
    std::this_thread::sleep_for(milliseconds(50));
  }
  std::vector<pid_t> children = ChildPids(swarm.pid(), {"swarm-"});
  return children;
}

bool AllGone(const std::vector<pid_t>& pids, seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    bool any = false;
    // Zombies of a dead parent are reaped by init; kill(pid, 0) fails once they are gone.
    for (pid_t p : pids)
      any |= kill(p, 0) == 0 &&
             ReadFile("/proc/" + std::to_string(p) + "/stat").find(") Z") == std::string::npos;
    if (!any) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(milliseconds(50));
  }
}

TEST(SwarmDds, NoOrphanSurvivesKillNineOfTheOrchestrator) {
  const std::string out = MakeTempDir("orphan");
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "100000"});
  const std::vector<pid_t> children = StartLongRun(swarm, out);
  ASSERT_EQ(children.size(), 5u);
  ASSERT_EQ(kill(swarm.pid(), SIGKILL), 0);
  swarm.Wait(seconds(10));
  EXPECT_TRUE(AllGone(children, seconds(10)));
  for (pid_t p : children) kill(p, SIGKILL);  // never leave a stray process behind a failure
  fs::remove_all(out);
}

TEST(SwarmDds, SigtermStopsEveryProcess) {
  const std::string out = MakeTempDir("sigterm");
  Process swarm({kSwarm, "run", kSmall, "--out", out, "--progress", "off", "--episodes", "100000"});
  const std::vector<pid_t> children = StartLongRun(swarm, out);
  ASSERT_EQ(children.size(), 5u);
  ASSERT_EQ(kill(swarm.pid(), SIGTERM), 0);
  const ProcessResult r = swarm.Wait(seconds(20));
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_TRUE(AllGone(children, seconds(5)));
  for (pid_t p : children) kill(p, SIGKILL);
  fs::remove_all(out);
}

TEST(SwarmDds, RealtimeModeTicksOnTheWallClock) {
  const std::string dir = MakeTempDir("realtime");
  const std::string config = dir + "/realtime.yaml";
  std::ofstream(config) << ReadFile(kSmall) << "\nruntime:\n  mode: realtime\n  tick_hz: 40\n";
  const ProcessResult r = SwarmRun(config, dir + "/out", {"--episodes", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = ReadJson(dir + "/out/metrics.json");
  EXPECT_EQ(m["dds"]["mode"], "realtime");
  EXPECT_NEAR(m["ticks_per_second"].get<double>(), 40.0, 4.0);
  fs::remove_all(dir);
}

TEST(SwarmDds, DiscoveryTimeoutIsAClearError) {
  const std::string dir = MakeTempDir("discovery");
  const std::string config = dir + "/short.yaml";
  std::ofstream(config) << ReadFile(kSmall) << "\nruntime:\n  discovery_timeout_s: 0.001\n";
  const ProcessResult r = SwarmRun(config, dir + "/out", {}, seconds(60));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("world.log"), std::string::npos) << r.output;
  EXPECT_NE(ReadFile(dir + "/out/logs/world.log").find("discovery timeout"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SwarmDds, ConcurrentRunsDoNotSeeEachOther) {
  const std::string a = MakeTempDir("iso-a");
  const std::string b = MakeTempDir("iso-b");
  const std::string ref = MakeTempDir("iso-ref");
  const std::vector<std::string> args = {"--episodes", "2", "--progress", "off"};
  std::vector<std::string> argv_a = {kSwarm, "run", kSmall, "--out", a};
  std::vector<std::string> argv_b = {kSwarm, "run", kSmall, "--out", b, "--seed", "11"};
  argv_a.insert(argv_a.end(), args.begin(), args.end());
  argv_b.insert(argv_b.end(), args.begin(), args.end());
  Process pa(argv_a);
  Process pb(argv_b);
  const ProcessResult ra = pa.Wait(seconds(120));
  const ProcessResult rb = pb.Wait(seconds(120));
  ASSERT_EQ(ra.exit_code, 0) << ra.output;
  ASSERT_EQ(rb.exit_code, 0) << rb.output;
  const nlohmann::json ma = ReadJson(a + "/metrics.json");
  const nlohmann::json mb = ReadJson(b + "/metrics.json");
  EXPECT_NE(ma["dds"]["domain_id"], mb["dds"]["domain_id"]);
  // Each world matched only its own 4 agents (+ its orchestrator's monitor for world_state).
  for (const nlohmann::json* m : {&ma, &mb}) {
    EXPECT_EQ((*m)["dds"]["peak_command_writers"], 4);
    EXPECT_EQ((*m)["dds"]["peak_world_state_readers"], 5);
  }
  // And run b still reproduces its in-process reference exactly.
  const ProcessResult rr =
      SwarmRun(kSmall, ref, {"--episodes", "2", "--seed", "11", "--transport", "inproc"});
  ASSERT_EQ(rr.exit_code, 0) << rr.output;
  EXPECT_TRUE(ReadFile(b + "/trajectories.csv") == ReadFile(ref + "/trajectories.csv"));
  for (const std::string& d : {a, b, ref}) fs::remove_all(d);
}

TEST(DomainClaim, ClaimedIdIsRefusedAndAutoSkipsIt) {
  const std::string dir = MakeTempDir("claim");
  wire::DomainClaim first(-1, 5, dir);
  EXPECT_EQ(first.DomainId(), 5);
  EXPECT_THROW(wire::DomainClaim(5, 1, dir), std::runtime_error);
  wire::DomainClaim second(-1, 5, dir);
  EXPECT_EQ(second.DomainId(), 6);
  EXPECT_THROW(wire::DomainClaim(231, 1, dir), std::invalid_argument);
  fs::remove_all(dir);
}

// A copy of the small scenario with one line replaced (or the text given whole).
std::string WriteConfig(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the small scenario";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SwarmCli, BadConfigsExitTwoNamingTheFieldBeforeAnythingStarts) {
  const std::string dir = MakeTempDir("bad");
  const std::string good = ReadFile(kSmall);
  ASSERT_FALSE(good.empty());
  struct Case {
    std::string file;
    std::string text;
    std::string expect;  // must appear in the message
  };
  const std::vector<Case> cases = {
      {"empty.yaml", "", "empty.yaml"},
      {"invalid.yaml", "scenario: [unclosed\n", "invalid.yaml"},
      {"extra.yaml", good + "\nbogus_field: 1\n", "bogus_field"},
      {"radius.yaml", Replace(good, "radius_m: 0.1", "radius_m: -0.1"), "radius_m"},
      {"dt.yaml", Replace(good, "dt_s: 0.2", "dt_s: 0"), "dt_s"},
      {"type.yaml", Replace(good, "dt_s: 0.2", "dt_s: fast"), "dt_s"},
      {"topology.yaml", Replace(good, "topology: ", "topology: hypercube #"), "topology"},
  };
  for (const Case& c : cases) {
    const std::string path = WriteConfig(dir, c.file, c.text);
    const ProcessResult v = RunProcess({kSwarm, "validate", path}, seconds(20));
    EXPECT_EQ(v.exit_code, 2) << c.file << ": " << v.output;
    EXPECT_NE(v.output.find(c.expect), std::string::npos) << c.file << ": " << v.output;
    const std::string out = dir + "/out-" + c.file;
    const ProcessResult r = RunProcess({kSwarm, "run", path, "--out", out}, seconds(20));
    EXPECT_EQ(r.exit_code, 2) << c.file << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.file << ": the run folder was created";
  }
  const ProcessResult missing = RunProcess({kSwarm, "validate", dir + "/nope.yaml"}, seconds(20));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("nope.yaml"), std::string::npos) << missing.output;
  const ProcessResult episodes =
      RunProcess({kSwarm, "run", kSmall, "--out", dir + "/o", "--episodes", "0"}, seconds(20));
  EXPECT_EQ(episodes.exit_code, 2);
  EXPECT_NE(episodes.output.find("--episodes"), std::string::npos) << episodes.output;
  fs::remove_all(dir);
}

TEST(SwarmCli, HelpEverywhere) {
  for (const char* exe : {"swarm", "swarm-world", "swarm-agent"}) {
    const ProcessResult r = RunProcess({kBin + std::string(exe), "--help"}, seconds(10));
    EXPECT_EQ(r.exit_code, 0) << exe;
    EXPECT_NE(r.output.find("--"), std::string::npos) << exe;
  }
}

}  // namespace
}  // namespace swarm::integration

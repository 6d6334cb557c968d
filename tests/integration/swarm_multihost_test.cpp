// A run on several hosts (issue 9, `hosts:`): three Linux network namespaces, joined by veth
// pairs on a bridge inside the first, stand in for three machines. The orchestrator runs in the
// first (`ip netns exec H1 swarm run ...`, its local host) with the world and the learner; the
// robots run on the other two, started through `launcher: netns`. Each host's address exists
// only inside its namespace, so the run can only work if every process binds its own host's
// address and finds the others as unicast peers. The results are byte for byte the in-process
// run's, with and without DDS Security. Needs root and `ip` (CI runs as root): skipped otherwise.
// Every namespace (and with it every veth and the bridge) is removed at the end, also when a test
// fails.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "idl/cyclone_config.hpp"
#include "orchestrator/host_launch.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"
#include "run_equality.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using std::chrono::seconds;

const std::string kScenarios = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/";

// `prefix` followed by `n` (appended: "p" + std::to_string(n) makes GCC 12 warn falsely,
// -Wrestrict).
std::string Text(const char* prefix, long n) {
  std::string out = prefix;
  out += std::to_string(n);
  return out;
}

// Why the namespace tests cannot run here, or "".
std::string NamespaceSkipReason() {
  if (geteuid() != 0) return "network namespaces need root (CI runs as root)";
  if (orchestrator::FindProgram("ip").empty()) return "ip (iproute2) is not installed";
  return "";
}

// Three namespaces "bnl<pid>h1".."h3" (pid: unique per test run), h1 holding a bridge with
// 10.231.0.1/24 and a veth to each of the others (10.231.0.2 and .3). Deleted on destruction.
class HostNamespaces {
 public:
  HostNamespaces() {
    for (int i = 0; i < 3; ++i) {
      names_.push_back(Text("bnl", getpid()) + Text("h", i + 1));
      if (!Ip({"netns", "add", names_.back()})) return;
      created_ = i + 1;
      if (!Ip({"-n", names_.back(), "link", "set", "lo", "up"})) return;
    }
    const std::string& hub = names_[0];
    if (!Ip({"-n", hub, "link", "add", "br0", "type", "bridge"}) ||
        !Ip({"-n", hub, "addr", "add", Address(0) + "/24", "dev", "br0"}) ||
        !Ip({"-n", hub, "link", "set", "br0", "up"})) {
      return;
    }
    for (int i = 1; i < 3; ++i) {
      const std::string port = Text("p", i + 1);
      if (!Ip({"-n", hub, "link", "add", port, "type", "veth", "peer", "name", "e0", "netns",
               names_[static_cast<std::size_t>(i)]}) ||
          !Ip({"-n", hub, "link", "set", port, "master", "br0", "up"}) ||
          !Ip({"-n", names_[static_cast<std::size_t>(i)], "addr", "add", Address(i) + "/24",
               "dev", "e0"}) ||
          !Ip({"-n", names_[static_cast<std::size_t>(i)], "link", "set", "e0", "up"})) {
        return;
      }
    }
    ready_ = true;
  }
  ~HostNamespaces() {
    for (int i = 0; i < created_; ++i) Ip({"netns", "del", names_[static_cast<std::size_t>(i)]});
  }
  HostNamespaces(const HostNamespaces&) = delete;
  HostNamespaces& operator=(const HostNamespaces&) = delete;

  bool ready() const { return ready_; }
  const std::string& error() const { return error_; }
  const std::string& Name(int i) const { return names_.at(static_cast<std::size_t>(i)); }
  static std::string Address(int i) { return Text("10.231.0.", i + 1); }

  // `argv` run inside namespace i.
  std::vector<std::string> In(int i, const std::vector<std::string>& argv) const {
    std::vector<std::string> out = {orchestrator::FindProgram("ip").string(), "netns", "exec",
                                    Name(i)};
    out.insert(out.end(), argv.begin(), argv.end());
    return out;
  }

 private:
  bool Ip(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {orchestrator::FindProgram("ip").string()};
    argv.insert(argv.end(), args.begin(), args.end());
    const ProcessResult r = RunProcess(argv, seconds(20));
    if (r.exit_code != 0) error_ += "ip failed: " + r.output;
    return r.exit_code == 0;
  }

  std::vector<std::string> names_;
  int created_{0};
  bool ready_{false};
  std::string error_;
};

// The `hosts:` section: world and learner on h1 (the orchestrator's own), robots 0-1 on h2 and
// 2-3 on h3, both through `launcher: netns`.
std::string HostsSection(const HostNamespaces& ns) {
  std::string s = "hosts:\n  world: h1\n  learner: h1\n  machines:\n";
  s += "    - {name: h1, address: " + HostNamespaces::Address(0) + "}\n";
  for (int i = 1; i < 3; ++i) {
    s += Text("    - {name: h", i + 1) + ", address: " + HostNamespaces::Address(i) +
         ", launcher: netns, target: " + ns.Name(i) + Text(", robots: [", 2 * i - 2) +
         Text(", ", 2 * i - 1) + "]}\n";
  }
  return s;
}

std::string WriteConfig(const std::string& dir, const std::string& name,
                        const std::string& text) {
  const std::string path = dir + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// formation_opposite (4 robots) with the small, fast learner of swarm_hosts_test.cpp in sync
// mode, two robots per agent process.
std::string LearningText() {
  std::string text = ReadFile(kScenarios + "formation_opposite.yaml");
  const std::string from = "policy: consensus";
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), "policy: bnl-ids");
  return text +
         "learning:\n  mode: sync\n  hidden_sizes: [32, 32]\n  batch_size: 32\n"
         "  learning_starts: 50\n  replay_capacity: 5000\n  refit_samples: 2000\n"
         "  publish_every_episodes: 1\n  checkpoint_every_episodes: 2\n  sync_timeout_s: 60\n"
         "deployment:\n  robots_per_process: 2\n";
}

class SwarmMultiHost : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string why = NamespaceSkipReason(); !why.empty()) GTEST_SKIP() << why;
    ns_ = std::make_unique<HostNamespaces>();
    ASSERT_TRUE(ns_->ready()) << ns_->error();
    dir_ = MakeTempDir("multihost");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // `swarm ARGS` with the orchestrator inside h1.
  ProcessResult SwarmInH1(std::vector<std::string> args, seconds timeout = seconds(180)) {
    std::vector<std::string> argv = {kSwarm};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--progress", "off"});
    return RunProcess(ns_->In(0, argv), timeout);
  }
  static ProcessResult SwarmHere(std::vector<std::string> args) {
    std::vector<std::string> argv = {kSwarm};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--progress", "off"});
    return RunProcess(argv, seconds(180));
  }

  std::unique_ptr<HostNamespaces> ns_;
  std::string dir_;
};

TEST_F(SwarmMultiHost, ThreeHostsPlayTheInprocRunByteForByteWithAndWithoutSecurity) {
  const std::string config = WriteConfig(
      dir_, "three", ReadFile(kScenarios + "formation_opposite.yaml") + "\n" + HostsSection(*ns_));
  const std::vector<std::string> common = {"--episodes", "2", "--seed", "11"};
  const auto args = [&](const std::string& out, std::vector<std::string> more) {
    std::vector<std::string> a = {"run", config, "--out", dir_ + "/" + out};
    a.insert(a.end(), common.begin(), common.end());
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  const ProcessResult inproc = SwarmHere(args("inproc", {"--transport", "inproc"}));
  ASSERT_EQ(inproc.exit_code, 0) << inproc.output;

  std::vector<std::pair<std::string, std::vector<std::string>>> runs = {{"plain", {}}};
  if (!wire::SecurityPluginDir().empty()) runs.push_back({"secure", {"--secure"}});
  for (const auto& [name, more] : runs) {
    const ProcessResult r = SwarmInH1(args(name, more));
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_NE(r.output.find("network_isolation auto does not apply"), std::string::npos)
        << r.output;
    const std::string out = dir_ + "/" + name;
    const nlohmann::json m = ReadJson(out + "/metrics.json");
    EXPECT_EQ(m["processes"], 5) << name;  // world + 4 agents
    EXPECT_EQ(m["restarts"], 0) << name;
    EXPECT_EQ(m["dds"]["held_commands"], 0) << name << ": a timed-out command (overloaded?)";
    EXPECT_EQ(m["dds"]["missed_neighbour_states"], 0) << name;
    ExpectSameResults(out, dir_ + "/inproc", name + " (3 hosts) vs inproc");
  }
}

TEST_F(SwarmMultiHost, LearnerOnTheWorldsHostPlaysTheInprocRun) {
  const std::string config =
      WriteConfig(dir_, "learn", LearningText() + HostsSection(*ns_));
  const ProcessResult dds =
      SwarmInH1({"run", config, "--out", dir_ + "/dds", "--episodes", "3"});
  ASSERT_EQ(dds.exit_code, 0) << dds.output;
  const ProcessResult inproc = SwarmHere(
      {"run", config, "--out", dir_ + "/inproc", "--episodes", "3", "--transport", "inproc"});
  ASSERT_EQ(inproc.exit_code, 0) << inproc.output;
  const nlohmann::json m = ReadJson(dir_ + "/dds/metrics.json");
  EXPECT_EQ(m["processes"], 4);  // world + 2 agent processes + learner
  EXPECT_EQ(m["learner"]["final_version"], 3);
  EXPECT_FALSE(ReadFile(dir_ + "/dds/decisions.csv").empty());
  ExpectSameResults(dir_ + "/dds", dir_ + "/inproc", "bnl-ids on 3 hosts vs inproc");
}

// A host that does not answer, or lacks its address, is exit 2 naming it before anything starts.
TEST_F(SwarmMultiHost, UnreachableHostOrForeignAddressIsRefusedBeforeTheRun) {
  const std::string scenario = ReadFile(kScenarios + "formation_opposite.yaml") + "\n";
  std::string gone = HostsSection(*ns_);
  gone.replace(gone.find(ns_->Name(2)), ns_->Name(2).size(), ns_->Name(2) + "x");
  std::string foreign = HostsSection(*ns_);
  foreign.replace(foreign.find(HostNamespaces::Address(1) + ","),
                  HostNamespaces::Address(1).size(), "10.231.0.9");
  for (const auto& [name, hosts, words] :
       {std::tuple{"gone", gone, std::vector<std::string>{"hosts.machines[2]", "'h3'",
                                                            "unreachable"}},
        std::tuple{"foreign", foreign,
                   std::vector<std::string>{"hosts.machines[1]", "'h2'", "10.231.0.9"}}}) {
    const std::string out = dir_ + "/" + name;
    const ProcessResult r =
        SwarmInH1({"run", WriteConfig(dir_, name, scenario + hosts), "--out", out});
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.output;
    for (const std::string& w : words) {
      EXPECT_NE(r.output.find(w), std::string::npos) << name << ": " << w << "\n" << r.output;
    }
    EXPECT_FALSE(fs::exists(out)) << name << ": the run folder was created";
  }
  // The local host must have its address on the orchestrator's machine (here: outside h1).
  const ProcessResult outside = SwarmHere(
      {"run", WriteConfig(dir_, "outside", scenario + HostsSection(*ns_)), "--out",
       dir_ + "/outside"});
  EXPECT_EQ(outside.exit_code, 2) << outside.output;
  EXPECT_NE(outside.output.find("hosts.machines[0]"), std::string::npos) << outside.output;
  EXPECT_FALSE(fs::exists(dir_ + "/outside"));
}

// Every placement mistake is exit 2 with one line naming the field (no root needed: validation
// starts nothing).
TEST(SwarmMultiHostConfig, EveryPlacementMistakeIsExit2NamingTheField) {
  const std::string dir = MakeTempDir("multihost-bad");
  const std::string scenario = ReadFile(kScenarios + "formation_opposite.yaml") + "\n";
  // h2 and h3 are given by their fields after the name.
  const auto hosts = [](const std::string& world, const std::string& h2, const std::string& h3) {
    return "hosts:\n  world: " + world + "\n  machines:\n    - {name: h1, address: 10.231.0.1}\n" +
           "    - {name: h2, " + h2 + "}\n    - {name: h3, " + h3 + "}\n";
  };
  const std::string h2 = "address: 10.231.0.2, launcher: netns, target: n2, robots: ";
  const std::string h3 = "address: 10.231.0.3, launcher: ssh, target: me@m3, robots: ";
  const std::string good = hosts("h1", h2 + "[0, 1]", h3 + "[2, 3]");
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> cases = {
      {"unknown-world", hosts("h9", h2 + "[0, 1]", h3 + "[2, 3]"), {"hosts.world", "'h9'"}},
      {"unknown-learner",
       "hosts:\n  learner: h7\n" + good.substr(std::string("hosts:\n").size()),
       {"hosts.learner", "'h7'"}},
      {"twice", hosts("h1", h2 + "[0, 1]", h3 + "[1, 2, 3]"),
       {"hosts.machines[2].robots", "robot 1 is placed twice"}},
      {"nowhere", hosts("h1", h2 + "[0, 1]", h3 + "[2]"),
       {"hosts.machines", "robot 3 is placed on no host"}},
      {"outside", hosts("h1", h2 + "[0, 1]", h3 + "[2, 3, 4]"),
       {"hosts.machines[2].robots", "robot 4"}},
      {"split-process",
       "deployment:\n  robots_per_process: 2\n" + hosts("h1", h2 + "[0]", h3 + "[1, 2, 3]"),
       {"hosts.machines[2].robots", "shares an agent process"}},
      {"no-target", hosts("h1", h2 + "[0, 1]", "address: 10.231.0.3, launcher: ssh, robots: [2, 3]"),
       {"hosts.machines[2].target"}},
      {"bad-target", hosts("h1", h2 + "[0, 1]", "address: 10.231.0.3, launcher: ssh, target: -oProxyCommand=x, robots: [2, 3]"),
       {"hosts.machines[2].target"}},
      {"address", hosts("h1", "address: 10.231.0, launcher: netns, target: n2, robots: [0, 1]",
                        h3 + "[2, 3]"),
       {"hosts.machines[1].address", "IPv4"}},
      {"same-address",
       hosts("h1", "address: 10.231.0.1, launcher: netns, target: n2, robots: [0, 1]",
             h3 + "[2, 3]"),
       {"hosts.machines[1].address", "'h1'"}},
      {"same-name", "hosts:\n  world: h1\n  machines:\n    - {name: h1, address: 10.231.0.1}\n"
                    "    - {name: h1, " + h2 + "[0, 1, 2, 3]}\n",
       {"hosts.machines[1].name"}},
      {"two-local", hosts("h1", "address: 10.231.0.2, robots: [0, 1]", h3 + "[2, 3]"),
       {"hosts.machines", "exactly one host must have launcher local"}},
      {"launcher", hosts("h1", "address: 10.231.0.2, launcher: telnet, robots: [0, 1]",
                         h3 + "[2, 3]"),
       {"hosts.machines[1].launcher", "telnet"}},
      {"unknown-key", hosts("h1", h2 + "[0, 1], port: 22", h3 + "[2, 3]"),
       {"hosts.machines[1].port"}},
      {"no-hosts", "hosts:\n  world: h1\n", {"hosts.world", "hosts.machines is empty"}},
      {"isolation", good, {"runtime.network_isolation", "several hosts"}},
  };
  // The scenario's own runtime section, with network_isolation: required.
  std::string required = scenario;
  required.replace(required.find("runtime:\n"), 9, "runtime:\n  network_isolation: required\n");
  for (const auto& [name, text, words] : cases) {
    const std::string path = dir + "/" + name + ".yaml";
    std::ofstream(path) << (name == "isolation" ? required : scenario) << text;
    const ProcessResult v = RunProcess({kSwarm, "validate", path}, seconds(20));
    EXPECT_EQ(v.exit_code, 2) << name << ": " << v.output;
    for (const std::string& w : words) {
      EXPECT_NE(v.output.find(w), std::string::npos) << name << ": " << w << "\n" << v.output;
    }
    const std::string first_line = v.output.substr(0, v.output.find('\n'));
    EXPECT_EQ(first_line.size() + 1, v.output.size()) << name << ": one line:\n" << v.output;
  }
  std::ofstream(dir + "/good.yaml") << scenario << good;
  const ProcessResult ok = RunProcess({kSwarm, "validate", dir + "/good.yaml"}, seconds(20));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration

// Network isolation of a DDS run (issue 8): by default the run lives in its own network
// namespace, so none of its UDP sockets exists in the host's namespace (Cyclone binds them to
// 0.0.0.0); with runtime.network_isolation: off they do, which is what the first check detects.
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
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

// Socket inodes held open by process `pid` (its /proc/PID/fd links "socket:[N]").
std::set<std::string> SocketInodes(pid_t pid) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd")) {
    std::error_code ec;
    const std::string target = fs::read_symlink(e.path(), ec).string();
    if (!ec && target.rfind("socket:[", 0) == 0) out.insert(target.substr(8, target.size() - 9));
  }
  return out;
}

// Inodes of the UDP sockets listed in a /proc/.../net/udp{,6} table.
std::set<std::string> UdpInodes(const std::string& net_dir) {
  std::set<std::string> out;
  for (const char* table : {"/udp", "/udp6"}) {
    std::istringstream in(ReadFile(net_dir + table));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream cells(line);
      std::vector<std::string> f;
      for (std::string c; cells >> c;) f.push_back(c);
      // Columns: sl local rem st tx:rx tr:when retrnsmt uid timeout inode ...
      if (f.size() > 9) out.insert(f[9]);
    }
  }
  return out;
}

std::size_t CountIn(const std::set<std::string>& a, const std::set<std::string>& b) {
  std::size_t n = 0;
  for (const std::string& x : a) n += b.count(x);
  return n;
}

struct Observed {
  bool own_namespace{false};
  std::size_t sockets_in_host_table{0};  // the world's UDP sockets visible in the host's namespace
  std::size_t sockets_in_own_table{0};   // ... in the world's own namespace
  nlohmann::json metrics;
};

Observed ObserveRun(const std::string& config, const std::string& out) {
  Observed o;
  Process swarm({kSwarm, "run", config, "--out", out, "--progress", "off", "--episodes", "100000"});
  const auto deadline = std::chrono::steady_clock::now() + seconds(60);
  while (ReadFile(out + "/logs/world.log").find("matched and ready") == std::string::npos) {
    if (std::chrono::steady_clock::now() > deadline) return o;
    std::this_thread::sleep_for(milliseconds(20));
  }
  const std::vector<pid_t> world = ChildPids(swarm.pid(), {"swarm-world"});
  if (world.size() != 1) return o;
  const std::string proc = "/proc/" + std::to_string(world[0]);
  o.own_namespace = fs::read_symlink(proc + "/ns/net") != fs::read_symlink("/proc/self/ns/net");
  const std::set<std::string> sockets = SocketInodes(world[0]);
  o.sockets_in_host_table = CountIn(sockets, UdpInodes("/proc/self/net"));
  o.sockets_in_own_table = CountIn(sockets, UdpInodes(proc + "/net"));
  kill(swarm.pid(), SIGTERM);
  const ProcessResult r = swarm.Wait(seconds(20));
  EXPECT_EQ(r.exit_code, 130) << r.output;
  o.metrics = ReadJson(out + "/metrics.json");
  return o;
}

// Whether this machine lets a process make a network namespace (tried in a child).
bool CanUnshareNetwork() {
  const pid_t pid = fork();
  if (pid == 0) _exit(unshare(CLONE_NEWNET) == 0 ? 0 : 1);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST(SwarmIsolation, NoSocketOfARunIsInTheHostNetworkNamespace) {
  if (!CanUnshareNetwork()) GTEST_SKIP() << "no CAP_SYS_ADMIN here: runs fall back (announced)";
  const std::string dir = MakeTempDir("isolation");
  const Observed isolated = ObserveRun(kSmall, dir + "/isolated");
  EXPECT_TRUE(isolated.own_namespace);
  EXPECT_GT(isolated.sockets_in_own_table, 0u) << "the world has no UDP socket at all?";
  EXPECT_EQ(isolated.sockets_in_host_table, 0u);
  EXPECT_EQ(isolated.metrics["dds"]["network_isolation"], "private network namespace");

  // The same check sees the sockets when isolation is off (the test can fail).
  const std::string off = dir + "/off.yaml";
  std::ofstream(off) << ReadFile(kSmall) << "\nruntime:\n  network_isolation: off\n";
  const Observed shared = ObserveRun(off, dir + "/shared");
  EXPECT_FALSE(shared.own_namespace);
  EXPECT_GT(shared.sockets_in_host_table, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration

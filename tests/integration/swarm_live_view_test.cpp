// Watching a run live (issue 22): `swarm run --watch` serves the replay page's view at
// http://127.0.0.1:P/. In headless chromium the positions drawn at a streamed tick equal that
// tick's world_state (trajectories.csv, written from the same snapshots), with no console error.
// A DDS run lives in its own network namespace, yet its live view answers on the host's
// loopback and on no other address. `swarm echo` prints a running run's world_state samples as
// JSON lines, with and without --secure; `swarm topics` lists its topics with their writers.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cdp_client.hpp"
#include "headless_chromium.hpp"
#include "process_runner.hpp"
#include "swarm_command.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

const std::string kOpposite =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";
const std::string kLearn = std::string(BNL_SOURCE_DIR) + "/configs/experiments/formation_learn.yaml";

// The Fig. 7 opposite pattern on the wall clock at 50 ticks/s: a DDS run that lasts as long as
// the test needs without filling the disk (400 trajectory rows a second).
std::string RealtimeOpposite(const std::string& dir) {
  std::string yaml = ReadFile(kOpposite);
  const std::string lockstep = "  mode: lockstep";
  yaml.replace(yaml.find(lockstep), lockstep.size(), "  mode: realtime");
  const std::string path = dir + "/realtime_opposite.yaml";
  std::ofstream(path) << yaml;
  return path;
}

// observe.json of a running run, once it names what `key` needs (null after `timeout`).
json WaitForObserveFile(const std::string& run_dir, milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    const std::string text = ReadFile(run_dir + "/observe.json");
    if (!text.empty()) {
      const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
      if (j.is_object()) return j;
    }
    std::this_thread::sleep_for(milliseconds(50));
  }
  return json();
}

// The port of "http://127.0.0.1:P/".
int PortOf(const std::string& url) {
  return std::stoi(url.substr(url.rfind(':') + 1));
}

// GET `target` from address:port; the whole response ("" if the connection fails).
std::string HttpGet(const std::string& address, int port, const std::string& target) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, address.c_str(), &to.sin_addr);
  std::string response;
  if (connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0) {
    const std::string request = "GET " + target + " HTTP/1.1\r\nHost: x\r\n\r\n";
    if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) ==
        static_cast<ssize_t>(request.size())) {
      char buffer[4096];
      for (ssize_t n; (n = recv(fd, buffer, sizeof buffer, 0)) > 0;) response.append(buffer, n);
    }
  }
  close(fd);
  return response;
}

json LiveStatus(int port) {
  const std::string r = HttpGet("127.0.0.1", port, "/live.json");
  const std::size_t body = r.find("\r\n\r\n");
  if (body == std::string::npos) return json();
  return json::parse(r.substr(body + 4), nullptr, /*allow_exceptions=*/false);
}

// An IPv4 address of this host that is not loopback ("" if it has none).
std::string ExternalAddress() {
  ifaddrs* all = nullptr;
  if (getifaddrs(&all) != 0) return "";
  std::string out;
  for (ifaddrs* a = all; a != nullptr && out.empty(); a = a->ifa_next) {
    if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN];
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
    if (std::string(text).rfind("127.", 0) != 0) out = text;
  }
  freeifaddrs(all);
  return out;
}

bool EpisodeFinished(const std::string& run_dir, int episode) {
  std::istringstream in(ReadFile(run_dir + "/episodes.csv"));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(std::to_string(episode) + ",", 0) == 0) return true;
  }
  return false;
}

// trajectories.csv rows of one frame, in body order.
std::vector<std::vector<std::string>> FrameRows(const std::string& path, int episode, int tick) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);  // header
  const std::string prefix = std::to_string(episode) + "," + std::to_string(tick) + ",";
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// Ends a run the test started (SIGINT, as Ctrl-C) and checks that it stopped as interrupted.
// `swarm ARGS...` with its stdout alone (stderr to a file beside): what a pipe would get. Cyclone
// logs its warnings on stderr.
ProcessResult SwarmStdout(const std::vector<std::string>& args, const std::string& dir,
                          milliseconds timeout) {
  std::string command = kSwarm;
  for (const std::string& a : args) command += " '" + a + "'";
  return RunProcess({"/bin/sh", "-c", command + " 2>>'" + dir + "/stderr.txt'"}, timeout);
}

void Interrupt(Process& run) {
  kill(run.pid(), SIGINT);
  const ProcessResult r = run.Wait(seconds(90));
  EXPECT_EQ(r.exit_code, 130) << r.output;
}

TEST(SwarmLiveView, DrawnPositionsAtAStreamedTickEqualItsWorldState) {
  ASSERT_FALSE(ChromiumBinary().empty())
      << "chromium is not installed (tools/install_deps.sh installs Debian's chromium)";
  const std::string dir = MakeTempDir("live-view");
  const std::string run_dir = dir + "/run";
  // An in-process learning run (BNL-IDS trains between episodes: a few hundred ticks/s here),
  // with far more episodes than the test watches: it interrupts the run once it has what it
  // needs.
  Process run({kSwarm, "run", kLearn, "--out", run_dir, "--transport", "inproc", "--episodes",
               "100000", "--progress", "off", "--watch", "--port", "0"});
  const json observe = WaitForObserveFile(run_dir, seconds(60));
  ASSERT_TRUE(observe.is_object()) << "no observe.json";
  ASSERT_TRUE(observe["live_view"].is_string()) << observe.dump();
  const std::string url = observe["live_view"];
  EXPECT_EQ(url.rfind("http://127.0.0.1:", 0), 0u) << url;

  json drawn;
  std::vector<std::string> errors;
  {
    HeadlessChromium browser(dir + "/profile");
    ASSERT_GT(browser.Port(), 0) << "chromium wrote no DevToolsActivePort";
    CdpClient cdp(browser.Port(), browser.Path());
    const std::string session = OpenPage(cdp);
    cdp.Call("Page.navigate", {{"url", url}}, session);
    cdp.WaitEvent("Page.loadEventFired", session, seconds(20));
    // The page polls at 10 Hz; a busy machine may take a few seconds for the first frame.
    const auto deadline = Clock::now() + seconds(30);
    while (Clock::now() < deadline) {
      drawn = json::parse(Evaluate(cdp, session,
                                   "JSON.stringify({frame: window.replay.drawnFrame(), bodies: "
                                   "window.replay.drawnPositions(), title: document.title, "
                                   "rates: document.getElementById('live-rates').textContent, "
                                   "curve: !document.getElementById('curve').classList"
                                   ".contains('hidden')})")
                              .get<std::string>());
      if (!drawn["frame"]["episode"].is_null()) break;
      std::this_thread::sleep_for(milliseconds(100));
    }
    cdp.Drain(milliseconds(300));
    errors = ConsoleErrors(cdp.Events());
    CloseBrowser(cdp);
    EXPECT_EQ(browser.Wait(seconds(10)), 0);
  }
  ASSERT_FALSE(drawn["frame"]["episode"].is_null()) << "the live page drew no frame: " << drawn;
  EXPECT_TRUE(errors.empty()) << errors.size() << " console errors, first: " << errors.front();
  EXPECT_NE(drawn["title"].get<std::string>().find("live"), std::string::npos) << drawn["title"];
  EXPECT_NE(drawn["rates"].get<std::string>().find("finished episodes"), std::string::npos);
  // A learning run: the policy version and the training curve are shown.
  EXPECT_NE(drawn["rates"].get<std::string>().find("policy version"), std::string::npos)
      << drawn["rates"];
  EXPECT_TRUE(drawn["curve"].get<bool>());
  const int episode = drawn["frame"]["episode"], tick = drawn["frame"]["tick"];
  // The drawn episode reaches the files when it ends (a few hundred ticks; bounded by 60 s).
  const auto deadline = Clock::now() + seconds(60);
  while (!EpisodeFinished(run_dir, episode) && Clock::now() < deadline) {
    std::this_thread::sleep_for(milliseconds(50));
  }
  Interrupt(run);
  EXPECT_FALSE(fs::exists(run_dir + "/observe.json")) << "observe.json outlived the run";
  const auto rows = FrameRows(run_dir + "/trajectories.csv", episode, tick);
  ASSERT_EQ(rows.size(), drawn["bodies"].size())
      << "episode " << episode << " tick " << tick << " not in trajectories.csv";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& b = drawn["bodies"][i];
    EXPECT_EQ(b["id"], std::stoi(rows[i][2]));
    EXPECT_EQ(b["kind"], rows[i][3]);
    // Exact: the stream carries the shortest text of the world's doubles, as the CSV does.
    EXPECT_EQ(b["x"].get<double>(), std::strtod(rows[i][4].c_str(), nullptr)) << rows[i][4];
    EXPECT_EQ(b["y"].get<double>(), std::strtod(rows[i][5].c_str(), nullptr)) << rows[i][5];
    EXPECT_EQ(b["heading"].get<double>(), std::strtod(rows[i][8].c_str(), nullptr));
  }
  fs::remove_all(dir);
}

// One DDS run, in its own network namespace (the tests run as root, so runtime.network_isolation
// auto makes one): its live view answers on the host's loopback only, and `swarm echo` and
// `swarm topics` join it read-only.
TEST(SwarmLiveView, DdsRunInItsNamespaceIsWatchedOnLoopbackAndEchoed) {
  const std::string dir = MakeTempDir("live-dds");
  const std::string run_dir = dir + "/run";
  Process run({kSwarm, "run", RealtimeOpposite(dir), "--out", run_dir, "--episodes", "100000",
               "--progress", "off", "--watch", "--port", "0"});
  const json observe = WaitForObserveFile(run_dir, seconds(60));
  ASSERT_TRUE(observe.is_object()) << "no observe.json";
  ASSERT_TRUE(observe["dds"].is_object()) << observe.dump();
  EXPECT_FALSE(observe["dds"]["network_namespace"].is_null())
      << "the run is not in its own network namespace: " << observe.dump();
  const int port = PortOf(observe["live_view"]);

  // The first frame comes once discovery is done and the world ticks (bounded by 60 s).
  json status;
  const auto deadline = Clock::now() + seconds(60);
  while (Clock::now() < deadline) {
    status = LiveStatus(port);
    if (status.is_object() && !status["frame"].is_null()) break;
    std::this_thread::sleep_for(milliseconds(100));
  }
  ASSERT_TRUE(status.is_object() && !status["frame"].is_null()) << status;
  EXPECT_TRUE(status["running"].get<bool>());
  EXPECT_EQ(status["frame"]["bodies"].size(), 3 * status["frame"]["kinds"].size());
  if (const std::string external = ExternalAddress(); !external.empty()) {
    EXPECT_EQ(HttpGet(external, port, "/live.json"), "") << "the live view answers on " << external;
  }

  const ProcessResult echo = SwarmStdout(
      {"echo", run_dir, "swarm/world_state", "--count", "3", "--robot", "1"}, dir, seconds(60));
  ASSERT_EQ(echo.exit_code, 0) << echo.output << ReadFile(dir + "/stderr.txt");
  std::istringstream lines(echo.output);
  int samples = 0;
  for (std::string line; std::getline(lines, line);) {
    const json sample = json::parse(line, nullptr, /*allow_exceptions=*/false);
    ASSERT_TRUE(sample.is_object()) << "not a JSON line: " << line;
    EXPECT_EQ(sample["run_id"], observe["dds"]["run_id"]);
    ASSERT_EQ(sample["bodies"].size(), 1u) << line;  // --robot 1: its body only
    EXPECT_EQ(sample["bodies"][0]["id"], 1);
    EXPECT_EQ(sample["robots"][0]["robot_id"], 1);
    ++samples;
  }
  EXPECT_EQ(samples, 3) << echo.output;

  const ProcessResult topics = SwarmStdout({"topics", run_dir}, dir, seconds(60));
  ASSERT_EQ(topics.exit_code, 0) << topics.output;
  std::map<std::string, json> listed;
  std::istringstream topic_lines(topics.output);
  for (std::string line; std::getline(topic_lines, line);) {
    const json t = json::parse(line, nullptr, false);
    if (t.is_object()) listed[t["topic"]] = t;
  }
  EXPECT_EQ(listed.size(), 6u) << topics.output;
  EXPECT_GE(listed["swarm/world_state"]["writers"].get<int>(), 1) << topics.output;
  EXPECT_GE(listed["swarm/command"]["writers"].get<int>(), 4) << topics.output;  // one per robot

  const ProcessResult secure = RunProcess(
      {kSwarm, "echo", run_dir, "swarm/world_state", "--count", "1", "--secure"}, seconds(30));
  EXPECT_EQ(secure.exit_code, 2) << secure.output;
  EXPECT_NE(secure.output.find("does not use DDS Security"), std::string::npos) << secure.output;
  const ProcessResult typo =
      RunProcess({kSwarm, "echo", run_dir, "swarm/world_stat"}, seconds(30));
  EXPECT_EQ(typo.exit_code, 2) << typo.output;
  EXPECT_NE(typo.output.find("did you mean swarm/world_state"), std::string::npos) << typo.output;
  // The streamed frame is that tick's world_state: the world wrote the same doubles to
  // trajectories.csv (its episode is finished within one episode's 500 ticks at 50 Hz: 10 s,
  // bounded by 60 s).
  const int episode = status["frame"]["episode"], tick = status["frame"]["tick"];
  const auto finished_by = Clock::now() + seconds(60);
  while (!EpisodeFinished(run_dir, episode) && Clock::now() < finished_by) {
    std::this_thread::sleep_for(milliseconds(100));
  }
  Interrupt(run);
  const auto rows = FrameRows(run_dir + "/trajectories.csv", episode, tick);
  ASSERT_EQ(3 * rows.size(), status["frame"]["bodies"].size())
      << "episode " << episode << " tick " << tick << " not in trajectories.csv";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(status["frame"]["bodies"][3 * i].get<double>(), std::strtod(rows[i][4].c_str(), nullptr));
    EXPECT_EQ(status["frame"]["bodies"][3 * i + 1].get<double>(), std::strtod(rows[i][5].c_str(), nullptr));
    EXPECT_EQ(status["frame"]["bodies"][3 * i + 2].get<double>(), std::strtod(rows[i][8].c_str(), nullptr));
  }
  const ProcessResult gone =
      RunProcess({kSwarm, "echo", run_dir, "swarm/world_state"}, seconds(30));
  EXPECT_EQ(gone.exit_code, 2) << gone.output;
  EXPECT_NE(gone.output.find("no run is running"), std::string::npos) << gone.output;
  fs::remove_all(dir);
}

// A --secure run issues a read-only observer identity; `swarm echo --secure` reads world_state
// with it, and without --secure it is refused with the reason.
TEST(SwarmLiveView, EchoOfASecureRunUsesTheObserverIdentity) {
  const std::string dir = MakeTempDir("live-secure");
  const std::string run_dir = dir + "/run";
  Process run({kSwarm, "run", RealtimeOpposite(dir), "--out", run_dir, "--episodes", "100000",
               "--progress", "off", "--secure"});
  const json observe = WaitForObserveFile(run_dir, seconds(90));
  ASSERT_TRUE(observe.is_object()) << "no observe.json";
  EXPECT_TRUE(observe["dds"]["secure"].get<bool>());
  EXPECT_TRUE(fs::exists(run_dir + "/security/observer/cert.pem"));
  const ProcessResult plain =
      RunProcess({kSwarm, "echo", run_dir, "swarm/world_state", "--count", "1"}, seconds(30));
  EXPECT_EQ(plain.exit_code, 2) << plain.output;
  EXPECT_NE(plain.output.find("add --secure"), std::string::npos) << plain.output;
  const ProcessResult echo = SwarmStdout(
      {"echo", run_dir, "swarm/world_state", "--count", "2", "--secure"}, dir, seconds(90));
  ASSERT_EQ(echo.exit_code, 0) << echo.output << ReadFile(dir + "/stderr.txt");
  std::istringstream lines(echo.output);
  int samples = 0;
  for (std::string line; std::getline(lines, line);) {
    const json sample = json::parse(line, nullptr, /*allow_exceptions=*/false);
    ASSERT_TRUE(sample.is_object()) << "not a JSON line: " << line;
    EXPECT_EQ(sample["run_id"], observe["dds"]["run_id"]);
    EXPECT_EQ(sample["bodies"].size(), 8u);  // 4 robots, 4 obstacles (Fig. 7)
    ++samples;
  }
  EXPECT_EQ(samples, 2) << echo.output;
  Interrupt(run);
  fs::remove_all(dir);
}

// A port in use is refused before anything is created (exit 2, the port named).
TEST(SwarmLiveView, APortInUseIsRefusedBeforeTheRunStarts) {
  const std::string dir = MakeTempDir("live-port");
  const int holder = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(holder, reinterpret_cast<const sockaddr*>(&at), sizeof at), 0);
  ASSERT_EQ(listen(holder, 1), 0);
  socklen_t length = sizeof at;
  getsockname(holder, reinterpret_cast<sockaddr*>(&at), &length);
  const std::string port = std::to_string(ntohs(at.sin_port));
  const ProcessResult r =
      RunProcess({kSwarm, "run", kOpposite, "--out", dir + "/run", "--transport", "inproc",
                  "--episodes", "1", "--progress", "off", "--watch", "--port", port},
                 seconds(60));
  close(holder);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("127.0.0.1:" + port), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/run/config.yaml")) << "the run started";
  const ProcessResult no_watch = RunProcess(
      {kSwarm, "run", kOpposite, "--out", dir + "/run2", "--port", "9000"}, seconds(30));
  EXPECT_EQ(no_watch.exit_code, 2) << no_watch.output;  // --port needs --watch
  fs::remove_all(dir);
}

TEST(SwarmLiveView, HelpOfTopicsAndEcho) {
  for (const char* command : {"topics", "echo"}) {
    const ProcessResult r = RunProcess({kSwarm, command, "--help"}, seconds(30));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("--secure"), std::string::npos) << r.output;
  }
  for (const char* command : {"run", "eval"}) {
    const ProcessResult r = RunProcess({kSwarm, command, "--help"}, seconds(30));
    EXPECT_NE(r.output.find("--watch"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--port"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace swarm::integration

// The replay page in a real browser (issue 10): a short DDS evaluation of the shipped BNL-IDS
// policy writes replay.html; headless chromium (Debian's, tools/install_deps.sh), driven over
// the DevTools protocol, loads it and steps to three frames. The positions the page drew there
// equal trajectories.csv exactly, the decisions it shows equal decisions.csv, and the console
// shows no error; a deliberate exception and console.error at the end prove the console is
// really watched.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cdp_client.hpp"
#include "process_runner.hpp"

namespace swarm::integration {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

const std::string kSwarm = std::string(BNL_BINARY_DIR) + "/bin/swarm";
const std::string kOpposite =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";
const std::string kShipped = std::string(BNL_SOURCE_DIR) + "/models/bnl_ids_formation.ckpt";

std::vector<std::vector<std::string>> CsvRows(const std::string& path) {
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

using Frame = std::pair<int, int>;  // episode, tick

// trajectories.csv rows by frame, in file (body id) order.
std::map<Frame, std::vector<std::vector<std::string>>> ByFrame(const std::string& path) {
  std::map<Frame, std::vector<std::vector<std::string>>> out;
  for (auto& row : CsvRows(path)) out[{std::stoi(row[0]), std::stoi(row[1])}].push_back(row);
  return out;
}

std::string ChromiumBinary() {
  for (const char* p : {"/usr/lib/chromium/chromium", "/usr/bin/chromium"}) {
    if (fs::exists(p)) return p;
  }
  return "";
}

// Headless chromium on a free loopback port, with its own throw-away profile. The test closes it
// over CDP; the Process destructor kills it by its pid if it is still running.
class HeadlessChromium {
 public:
  explicit HeadlessChromium(const std::string& profile) : profile_(profile) {
    std::vector<std::string> argv = {ChromiumBinary(),
                                     "--headless",
                                     "--user-data-dir=" + profile,
                                     "--remote-debugging-port=0",
                                     "--disable-gpu",
                                     "--disable-dev-shm-usage",
                                     "--no-first-run",
                                     "--no-default-browser-check",
                                     "--disable-background-networking",
                                     "--disable-component-update",
                                     "--disable-sync",
                                     "--disable-extensions",
                                     "about:blank"};
    if (geteuid() == 0) argv.insert(argv.begin() + 1, "--no-sandbox");  // chromium refuses root
    process_ = std::make_unique<Process>(argv);
    // DevToolsActivePort: the port on line 1, the browser's WebSocket path on line 2.
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
      std::istringstream in(ReadFile(profile + "/DevToolsActivePort"));
      std::string port_line;
      if (std::getline(in, port_line) && std::getline(in, path_) && !path_.empty()) {
        port_ = std::stoi(port_line);
        return;
      }
      std::this_thread::sleep_for(milliseconds(50));
    }
  }
  ~HeadlessChromium() { fs::remove_all(profile_); }

  int Port() const { return port_; }
  const std::string& Path() const { return path_; }
  /// Waits for the browser to exit (it is killed by pid after `timeout`); its exit code.
  int Wait(milliseconds timeout) { return process_->Wait(timeout).exit_code; }

 private:
  std::string profile_;
  std::unique_ptr<Process> process_;
  int port_{-1};
  std::string path_;
};

// The console problems among the events: exceptions, console.error/assert, error log entries.
std::vector<std::string> ConsoleErrors(const std::vector<json>& events) {
  std::vector<std::string> out;
  for (const json& e : events) {
    const std::string method = e.value("method", "");
    const json params = e.value("params", json::object());
    if (method == "Runtime.exceptionThrown") {
      out.push_back("exception: " + params["exceptionDetails"].dump());
    } else if (method == "Runtime.consoleAPICalled" &&
               (params.value("type", "") == "error" || params.value("type", "") == "assert")) {
      out.push_back("console." + params.value("type", "") + ": " + params["args"].dump());
    } else if (method == "Log.entryAdded" && params["entry"].value("level", "") == "error") {
      out.push_back("log: " + params["entry"].dump());
    }
  }
  return out;
}

// Runs `expression` in the page; its value (returnByValue). A thrown exception fails the test.
json Evaluate(CdpClient& cdp, const std::string& session, const std::string& expression) {
  const json r =
      cdp.Call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}}, session);
  EXPECT_FALSE(r.contains("exceptionDetails")) << expression << ": " << r.dump();
  return r["result"].value("value", json());
}

TEST(SwarmReplayBrowser, DrawnPositionsMatchTrajectoriesWithoutConsoleErrors) {
  ASSERT_FALSE(ChromiumBinary().empty())
      << "chromium is not installed (tools/install_deps.sh installs Debian's chromium)";
  const std::string dir = MakeTempDir("replay-browser");
  const std::string run = dir + "/run";
  const ProcessResult eval =
      RunProcess({kSwarm, "eval", kOpposite, "--checkpoint", kShipped, "--out", run, "--episodes",
                  "2", "--seed", "7", "--progress", "off"},
                 seconds(120));
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  ASSERT_TRUE(fs::exists(run + "/replay.html"));
  const auto trajectories = ByFrame(run + "/trajectories.csv");
  std::map<Frame, std::vector<std::vector<std::string>>> decisions;
  bool some_zeta = false;
  for (auto& row : CsvRows(run + "/decisions.csv")) {
    some_zeta = some_zeta || !row[4].empty();
    decisions[{std::stoi(row[0]), std::stoi(row[1])}].push_back(row);
  }
  EXPECT_TRUE(some_zeta) << "the BNL-IDS agents recorded no zeta";
  const auto episodes = CsvRows(run + "/episodes.csv");
  ASSERT_EQ(episodes.size(), 2u);
  const int e0 = std::stoi(episodes[0][0]), ticks0 = std::stoi(episodes[0][2]);
  const int e1 = std::stoi(episodes[1][0]), ticks1 = std::stoi(episodes[1][2]);
  const std::vector<Frame> frames = {{e0, 0}, {e0, ticks0 / 2}, {e1, ticks1}};

  HeadlessChromium browser(dir + "/profile");
  ASSERT_GT(browser.Port(), 0) << "chromium wrote no DevToolsActivePort";
  {
    CdpClient cdp(browser.Port(), browser.Path());
    const std::string target =
        cdp.Call("Target.createTarget", {{"url", "about:blank"}})["targetId"];
    const std::string session =
        cdp.Call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}})["sessionId"];
    for (const char* domain : {"Runtime.enable", "Log.enable", "Page.enable"}) {
      cdp.Call(domain, json::object(), session);
    }
    cdp.Call("Page.navigate", {{"url", "file://" + fs::canonical(run + "/replay.html").string()}},
             session);
    cdp.WaitEvent("Page.loadEventFired", session, seconds(20));

    const json title = Evaluate(cdp, session, "document.getElementById('title').textContent");
    EXPECT_NE(title.get<std::string>().find("bnl-ids, seed 7, dds"), std::string::npos) << title;
    for (const auto& [episode, tick] : frames) {
      SCOPED_TRACE("episode " + std::to_string(episode) + " tick " + std::to_string(tick));
      const json drawn = json::parse(
          Evaluate(
              cdp, session,
              "window.replay.seek(" + std::to_string(episode) + ", " + std::to_string(tick) +
                  "); JSON.stringify({bodies: window.replay.drawnPositions(), decisions: "
                  "window.replay.drawnDecisions(), w: document.getElementById('arena').width, h: "
                  "document.getElementById('arena').height})")
              .get<std::string>());
      const auto& rows = trajectories.at({episode, tick});
      ASSERT_EQ(drawn["bodies"].size(), rows.size());
      std::vector<double> scales;
      const json& first = drawn["bodies"][0];
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const json& b = drawn["bodies"][i];
        EXPECT_EQ(b["id"], std::stoi(rows[i][2]));
        EXPECT_EQ(b["kind"], rows[i][3]);
        // Exact: the page draws the doubles trajectories.csv holds.
        EXPECT_EQ(b["x"].get<double>(), std::strtod(rows[i][4].c_str(), nullptr)) << rows[i][4];
        EXPECT_EQ(b["y"].get<double>(), std::strtod(rows[i][5].c_str(), nullptr)) << rows[i][5];
        EXPECT_EQ(b["heading"].get<double>(), std::strtod(rows[i][8].c_str(), nullptr));
        const double px = b["px"], py = b["py"];
        EXPECT_TRUE(px >= 0 && px <= drawn["w"].get<double>() && py >= 0 &&
                    py <= drawn["h"].get<double>())
            << b.dump();
        // One scale for x and y, y pointing up: the canvas is the world, undistorted.
        const double dx = b["x"].get<double>() - first["x"].get<double>();
        const double dy = b["y"].get<double>() - first["y"].get<double>();
        if (std::abs(dx) > 0.1) scales.push_back((px - first["px"].get<double>()) / dx);
        if (std::abs(dy) > 0.1) scales.push_back(-(py - first["py"].get<double>()) / dy);
      }
      ASSERT_FALSE(scales.empty());
      for (double s : scales) EXPECT_NEAR(s, scales[0], 1e-9 * scales[0]);
      EXPECT_GT(scales[0], 0.0);

      const json& shown = drawn["decisions"];
      ASSERT_EQ(shown.size(), 4u);  // one per formation robot
      const auto it = decisions.find({episode, tick});
      for (std::size_t i = 0; i < shown.size(); ++i) {
        if (it == decisions.end()) {  // the final snapshot: no decision
          EXPECT_TRUE(shown[i]["action"].is_null()) << shown[i];
          continue;
        }
        const auto& row = it->second.at(i);
        EXPECT_EQ(shown[i]["action"], std::stoi(row[3]));
        if (row[4].empty()) {
          EXPECT_TRUE(shown[i]["zeta"].is_null());
        } else {
          EXPECT_EQ(shown[i]["zeta"].get<double>(), std::strtod(row[4].c_str(), nullptr));
        }
      }
    }
    cdp.Drain(milliseconds(300));
    const std::vector<std::string> errors = ConsoleErrors(cdp.Events());
    EXPECT_TRUE(errors.empty()) << errors.size() << " console errors, first: " << errors.front();

    // The watch itself: a thrown exception and a console.error must show up.
    Evaluate(cdp, session,
             "setTimeout(() => { throw new Error('probe-exception'); }, 0); "
             "console.error('probe-console'); 0");
    cdp.Drain(milliseconds(500));
    const std::vector<std::string> probes = ConsoleErrors(cdp.Events());
    for (const char* probe : {"probe-console", "probe-exception"}) {
      bool seen = false;
      for (const std::string& p : probes) seen = seen || p.find(probe) != std::string::npos;
      EXPECT_TRUE(seen) << probe << " was not reported";
    }
    try {
      cdp.Call("Browser.close", json::object(), "", seconds(5));
    } catch (const std::runtime_error&) {
      // The browser may close the connection before it replies.
    }
  }
  EXPECT_EQ(browser.Wait(seconds(10)), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration

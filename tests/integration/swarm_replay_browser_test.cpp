// The replay page in a real browser (issue 10): a short DDS evaluation of the shipped BNL-IDS
// policy writes replay.html; headless chromium (Debian's, tools/install_deps.sh), driven over
// the DevTools protocol, loads it and steps to three frames. The positions the page drew there
// equal trajectories.csv exactly, the decisions it shows equal decisions.csv, and the console
// shows no error; a deliberate exception and console.error at the end prove the console is
// really watched. replay.html?episode=E&tick=T opens at that frame (issue 22). A scenario with
// four formations and a static box gets a legend entry for the box and one per formation, in
// hues far apart, with grey obstacles apart from the near-miss ring.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <cstdio>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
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

const std::string kOpposite =
    std::string(BNL_SOURCE_DIR) + "/configs/scenarios/formation_opposite.yaml";
const std::string kShipped = std::string(BNL_SOURCE_DIR) + "/models/bnl_ids_formation.ckpt";
const std::string kScale16 = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/scale_16.yaml";

// Hue [deg] and saturation [0, 1] of a CSS "rgb(r, g, b)" colour.
std::pair<double, double> HueSaturation(const std::string& css) {
  double r = 0, g = 0, b = 0;
  std::sscanf(css.c_str(), "rgb(%lf, %lf, %lf)", &r, &g, &b);
  r /= 255; g /= 255; b /= 255;
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b}), c = hi - lo;
  const double light = (hi + lo) / 2;
  const double saturation = c == 0 ? 0 : c / (1 - std::abs(2 * light - 1));
  double hue = 0;
  if (c > 0) {
    hue = hi == r ? std::fmod((g - b) / c, 6.0) : hi == g ? (b - r) / c + 2 : (r - g) / c + 4;
  }
  hue *= 60;
  return {hue < 0 ? hue + 360 : hue, saturation};
}

double HueDistance(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 360 - d);
}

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
    const std::string session = OpenPage(cdp);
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
    // replay.html?episode=E&tick=T opens at that frame; a frame not on the page is named in the
    // status line, and the page opens at its first frame without an error.
    const std::string page = "file://" + fs::canonical(run + "/replay.html").string();
    // (Each in a page of its own: a session's first load event is then that page's.)
    const int tick = ticks1 / 3;
    const std::string at_frame = OpenPage(cdp);
    cdp.Call("Page.navigate",
             {{"url", page + "?episode=" + std::to_string(e1) + "&tick=" + std::to_string(tick)}},
             at_frame);
    cdp.WaitEvent("Page.loadEventFired", at_frame, seconds(20));
    const json opened = json::parse(
        Evaluate(cdp, at_frame, "JSON.stringify(window.replay.drawnFrame())").get<std::string>());
    EXPECT_EQ(opened["episode"], e1);
    EXPECT_EQ(opened["tick"], tick);
    const std::string off_page = OpenPage(cdp);
    cdp.Call("Page.navigate", {{"url", page + "?episode=999&tick=1"}}, off_page);
    cdp.WaitEvent("Page.loadEventFired", off_page, seconds(20));
    const std::string status =
        Evaluate(cdp, off_page, "document.getElementById('status').textContent");
    EXPECT_NE(status.find("episode 999 is not on this page"), std::string::npos) << status;
    // The legend names the obstacles and the near-miss ring apart.
    const std::string legend =
        Evaluate(cdp, off_page, "document.getElementById('legend').textContent");
    EXPECT_NE(legend.find("dynamic obstacle"), std::string::npos) << legend;
    EXPECT_NE(legend.find("near miss"), std::string::npos) << legend;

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
    CloseBrowser(cdp);
  }
  EXPECT_EQ(browser.Wait(seconds(10)), 0);
  fs::remove_all(dir);
}

// Four formations and a static box (scale_16 with one box added): the legend has an entry for the
// box and one per formation, the formations' hues are far apart, and neither the obstacles (grey)
// nor any formation is near the orange of the near-miss ring or the red of the collision ring.
TEST(SwarmReplayBrowser, LegendNamesBoxesAndFormationsInColoursApart) {
  ASSERT_FALSE(ChromiumBinary().empty()) << "chromium is not installed";
  const std::string dir = MakeTempDir("replay-colours");
  std::string yaml = ReadFile(kScale16);
  const std::string scenario = "scenario:\n";
  yaml.insert(yaml.find(scenario) + scenario.size(),
              "  static_boxes: [{center_m: [0.0, 10.0], size_m: [2.0, 1.0]}]\n");
  std::ofstream(dir + "/boxed.yaml") << yaml;
  const ProcessResult r = RunProcess({kSwarm, "run", dir + "/boxed.yaml", "--out", dir + "/run",
                                      "--transport", "inproc", "--episodes", "1", "--progress",
                                      "off"},
                                     seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  HeadlessChromium browser(dir + "/profile");
  ASSERT_GT(browser.Port(), 0) << "chromium wrote no DevToolsActivePort";
  json legend;
  {
    CdpClient cdp(browser.Port(), browser.Path());
    const std::string session = OpenPage(cdp);
    cdp.Call("Page.navigate",
             {{"url", "file://" + fs::canonical(dir + "/run/replay.html").string()}}, session);
    cdp.WaitEvent("Page.loadEventFired", session, seconds(20));
    legend = json::parse(
        Evaluate(cdp, session,
                 "JSON.stringify([...document.querySelectorAll('#legend div')].map((d) => ({text: "
                 "d.textContent, colour: d.querySelector('.swatch') ? "
                 "getComputedStyle(d.querySelector('.swatch')).backgroundColor : null})))")
            .get<std::string>());
    cdp.Drain(milliseconds(300));
    const std::vector<std::string> errors = ConsoleErrors(cdp.Events());
    EXPECT_TRUE(errors.empty()) << errors.size() << " console errors, first: " << errors.front();
    CloseBrowser(cdp);
  }
  EXPECT_EQ(browser.Wait(seconds(10)), 0);
  std::vector<double> formation_hues;
  std::optional<std::pair<double, double>> obstacle, box, near_miss, collision;
  for (const json& entry : legend) {
    const std::string text = entry["text"];
    if (entry["colour"].is_null()) continue;
    const std::pair<double, double> hs = HueSaturation(entry["colour"]);
    if (text.rfind("formation ", 0) == 0 && text.find(" robot") != std::string::npos) {
      formation_hues.push_back(hs.first);
    }
    if (text == "dynamic obstacle") obstacle = hs;
    if (text == "static box") box = hs;
    if (text.find("near miss") != std::string::npos) near_miss = hs;
    if (text.find("collision") != std::string::npos) collision = hs;
  }
  ASSERT_EQ(formation_hues.size(), 4u) << legend.dump();
  ASSERT_TRUE(obstacle && box && near_miss && collision) << legend.dump();
  // 30 degrees: two hues that far apart are told apart at a glance (the palette's are >= 55).
  for (std::size_t i = 0; i < formation_hues.size(); ++i) {
    for (std::size_t j = i + 1; j < formation_hues.size(); ++j) {
      EXPECT_GE(HueDistance(formation_hues[i], formation_hues[j]), 30.0) << legend.dump();
    }
    EXPECT_GE(HueDistance(formation_hues[i], near_miss->first), 30.0) << legend.dump();
    EXPECT_GE(HueDistance(formation_hues[i], collision->first), 30.0) << legend.dump();
  }
  // Obstacles and boxes are greys (saturation below 0.1), the rings strongly coloured.
  EXPECT_LT(obstacle->second, 0.1) << legend.dump();
  EXPECT_LT(box->second, 0.1) << legend.dump();
  EXPECT_GT(near_miss->second, 0.8) << legend.dump();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::integration

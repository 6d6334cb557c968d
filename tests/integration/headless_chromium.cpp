#include "headless_chromium.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace swarm::integration {

namespace fs = std::filesystem;
using nlohmann::json;

std::string ChromiumBinary() {
  for (const char* p : {"/usr/lib/chromium/chromium", "/usr/bin/chromium"}) {
    if (fs::exists(p)) return p;
  }
  return "";
}

HeadlessChromium::HeadlessChromium(const std::string& profile) : profile_(profile) {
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
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline) {
    std::istringstream in(ReadFile(profile + "/DevToolsActivePort"));
    std::string port_line;
    if (std::getline(in, port_line) && std::getline(in, path_) && !path_.empty()) {
      port_ = std::stoi(port_line);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

HeadlessChromium::~HeadlessChromium() { fs::remove_all(profile_); }

std::string OpenPage(CdpClient& cdp) {
  const std::string target = cdp.Call("Target.createTarget", {{"url", "about:blank"}})["targetId"];
  const std::string session =
      cdp.Call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}})["sessionId"];
  for (const char* domain : {"Runtime.enable", "Log.enable", "Page.enable"}) {
    cdp.Call(domain, json::object(), session);
  }
  return session;
}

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

json Evaluate(CdpClient& cdp, const std::string& session, const std::string& expression) {
  const json r =
      cdp.Call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}}, session);
  EXPECT_FALSE(r.contains("exceptionDetails")) << expression << ": " << r.dump();
  return r["result"].value("value", json());
}

void CloseBrowser(CdpClient& cdp) {
  try {
    cdp.Call("Browser.close", json::object(), "", std::chrono::seconds(5));
  } catch (const std::runtime_error&) {
    // The browser may close the connection before it replies.
  }
}

}  // namespace swarm::integration

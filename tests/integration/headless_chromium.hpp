#pragma once
/// Test helper: Debian's headless chromium driven over the DevTools protocol (cdp_client.hpp),
/// shared by the replay page test and the live view test.

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cdp_client.hpp"
#include "process_runner.hpp"

namespace swarm::integration {

/// The chromium binary, or "" when it is not installed (tools/install_deps.sh installs it).
std::string ChromiumBinary();

/// Headless chromium on a free loopback port, with its own throw-away profile. Close it over
/// CDP (Browser.close); the Process destructor kills it by its pid if it is still running.
class HeadlessChromium {
 public:
  explicit HeadlessChromium(const std::string& profile);
  ~HeadlessChromium();
  HeadlessChromium(const HeadlessChromium&) = delete;
  HeadlessChromium& operator=(const HeadlessChromium&) = delete;

  int Port() const { return port_; }  ///< -1 when chromium wrote no DevToolsActivePort in 20 s
  const std::string& Path() const { return path_; }
  /// Waits for the browser to exit (it is killed by pid after `timeout`); its exit code.
  int Wait(std::chrono::milliseconds timeout) { return process_->Wait(timeout).exit_code; }

 private:
  std::string profile_;
  std::unique_ptr<Process> process_;
  int port_{-1};
  std::string path_;
};

/// A page target with Runtime, Log and Page enabled; returns its flat-mode session id.
std::string OpenPage(CdpClient& cdp);

/// The console problems among the events: exceptions, console.error/assert, error log entries.
std::vector<std::string> ConsoleErrors(const std::vector<nlohmann::json>& events);

/// Runs `expression` in the page; its value (returnByValue). A thrown exception fails the test.
nlohmann::json Evaluate(CdpClient& cdp, const std::string& session, const std::string& expression);

/// Browser.close (the browser may drop the connection before it replies).
void CloseBrowser(CdpClient& cdp);

}  // namespace swarm::integration

#pragma once
/// Test helper: a minimal Chrome DevTools Protocol client for a headless chromium on loopback.
/// It speaks the client side of RFC 6455 WebSocket (masked text frames out; unmasked text,
/// continuation, ping and close frames in) over one TCP connection to 127.0.0.1 and exchanges
/// CDP's JSON messages: commands {id, method, params[, sessionId]}, their replies, and events.
/// Events that arrive while a reply is awaited are kept, in arrival order.

#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace swarm::integration {

class CdpClient {
 public:
  /// Connects to ws://127.0.0.1:<port><path> (path as in chromium's DevToolsActivePort file).
  /// Throws std::runtime_error if the connection or the WebSocket handshake fails.
  CdpClient(int port, const std::string& path);
  ~CdpClient();
  CdpClient(const CdpClient&) = delete;
  CdpClient& operator=(const CdpClient&) = delete;

  /// Sends `method` with `params` (on `session`, a flat-mode sessionId, if not empty) and waits
  /// for its reply. Returns the reply's "result"; throws std::runtime_error for an error reply,
  /// a closed connection or no reply within `timeout`.
  nlohmann::json Call(const std::string& method, const nlohmann::json& params,
                      const std::string& session = "",
                      std::chrono::milliseconds timeout = std::chrono::seconds(10));

  /// The first event `method` (on `session` if not empty) received, kept or awaited. Returns its
  /// params; throws std::runtime_error if none came within `timeout`.
  nlohmann::json WaitEvent(const std::string& method, const std::string& session,
                           std::chrono::milliseconds timeout);

  /// Reads what has arrived in the next `time` (events are kept).
  void Drain(std::chrono::milliseconds time);

  /// Every event received so far ({method, params, sessionId?}).
  const std::vector<nlohmann::json>& Events() const { return events_; }

 private:
  void SendText(const std::string& text);
  // One whole message (continuations joined); nullopt at the deadline. Answers pings.
  std::optional<std::string> ReadMessage(std::chrono::steady_clock::time_point deadline);
  // At least `n` bytes in buffer_ by the deadline (false if not).
  bool Fill(std::size_t n, std::chrono::steady_clock::time_point deadline);
  void SendFrame(std::uint8_t opcode, const std::string& payload);

  int fd_{-1};
  int next_id_{1};
  std::uint32_t mask_state_{0x9E3779B9u};
  std::string buffer_;
  std::vector<nlohmann::json> events_;
};

}  // namespace swarm::integration

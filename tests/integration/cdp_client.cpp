#include "cdp_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace swarm::integration {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint8_t kContinuation = 0x0;
constexpr std::uint8_t kText = 0x1;
constexpr std::uint8_t kClose = 0x8;
constexpr std::uint8_t kPing = 0x9;
constexpr std::uint8_t kPong = 0xA;

int RemainingMs(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

void SendAll(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("CdpClient: send failed");
    sent += static_cast<std::size_t>(n);
  }
}

}  // namespace

CdpClient::CdpClient(int port, const std::string& path) {
  fd_ = socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) throw std::runtime_error("CdpClient: socket failed");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd_);
    fd_ = -1;
    throw std::runtime_error("CdpClient: cannot connect to 127.0.0.1:" + std::to_string(port));
  }
  // The key is any 16 bytes in base64 (RFC 6455 §4.1); the server's accept value is not checked.
  SendAll(fd_,
          "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
              "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
              "Sec-WebSocket-Key: YnNsLXN3YXJtLXJlcGxheQ==\r\nSec-WebSocket-Version: 13\r\n\r\n");
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  std::size_t end = std::string::npos;
  while ((end = buffer_.find("\r\n\r\n")) == std::string::npos) {
    if (!Fill(buffer_.size() + 1, deadline)) {
      close(fd_);
      fd_ = -1;
      throw std::runtime_error("CdpClient: no WebSocket handshake reply");
    }
  }
  const std::string head = buffer_.substr(0, end);
  buffer_.erase(0, end + 4);
  if (head.find(" 101 ") == std::string::npos) {
    close(fd_);
    fd_ = -1;
    throw std::runtime_error("CdpClient: handshake refused: " + head.substr(0, head.find('\r')));
  }
}

CdpClient::~CdpClient() {
  if (fd_ >= 0) close(fd_);
}

bool CdpClient::Fill(std::size_t n, Clock::time_point deadline) {
  char chunk[65536];
  while (buffer_.size() < n) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = poll(&p, 1, RemainingMs(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) return false;
    const ssize_t got = recv(fd_, chunk, sizeof chunk, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) throw std::runtime_error("CdpClient: connection closed by the browser");
    buffer_.append(chunk, static_cast<std::size_t>(got));
  }
  return true;
}

void CdpClient::SendFrame(std::uint8_t opcode, const std::string& payload) {
  std::string frame;
  frame.push_back(static_cast<char>(0x80 | opcode));  // FIN
  const std::size_t size = payload.size();
  if (size < 126) {
    frame.push_back(static_cast<char>(0x80 | size));  // masked
  } else if (size <= 0xFFFF) {
    frame.push_back(static_cast<char>(0x80 | 126));
    frame.push_back(static_cast<char>(size >> 8));
    frame.push_back(static_cast<char>(size & 0xFF));
  } else {
    frame.push_back(static_cast<char>(0x80 | 127));
    for (int shift = 56; shift >= 0; shift -= 8) {
      frame.push_back(static_cast<char>((static_cast<std::uint64_t>(size) >> shift) & 0xFF));
    }
  }
  // Clients must mask every frame (RFC 6455 §5.3); the key need not be secret here.
  mask_state_ = mask_state_ * 1664525u + 1013904223u;
  const char mask[4] = {static_cast<char>(mask_state_ >> 24), static_cast<char>(mask_state_ >> 16),
                        static_cast<char>(mask_state_ >> 8), static_cast<char>(mask_state_)};
  frame.append(mask, 4);
  for (std::size_t i = 0; i < size; ++i)
    frame.push_back(static_cast<char>(payload[i] ^ mask[i % 4]));
  SendAll(fd_, frame);
}

void CdpClient::SendText(const std::string& text) { SendFrame(kText, text); }

std::optional<std::string> CdpClient::ReadMessage(Clock::time_point deadline) {
  std::string message;
  for (;;) {
    if (!Fill(2, deadline)) return std::nullopt;
    const auto b0 = static_cast<std::uint8_t>(buffer_[0]);
    const auto b1 = static_cast<std::uint8_t>(buffer_[1]);
    std::size_t header = 2;
    std::uint64_t size = b1 & 0x7F;
    if (size == 126) {
      header = 4;
    } else if (size == 127) {
      header = 10;
    }
    if ((b1 & 0x80) != 0) header += 4;  // a masked server frame: not expected, but legal to read
    if (!Fill(header, deadline)) return std::nullopt;
    if (size == 126) {
      size = (static_cast<std::uint64_t>(static_cast<std::uint8_t>(buffer_[2])) << 8) |
             static_cast<std::uint8_t>(buffer_[3]);
    } else if (size == 127) {
      size = 0;
      for (int i = 2; i < 10; ++i) size = (size << 8) | static_cast<std::uint8_t>(buffer_[i]);
    }
    if (!Fill(header + size, deadline)) return std::nullopt;
    std::string payload = buffer_.substr(header, size);
    if ((b1 & 0x80) != 0) {
      const std::string mask = buffer_.substr(header - 4, 4);
      for (std::size_t i = 0; i < payload.size(); ++i) payload[i] ^= mask[i % 4];
    }
    buffer_.erase(0, header + size);
    const std::uint8_t opcode = b0 & 0x0F;
    if (opcode == kPing) {
      SendFrame(kPong, payload);
      continue;
    }
    if (opcode == kClose) throw std::runtime_error("CdpClient: the browser closed the connection");
    if (opcode != kText && opcode != kContinuation) continue;
    message += payload;
    if ((b0 & 0x80) != 0) return message;
  }
}

nlohmann::json CdpClient::Call(const std::string& method, const nlohmann::json& params,
                               const std::string& session, std::chrono::milliseconds timeout) {
  const int id = next_id_++;
  nlohmann::json command = {{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) command["sessionId"] = session;
  SendText(command.dump());
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const std::optional<std::string> text = ReadMessage(deadline);
    if (!text) throw std::runtime_error("CdpClient: no reply to " + method);
    nlohmann::json m = nlohmann::json::parse(*text);
    if (!m.contains("id")) {
      events_.push_back(std::move(m));
      continue;
    }
    if (m["id"] != id) continue;
    if (m.contains("error")) {
      throw std::runtime_error("CdpClient: " + method + " failed: " + m["error"].dump());
    }
    return m.value("result", nlohmann::json::object());
  }
}

nlohmann::json CdpClient::WaitEvent(const std::string& method, const std::string& session,
                                    std::chrono::milliseconds timeout) {
  const auto matches = [&](const nlohmann::json& e) {
    return e.value("method", "") == method &&
           (session.empty() || e.value("sessionId", "") == session);
  };
  for (const nlohmann::json& e : events_) {
    if (matches(e)) return e.value("params", nlohmann::json());
  }
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const std::optional<std::string> text = ReadMessage(deadline);
    if (!text) throw std::runtime_error("CdpClient: no " + method + " event");
    nlohmann::json m = nlohmann::json::parse(*text);
    if (m.contains("id")) continue;  // a late reply nobody waits for
    events_.push_back(m);
    if (matches(m)) return m.value("params", nlohmann::json());
  }
}

void CdpClient::Drain(std::chrono::milliseconds time) {
  const auto deadline = Clock::now() + time;
  while (const std::optional<std::string> text = ReadMessage(deadline)) {
    nlohmann::json m = nlohmann::json::parse(*text);
    if (!m.contains("id")) events_.push_back(std::move(m));
  }
}

}  // namespace swarm::integration

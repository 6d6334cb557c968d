#include "orchestrator/loopback_http_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swarm::orchestrator {

namespace {

// A client that sends nothing (or never finishes its request) is dropped after this long, so it
// cannot hold the one serving thread.
constexpr int kClientTimeoutMs = 2000;

const char* ReasonPhrase(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 431: return "Request Header Fields Too Large";
    default: return "Internal Server Error";
  }
}

void SendAll(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the client went away: nothing to answer to
    sent += static_cast<std::size_t>(n);
  }
}

void Respond(int fd, const HttpResponse& r) {
  std::string head = "HTTP/1.1 " + std::to_string(r.status) + " " + ReasonPhrase(r.status) +
                     "\r\nContent-Type: " + r.content_type +
                     "\r\nContent-Length: " + std::to_string(r.body.size()) +
                     "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
  SendAll(fd, head + r.body);
}

HttpResponse Plain(int status, const std::string& text) {
  return {status, "text/plain; charset=utf-8", text + "\n"};
}

}  // namespace

LoopbackHttpServer::LoopbackHttpServer(int port, HttpHandler handler)
    : handler_(std::move(handler)) {
  const std::string where = "live view: 127.0.0.1:" + std::to_string(port) + ": ";
  if (port < 0 || port > 65535) throw std::runtime_error(where + "not a TCP port (0..65535)");
  listener_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listener_ < 0) throw std::runtime_error(where + "socket: " + std::strerror(errno));
  const int on = 1;
  setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (bind(listener_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0 ||
      listen(listener_, 16) != 0 || pipe2(stop_, O_CLOEXEC) != 0) {
    const std::string why = std::strerror(errno);
    close(listener_);
    throw std::runtime_error(where + "cannot listen: " + why);
  }
  socklen_t length = sizeof address;
  getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
  thread_ = std::thread([this] { Serve(); });
}

LoopbackHttpServer::~LoopbackHttpServer() {
  const char byte = 0;
  while (write(stop_[1], &byte, 1) < 0 && errno == EINTR) {
  }
  thread_.join();
  close(listener_);
  close(stop_[0]);
  close(stop_[1]);
}

void LoopbackHttpServer::Serve() {
  for (;;) {
    pollfd fds[2] = {{listener_, POLLIN, 0}, {stop_[0], POLLIN, 0}};
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if (fds[1].revents != 0) return;
    if ((fds[0].revents & POLLIN) == 0) continue;
    const int connection = accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
    if (connection < 0) continue;  // the client gave up before we took it
    Answer(connection);
    close(connection);
  }
}

void LoopbackHttpServer::Answer(int connection) const {
  timeval timeout{kClientTimeoutMs / 1000, (kClientTimeoutMs % 1000) * 1000};
  setsockopt(connection, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  std::string request;
  char buffer[2048];
  while (request.find("\r\n\r\n") == std::string::npos) {
    if (request.size() > kMaxRequestBytes) {
      Respond(connection, Plain(431, "request too large"));
      return;
    }
    const ssize_t n = recv(connection, buffer, sizeof buffer, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // closed or timed out before a whole request
    request.append(buffer, static_cast<std::size_t>(n));
  }
  // Request line: METHOD SP TARGET SP VERSION.
  const std::size_t line_end = request.find("\r\n");
  const std::string line = request.substr(0, line_end);
  const std::size_t first = line.find(' ');
  const std::size_t second = first == std::string::npos ? first : line.find(' ', first + 1);
  if (second == std::string::npos) {
    Respond(connection, Plain(400, "malformed request line"));
    return;
  }
  if (line.substr(0, first) != "GET") {
    Respond(connection, Plain(405, "only GET is served"));
    return;
  }
  // The top of this thread: an exception here would end the process, so it becomes a 500 that
  // names it.
  try {
    Respond(connection, handler_(line.substr(first + 1, second - first - 1)));
  } catch (const std::exception& e) {
    Respond(connection, Plain(500, e.what()));
  }
}

}  // namespace swarm::orchestrator

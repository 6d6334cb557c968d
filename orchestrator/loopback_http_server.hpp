#pragma once
/// A minimal HTTP/1.1 server on 127.0.0.1 for the live view of a run (orchestrator/live_view.hpp),
/// on POSIX sockets, with one thread of its own. It answers GET requests only, one request per
/// connection (`Connection: close`), with what `handler` returns for the request target; anything
/// else gets 405, a request larger than kMaxRequestBytes 431. It never reads a body.
///
/// Loopback only, also for a run in its own network namespace (network_isolation.hpp): the
/// listening socket is made and bound when the object is constructed, so a server constructed
/// before the orchestrator moves into its namespace keeps serving the host's 127.0.0.1 (a socket
/// stays in the namespace it was made in, and so do the connections it accepts).

#include <functional>
#include <string>
#include <thread>

namespace swarm::orchestrator {

struct HttpResponse {
  int status{200};  ///< 200, 404, ...
  std::string content_type{"text/plain; charset=utf-8"};
  std::string body;
};

/// The target of a GET request ("/", "/live.json?from=3") -> the response. Called on the
/// server's thread, one request at a time.
using HttpHandler = std::function<HttpResponse(const std::string& target)>;

class LoopbackHttpServer {
 public:
  /// Requests larger than this (request line and headers) are refused with 431.
  static constexpr std::size_t kMaxRequestBytes = 8192;

  /// Binds 127.0.0.1:`port` (0: a free port the kernel picks) and starts serving. Throws
  /// std::runtime_error naming the port and the reason when the socket cannot be bound (the port
  /// is taken, or below 1024 without privileges).
  LoopbackHttpServer(int port, HttpHandler handler);
  /// Stops the thread and closes every socket.
  ~LoopbackHttpServer();
  LoopbackHttpServer(const LoopbackHttpServer&) = delete;
  LoopbackHttpServer& operator=(const LoopbackHttpServer&) = delete;

  /// The bound port (the kernel's choice when constructed with 0).
  int Port() const { return port_; }

 private:
  void Serve();
  void Answer(int connection) const;

  HttpHandler handler_;
  int listener_{-1};
  int stop_[2]{-1, -1};  ///< a pipe: writing to stop_[1] ends Serve()
  int port_{0};
  std::thread thread_;
};

}  // namespace swarm::orchestrator

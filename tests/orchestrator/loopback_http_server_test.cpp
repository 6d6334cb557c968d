// orchestrator/loopback_http_server.hpp: GET answered with the handler's response, other
// methods refused, bound to 127.0.0.1 only.
#include "orchestrator/loopback_http_server.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>
#include <string>

namespace swarm::orchestrator {
namespace {

std::string Exchange(int port, const std::string& request) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string response;
  if (connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0) {
    send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    char buffer[1024];
    for (ssize_t n; (n = recv(fd, buffer, sizeof buffer, 0)) > 0;) response.append(buffer, n);
  }
  close(fd);
  return response;
}

TEST(LoopbackHttpServer, AnswersGetWithTheHandlersResponse) {
  std::atomic<int> calls{0};
  LoopbackHttpServer server(0, [&](const std::string& target) {
    ++calls;
    return HttpResponse{target == "/a?x=1" ? 200 : 404, "application/json", "{\"t\":\"" + target + "\"}"};
  });
  ASSERT_GT(server.Port(), 0);
  const std::string ok = Exchange(server.Port(), "GET /a?x=1 HTTP/1.1\r\nHost: h\r\n\r\n");
  EXPECT_EQ(ok.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << ok;
  EXPECT_NE(ok.find("Content-Type: application/json\r\n"), std::string::npos) << ok;
  EXPECT_NE(ok.find("Content-Length: 14\r\n"), std::string::npos) << ok;
  EXPECT_EQ(ok.substr(ok.find("\r\n\r\n") + 4), "{\"t\":\"/a?x=1\"}");
  const std::string missing = Exchange(server.Port(), "GET /b HTTP/1.1\r\n\r\n");
  EXPECT_EQ(missing.rfind("HTTP/1.1 404 Not Found\r\n", 0), 0u) << missing;
  const std::string post = Exchange(server.Port(), "POST /a HTTP/1.1\r\n\r\n");
  EXPECT_EQ(post.rfind("HTTP/1.1 405 ", 0), 0u) << post;
  const std::string junk = Exchange(server.Port(), "hello\r\n\r\n");
  EXPECT_EQ(junk.rfind("HTTP/1.1 400 ", 0), 0u) << junk;
  EXPECT_EQ(calls, 2);  // the handler sees GET requests only
}

TEST(LoopbackHttpServer, AHandlerErrorIsA500NamingIt) {
  LoopbackHttpServer server(0, [](const std::string&) -> HttpResponse {
    throw std::runtime_error("episodes.csv: disk on fire");
  });
  const std::string r = Exchange(server.Port(), "GET / HTTP/1.1\r\n\r\n");
  EXPECT_EQ(r.rfind("HTTP/1.1 500 ", 0), 0u) << r;
  EXPECT_NE(r.find("disk on fire"), std::string::npos) << r;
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

TEST(LoopbackHttpServer, BindsLoopbackOnlyAndRefusesATakenPort) {
  LoopbackHttpServer server(0, [](const std::string&) { return HttpResponse{}; });
  const std::string external = ExternalAddress();
  if (!external.empty()) {
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(server.Port()));
    inet_pton(AF_INET, external.c_str(), &to.sin_addr);
    EXPECT_NE(connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to), 0)
        << "the server answers on " << external;
    close(fd);
  }
  try {
    LoopbackHttpServer second(server.Port(), [](const std::string&) { return HttpResponse{}; });
    ADD_FAILURE() << "a second server bound the same port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(server.Port())), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swarm::orchestrator

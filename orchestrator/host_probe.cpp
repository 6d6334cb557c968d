#include "orchestrator/host_probe.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "idl/files/config_loader.hpp"
#include "orchestrator/host_launch.hpp"

namespace swarm::orchestrator {

namespace {

using Clock = std::chrono::steady_clock;

int DecodeStatus(int wstatus) {
  if (WIFEXITED(wstatus)) return WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) return -WTERMSIG(wstatus);
  return -1;
}

// "" when a UDP socket binds to `address` here (the machine has it), else the reason.
std::string BindError(const std::string& address) {
  sockaddr_in where{};
  where.sin_family = AF_INET;
  if (inet_pton(AF_INET, address.c_str(), &where.sin_addr) != 1) return "not an IPv4 address";
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return std::string("socket: ") + std::strerror(errno);
  const int rc = bind(fd, reinterpret_cast<const sockaddr*>(&where), sizeof(where));
  const int error = errno;
  close(fd);
  return rc == 0 ? "" : std::strerror(error);
}

// The first line of `text`, for a one-line message.
std::string FirstLine(const std::string& text) {
  const std::size_t start = text.find_first_not_of("\r\n ");
  if (start == std::string::npos) return "";
  return text.substr(start, text.find_first_of("\r\n", start) - start);
}

std::string Joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ' ';
    out += w;
  }
  return out;
}

std::string Failure(const BoundedResult& r, std::chrono::milliseconds timeout) {
  if (r.timed_out) return "no answer within " + std::to_string(timeout.count() / 1000) + " s";
  std::string why = r.exit_code < 0 ? "signal " + std::to_string(-r.exit_code)
                                    : "exit status " + std::to_string(r.exit_code);
  if (const std::string line = FirstLine(r.output); !line.empty()) why += ": " + line;
  return why;
}

// `ip -4 -o addr show` with sbin on PATH (a user's login PATH may lack it).
const std::vector<std::string> kListAddresses = {
    "/bin/sh", "-c", "PATH=\"$PATH:/usr/sbin:/sbin\"; export PATH; exec ip -4 -o addr show"};

std::vector<std::string> Through(const core::config::HostConfig& host,
                                 const std::vector<std::string>& command) {
  std::vector<std::string> argv = LauncherPrefix(host, /*interactive=*/false);
  if (host.launcher == core::config::HostLauncher::kSsh) {
    std::string line;
    for (const std::string& w : command) {
      if (!line.empty()) line += ' ';
      line += ShellQuote(w);
    }
    argv.push_back(line);
  } else {
    argv.insert(argv.end(), command.begin(), command.end());
  }
  return argv;
}

// "" when the remote host answers and has its address, else why not.
std::string ProbeRemote(const core::config::HostConfig& host) {
  std::vector<std::string> prefix;
  try {
    prefix = LauncherPrefix(host, /*interactive=*/false);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  const std::string how = "through '" + Joined(prefix) + "'";
  const BoundedResult answer = RunBounded(Through(host, {"true"}), kHostProbeTimeout);
  if (answer.exit_code != 0) {
    return "is unreachable " + how + " (" + Failure(answer, kHostProbeTimeout) + ")";
  }
  const BoundedResult listed = RunBounded(Through(host, kListAddresses), kHostProbeTimeout);
  if (listed.exit_code != 0) {
    return "did not list its addresses " + how + " (ip -4 -o addr show: " +
           Failure(listed, kHostProbeTimeout) + ")";
  }
  if (listed.output.find(" inet " + host.address + "/") == std::string::npos) {
    return "does not have address " + host.address + " (ip -4 -o addr show " + how + ")";
  }
  return "";
}

}  // namespace

BoundedResult RunBounded(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
  if (argv.empty()) throw std::invalid_argument("RunBounded: empty argv");
  // Built before fork: only async-signal-safe calls between fork and exec.
  std::vector<char*> args;
  std::vector<std::string> words = argv;
  for (std::string& w : words) args.push_back(w.data());
  args.push_back(nullptr);
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) return {};
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    return {};
  }
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(126);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    dup2(pipe_fds[1], STDOUT_FILENO);
    dup2(pipe_fds[1], STDERR_FILENO);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    execv(args[0], args.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  BoundedResult result;
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      result.timed_out = true;
      break;
    }
    pollfd p{pipe_fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(pipe_fds[0], buffer, sizeof(buffer));
    if (n <= 0) break;  // end of output: the command (and whatever it started) closed it
    result.output.append(buffer, static_cast<std::size_t>(n));
  }
  close(pipe_fds[0]);
  if (result.timed_out) kill(pid, SIGKILL);
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0) {
    if (errno != EINTR) return result;
  }
  result.exit_code = result.timed_out ? -SIGKILL : DecodeStatus(wstatus);
  return result;
}

void ProbeHosts(const core::config::HostsConfig& hosts, const std::string& config_file) {
  for (std::size_t i = 0; i < hosts.machines.size(); ++i) {
    const core::config::HostConfig& host = hosts.machines[i];
    std::string problem;
    if (host.launcher == core::config::HostLauncher::kLocal) {
      if (const std::string why = BindError(host.address); !why.empty()) {
        problem = "(launcher local) does not have address " + host.address +
                  " on this machine (" + why + ")";
      }
    } else {
      problem = ProbeRemote(host);
    }
    if (!problem.empty()) {
      throw runfiles::ConfigError(config_file, "hosts.machines[" + std::to_string(i) + "]",
                                  "host '" + host.name + "' " + problem);
    }
  }
}

}  // namespace swarm::orchestrator

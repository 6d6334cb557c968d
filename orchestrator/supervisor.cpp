#include "orchestrator/supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace swarm::orchestrator {

namespace {

// Everything the child needs is built before fork: after fork in a multi-threaded parent (DDS
// threads) only async-signal-safe calls are allowed until exec.
struct ExecImage {
  std::vector<std::string> strings;
  std::vector<char*> argv;
  std::vector<char*> envp;
  std::string log_path;
};

ExecImage BuildImage(const std::vector<std::string>& args, const std::vector<std::string>& env,
                     const std::filesystem::path& log_file) {
  ExecImage image;
  image.log_path = log_file.string();
  image.strings.reserve(args.size() + env.size());
  for (const std::string& a : args) image.strings.push_back(a);
  for (const std::string& e : env) image.strings.push_back(e);
  for (std::size_t i = 0; i < args.size(); ++i) image.argv.push_back(image.strings[i].data());
  image.argv.push_back(nullptr);
  // Entries we set replace inherited ones with the same key (e.g. a user's CYCLONEDDS_URI).
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string key = entry.substr(0, entry.find('='));
    bool overridden = false;
    for (const std::string& mine : env) overridden |= mine.rfind(key + "=", 0) == 0;
    if (!overridden) image.envp.push_back(*e);
  }
  for (std::size_t i = 0; i < env.size(); ++i) {
    image.envp.push_back(image.strings[args.size() + i].data());
  }
  image.envp.push_back(nullptr);
  return image;
}

[[noreturn]] void ExecChild(const ExecImage& image, pid_t parent) {
  // Die with the supervisor, and close the race where it died before prctl took effect.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(126);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  const int fd = open(image.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  const int devnull = open("/dev/null", O_RDONLY);
  if (devnull >= 0) {
    dup2(devnull, STDIN_FILENO);
    close(devnull);
  }
  execve(image.argv[0], image.argv.data(), image.envp.data());
  _exit(127);
}

pid_t ForkExec(const ExecImage& image) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) ExecChild(image, parent);
  return pid;
}

int DecodeStatus(int wstatus) {
  if (WIFEXITED(wstatus)) return WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) return -WTERMSIG(wstatus);
  return -1;
}

}  // namespace

Supervisor::Supervisor(SupervisorConfig config) : config_(config) {
  if (config_.max_restarts_per_process < 0) {
    throw std::invalid_argument("Supervisor: max_restarts_per_process must be >= 0");
  }
}

Supervisor::~Supervisor() {
  for (Child& c : children_) {
    if (c.state == ChildState::kRunning && c.pid > 0) {
      kill(c.pid, SIGKILL);
      waitpid(c.pid, nullptr, 0);
    }
  }
}

pid_t Supervisor::Launch(const ProcessSpec& spec, bool is_restart) {
  std::vector<std::string> args = spec.argv;
  if (is_restart) args.insert(args.end(), spec.restart_args.begin(), spec.restart_args.end());
  return ForkExec(BuildImage(args, spec.extra_env, spec.log_file));
}

int Supervisor::Spawn(ProcessSpec spec) {
  if (spec.argv.empty()) throw std::invalid_argument("Supervisor::Spawn: empty argv");
  Child child;
  child.pid = Launch(spec, false);
  child.spec = std::move(spec);
  children_.push_back(std::move(child));
  return static_cast<int>(children_.size()) - 1;
}

void Supervisor::Poll(bool allow_restart) {
  for (Child& c : children_) {
    if (c.state != ChildState::kRunning) continue;
    int wstatus = 0;
    const pid_t r = waitpid(c.pid, &wstatus, WNOHANG);
    if (r != c.pid) continue;
    c.status = DecodeStatus(wstatus);
    c.state = c.status == 0 ? ChildState::kExited : ChildState::kCrashed;
    if (c.state == ChildState::kCrashed && allow_restart && c.spec.restart_on_crash &&
        c.restarts < config_.max_restarts_per_process) {
      c.pid = Launch(c.spec, true);
      c.state = ChildState::kRunning;
      c.status = 0;
      ++c.restarts;
      ++restarts_;
    }
  }
}

bool Supervisor::AllEnded() const {
  for (const Child& c : children_) {
    if (c.state == ChildState::kRunning) return false;
  }
  return true;
}

bool Supervisor::WaitAll(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    Poll(false);
    if (AllEnded()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void Supervisor::TerminateAll(std::chrono::milliseconds grace) {
  for (const Child& c : children_) {
    if (c.state == ChildState::kRunning) kill(c.pid, SIGTERM);
  }
  if (WaitAll(grace)) return;
  for (const Child& c : children_) {
    if (c.state == ChildState::kRunning) kill(c.pid, SIGKILL);
  }
  WaitAll(std::chrono::milliseconds(5000));
}

int RunToCompletion(const std::vector<std::string>& argv, const std::filesystem::path& log_file) {
  if (argv.empty()) throw std::invalid_argument("RunToCompletion: empty argv");
  const pid_t pid = ForkExec(BuildImage(argv, {}, log_file));
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  const int status = DecodeStatus(wstatus);
  return status < 0 ? -1 : status;
}

SignalWatch::SignalWatch() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  if (sigprocmask(SIG_BLOCK, &set, nullptr) != 0) {
    throw std::runtime_error("SignalWatch: sigprocmask failed");
  }
  fd_ = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("SignalWatch: signalfd failed");
}

SignalWatch::~SignalWatch() {
  if (fd_ >= 0) close(fd_);
}

int SignalWatch::Pending() const {
  signalfd_siginfo info;
  const ssize_t n = read(fd_, &info, sizeof(info));
  return n == static_cast<ssize_t>(sizeof(info)) ? static_cast<int>(info.ssi_signo) : 0;
}

}  // namespace swarm::orchestrator

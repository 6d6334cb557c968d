#include "orchestrator/supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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
  // Its own process group: a terminal's Ctrl-C reaches the orchestrator only, which stops the
  // run in order (STOP, grace, SIGTERM, SIGKILL) instead of every process dying at once.
  setpgid(0, 0);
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

// Exit 2 (bad config or checkpoint) and 3 (discovery timeout) are answers, not crashes.
bool IsFinalStatus(int status) { return status == 2 || status == 3; }

}  // namespace

Supervisor::Supervisor(SupervisorConfig config) : config_(config) {
  if (config_.max_restarts_per_process < 0) {
    throw std::invalid_argument("Supervisor: max_restarts_per_process must be >= 0");
  }
  if (config_.first_backoff.count() < 0 || config_.max_backoff < config_.first_backoff) {
    throw std::invalid_argument("Supervisor: need 0 <= first_backoff <= max_backoff");
  }
  if (config_.crash_loop_crashes < 1) {
    throw std::invalid_argument("Supervisor: crash_loop_crashes must be >= 1");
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
  child.launched = Clock::now();
  child.spec = std::move(spec);
  children_.push_back(std::move(child));
  return static_cast<int>(children_.size()) - 1;
}

std::chrono::milliseconds Supervisor::Backoff(int restarts_done) const {
  std::chrono::milliseconds wait = config_.first_backoff;
  for (int i = 0; i < restarts_done && wait < config_.max_backoff; ++i) wait *= 2;
  return std::min(wait, config_.max_backoff);
}

void Supervisor::Ended(Child* c, int status, Clock::time_point now) {
  c->status = status;
  if (status == 0) {
    c->state = ChildState::kExited;
    return;
  }
  c->state = ChildState::kCrashed;
  if (!c->spec.restart_on_crash) return;
  if (IsFinalStatus(status)) {
    c->give_up = GiveUp::kFinalStatus;
    return;
  }
  c->early_crashes = now - c->launched <= config_.crash_loop_window ? c->early_crashes + 1 : 0;
  if (c->early_crashes >= config_.crash_loop_crashes) {
    c->give_up = GiveUp::kCrashLoop;
  } else if (c->restarts >= config_.max_restarts_per_process) {
    c->give_up = GiveUp::kRestartsUsedUp;
  } else {
    c->state = ChildState::kRestartPending;
    c->restart_due = now + Backoff(c->restarts);
  }
}

void Supervisor::Poll(bool allow_restart) {
  for (Child& c : children_) {
    if (c.state == ChildState::kRunning) {
      int wstatus = 0;
      if (waitpid(c.pid, &wstatus, WNOHANG) != c.pid) continue;
      Ended(&c, DecodeStatus(wstatus), Clock::now());
    }
    if (c.state != ChildState::kRestartPending) continue;
    if (!allow_restart) {
      c.state = ChildState::kCrashed;
      continue;
    }
    const Clock::time_point now = Clock::now();
    if (now < c.restart_due) continue;
    c.pid = Launch(c.spec, true);
    c.launched = now;
    c.state = ChildState::kRunning;
    c.status = 0;
    ++c.restarts;
    ++restarts_;
  }
}

std::string Supervisor::GiveUpReason(int index) const {
  const Child& c = children_.at(index);
  if (c.state != ChildState::kCrashed) return "";
  const std::string status = c.status < 0 ? "signal " + std::to_string(-c.status)
                                          : "exit status " + std::to_string(c.status);
  switch (c.give_up) {
    case GiveUp::kFinalStatus:
      return "ended with " + status + " (final: not restarted)";
    case GiveUp::kRestartsUsedUp:
      return "crashed again (" + status + ") after " + std::to_string(c.restarts) +
             " restarts, the most allowed";
    case GiveUp::kCrashLoop:
      return "crashed " + std::to_string(c.early_crashes) + " times in a row within " +
             std::to_string(config_.crash_loop_window.count()) + " ms of its start (last: " +
             status + ")";
    case GiveUp::kNone:
      break;
  }
  return "ended with " + status;
}

std::optional<int> Supervisor::Unrecoverable() const {
  for (int i = 0; i < NumChildren(); ++i) {
    const Child& c = children_[static_cast<std::size_t>(i)];
    if (c.give_up == GiveUp::kCrashLoop) return i;
    if (c.spec.required && c.state == ChildState::kCrashed) return i;
  }
  return std::nullopt;
}

bool Supervisor::AllEnded() const {
  for (const Child& c : children_) {
    if (c.state == ChildState::kRunning || c.state == ChildState::kRestartPending) return false;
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

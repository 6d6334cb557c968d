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

#include "cli/command_line.hpp"
#include "cli/failure_note.hpp"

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
  int note_fd{-1};  ///< write end of the failure-note pipe, or -1 for none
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
  if (image.note_fd == cli::kFailureNoteFd) {
    fcntl(image.note_fd, F_SETFD, 0);  // keep it across exec
  } else if (image.note_fd >= 0) {
    dup2(image.note_fd, cli::kFailureNoteFd);  // the copy is not close-on-exec
  }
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
    if (c.note_fd >= 0) close(c.note_fd);
  }
}

void Supervisor::Launch(Child* c, bool is_restart) {
  std::vector<std::string> args = c->spec.argv;
  if (is_restart) args.insert(args.end(), c->spec.restart_args.begin(), c->spec.restart_args.end());
  std::vector<std::string> env = c->spec.extra_env;
  env.push_back(std::string(cli::kFailureNoteEnv) + "=" + std::to_string(cli::kFailureNoteFd));
  // Both ends close-on-exec: no other child inherits them; ExecChild keeps the write end.
  int note[2] = {-1, -1};
  if (pipe2(note, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("pipe2 failed");
  ExecImage image = BuildImage(args, env, c->spec.log_file);
  image.note_fd = note[1];
  try {
    c->pid = ForkExec(image);
  } catch (...) {
    close(note[0]);
    close(note[1]);
    throw;
  }
  close(note[1]);
  c->note_fd = note[0];
  c->launched = Clock::now();
  c->last_words.clear();
}

void Supervisor::TakeLastWords(Child* c) {
  if (c->note_fd < 0) return;
  char buf[cli::kMaxFailureNoteBytes];
  const ssize_t n = read(c->note_fd, buf, sizeof buf);
  close(c->note_fd);
  c->note_fd = -1;
  if (n <= 0) return;
  std::string words(buf, static_cast<std::size_t>(n));
  while (!words.empty() && words.back() == '\n') words.pop_back();
  c->last_words = words.substr(words.rfind('\n') + 1);  // the last line (npos + 1 = 0)
}

int Supervisor::Spawn(ProcessSpec spec) {
  if (spec.argv.empty()) throw std::invalid_argument("Supervisor::Spawn: empty argv");
  Child child;
  child.spec = std::move(spec);
  Launch(&child, false);
  children_.push_back(std::move(child));
  return static_cast<int>(children_.size()) - 1;
}

std::chrono::milliseconds Supervisor::Backoff(int restarts_done) const {
  std::chrono::milliseconds wait = config_.first_backoff;
  for (int i = 0; i < restarts_done && wait < config_.max_backoff; ++i) wait *= 2;
  return std::min(wait, config_.max_backoff);
}

void Supervisor::Ended(Child* c, int status, Clock::time_point now) {
  TakeLastWords(c);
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
  if (status == cli::kExitCannotWrite &&
      ++c->write_failures > config_.max_restarts_after_write_failure) {
    c->give_up = GiveUp::kCannotWrite;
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
    Launch(&c, true);
    c.state = ChildState::kRunning;
    c.status = 0;
    ++c.restarts;
    ++restarts_;
  }
}

namespace {

std::string Words(const std::string& last_words) {
  return last_words.empty() ? "" : ": " + last_words;
}

}  // namespace

std::string Supervisor::GiveUpReason(int index) const {
  const Child& c = children_.at(index);
  if (c.state != ChildState::kCrashed) return "";
  const std::string status = c.status < 0 ? "signal " + std::to_string(-c.status)
                                          : "exit status " + std::to_string(c.status);
  switch (c.give_up) {
    case GiveUp::kFinalStatus:
      return "ended with " + status + " (final: not restarted)" + Words(c.last_words);
    case GiveUp::kRestartsUsedUp:
      return "crashed again (" + status + ") after " + std::to_string(c.restarts) +
             " restarts, the most allowed" + Words(c.last_words);
    case GiveUp::kCrashLoop:
      return "crashed " + std::to_string(c.early_crashes) + " times in a row within " +
             std::to_string(config_.crash_loop_window.count()) + " ms of its start (last: " +
             status + ")" + Words(c.last_words);
    case GiveUp::kCannotWrite:
      return "could not write its results (" + status + ", after " +
             std::to_string(c.restarts) + (c.restarts == 1 ? " restart" : " restarts") +
             "; a full disk does not heal by restarting)" + Words(c.last_words);
    case GiveUp::kNone:
      break;
  }
  return "ended with " + status + Words(c.last_words);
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

std::vector<int> Supervisor::Running() const {
  std::vector<int> running;
  for (int i = 0; i < NumChildren(); ++i) {
    if (children_[static_cast<std::size_t>(i)].state == ChildState::kRunning) running.push_back(i);
  }
  return running;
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

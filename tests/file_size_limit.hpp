#pragma once
/// Test helper: makes this process's writes past `bytes` of any file fail with EFBIG ("File too
/// large") while it lives (RLIMIT_FSIZE, with SIGXFSZ ignored so the write returns the error
/// instead of killing the process). A write that crosses the limit is cut short there first: a
/// write that fails midway, as on a disk that fills up, without needing a disk that does.

#include <signal.h>
#include <sys/resource.h>

#include <stdexcept>

namespace swarm::test_support {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    if (getrlimit(RLIMIT_FSIZE, &old_) != 0) throw std::runtime_error("getrlimit failed");
    old_handler_ = signal(SIGXFSZ, SIG_IGN);
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) throw std::runtime_error("setrlimit failed");
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_{};
  sighandler_t old_handler_{SIG_DFL};
};

}  // namespace swarm::test_support

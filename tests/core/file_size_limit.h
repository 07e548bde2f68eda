#pragma once
// FileSizeLimit: while it lives, every write past `bytes` into any file fails with EFBIG, as a
// write to a full disk fails with ENOSPC, so a writer's error path can be tested without mounting
// anything. SIGXFSZ is ignored (it would kill the process) and the old limit comes back after.

#include <sys/resource.h>

#include <csignal>

namespace ndr::test {

class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &old_);
    rlimit limit = old_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit old_{};
  void (*old_handler_)(int) = SIG_DFL;
};

}  // namespace ndr::test

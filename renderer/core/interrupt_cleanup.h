#pragma once
// InterruptCleanup: what to undo when a second interrupt ends the process at once. The first
// SIGINT or SIGTERM only sets a flag (the render finishes its frames in flight, stops ffmpeg,
// removes its temporaries and exits 130); a second one must not wait for any of that, but it must
// not leave a child process running as an orphan either, nor the temporary it writes.
//
// A writer that runs a child process (VideoEncoder: ffmpeg, writing an AtomicFile's temporary)
// registers both for its lifetime; run_interrupt_cleanup(), called from the signal handler, sends
// each registered child SIGKILL and unlinks each registered file. Everything it does is
// async-signal-safe (atomics, kill(2), unlink(2)), and a slot is read under a sequence number, so
// a handler that runs while another thread registers or releases a slot never acts on half a
// name. At most kInterruptSlots registrations at once; more are not registered (their temporaries
// are then left for `frames --clean`).

#include <sys/types.h>

#include <filesystem>

namespace ndr {

inline constexpr int kInterruptSlots = 8;

// One registration, released by its destructor.
class InterruptCleanup {
 public:
  // `child` ≤ 0: no process; `file` empty: no file.
  InterruptCleanup(pid_t child, const std::filesystem::path& file);
  ~InterruptCleanup();
  InterruptCleanup(const InterruptCleanup&) = delete;
  InterruptCleanup& operator=(const InterruptCleanup&) = delete;

  // The child has been reaped (its pid may be reused): no longer killed.
  void forget_child();
  // The file was renamed into place: no longer removed.
  void forget_file();

 private:
  int slot_ = -1;
};

// Kills every registered child and unlinks every registered file. Async-signal-safe.
void run_interrupt_cleanup() noexcept;

}  // namespace ndr

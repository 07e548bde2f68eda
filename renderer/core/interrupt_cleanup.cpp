#include <ndrender/core/interrupt_cleanup.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <climits>
#include <cstring>

namespace ndr {

namespace {

// A slot's sequence number is odd while it is being written; a reader copies the slot and keeps
// the copy only if the number was even and unchanged around the copy.
struct Slot {
  std::atomic<unsigned> sequence{0};
  std::atomic<bool> used{false};
  std::atomic<pid_t> child{0};
  std::atomic<bool> has_file{false};
  char file[PATH_MAX] = {};
};

Slot g_slots[kInterruptSlots];
static_assert(std::atomic<unsigned>::is_always_lock_free &&
              std::atomic<pid_t>::is_always_lock_free);

}  // namespace

InterruptCleanup::InterruptCleanup(pid_t child, const std::filesystem::path& file) {
  const std::string& name = file.native();
  if (name.size() >= PATH_MAX) return;
  for (int i = 0; i < kInterruptSlots; ++i) {
    bool expected = false;
    if (!g_slots[i].used.compare_exchange_strong(expected, true)) continue;
    Slot& s = g_slots[i];
    s.sequence.fetch_add(1);  // odd: being written
    std::atomic_thread_fence(std::memory_order_seq_cst);
    s.child.store(child > 0 ? child : 0);
    std::memcpy(s.file, name.c_str(), name.size() + 1);
    s.has_file.store(!name.empty());
    std::atomic_thread_fence(std::memory_order_seq_cst);
    s.sequence.fetch_add(1);  // even: ready
    slot_ = i;
    return;
  }
}

InterruptCleanup::~InterruptCleanup() {
  if (slot_ < 0) return;
  Slot& s = g_slots[slot_];
  s.sequence.fetch_add(1);
  s.child.store(0);
  s.has_file.store(false);
  s.sequence.fetch_add(1);
  s.used.store(false);
}

void InterruptCleanup::forget_child() {
  if (slot_ >= 0) g_slots[slot_].child.store(0);
}

void InterruptCleanup::forget_file() {
  if (slot_ >= 0) g_slots[slot_].has_file.store(false);
}

void run_interrupt_cleanup() noexcept {
  for (Slot& s : g_slots) {
    if (!s.used.load()) continue;
    const unsigned before = s.sequence.load();
    if (before % 2 != 0) continue;
    const pid_t child = s.child.load();
    char file[PATH_MAX];
    const bool has_file = s.has_file.load();
    if (has_file) std::memcpy(file, s.file, sizeof file);
    std::atomic_thread_fence(std::memory_order_seq_cst);
    if (s.sequence.load() != before) continue;  // rewritten meanwhile: not this registration
    if (child > 0) ::kill(child, SIGKILL);
    if (has_file) {
      file[PATH_MAX - 1] = '\0';
      ::unlink(file);
    }
  }
}

}  // namespace ndr

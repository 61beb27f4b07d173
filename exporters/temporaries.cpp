#include "exporters/temporaries.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>

namespace labansim::exporters {
namespace {

// Chosen: 32 slots of 4096 bytes; a run writes four outputs at once.
constexpr std::size_t kSlots = 32;
constexpr std::size_t kPathBytes = 4096;

struct Slot {
  std::atomic<bool> used{false};
  std::array<char, kPathBytes> path{};
};

std::array<Slot, kSlots> slots;
std::mutex claiming;  // between threads of the process; never taken by the handler

extern "C" void remove_temporaries(int sig) {
  for (auto& s : slots) {
    if (s.used.load(std::memory_order_acquire)) ::unlink(s.path.data());
  }
  // Die of the signal as if it had not been caught (SA_RESETHAND restored the default).
  std::raise(sig);
}

void install_once() {
  static const bool installed = [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = SA_RESETHAND;
      ::sigaction(sig, &sa, nullptr);
    }
    return true;
  }();
  (void)installed;
}

}  // namespace

int register_temporary(const std::filesystem::path& path) {
  const std::string& p = path.native();
  if (p.size() + 1 > kPathBytes) return -1;
  install_once();
  std::lock_guard<std::mutex> lock(claiming);
  for (std::size_t i = 0; i < kSlots; ++i) {
    if (slots[i].used.load(std::memory_order_relaxed)) continue;
    std::memcpy(slots[i].path.data(), p.c_str(), p.size() + 1);
    slots[i].used.store(true, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

void forget_temporary(int slot) {
  if (slot < 0 || static_cast<std::size_t>(slot) >= kSlots) return;
  std::lock_guard<std::mutex> lock(claiming);
  slots[static_cast<std::size_t>(slot)].used.store(false, std::memory_order_release);
}

}  // namespace labansim::exporters

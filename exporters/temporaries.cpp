#include "exporters/temporaries.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <system_error>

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
// The folders temporaries were made in: every file of this process's pattern in them goes,
// however many there are (a run with many figures has more temporaries than slots).
constexpr std::size_t kFolders = 8;
std::array<Slot, kFolders> folders;
std::array<char, 32> own_marker{};  // ".tmp-<pid>-"
Slot folder;             // the output folder the run created, removed after the files if empty
int created_levels = 0;  // how many folders up from it the run created
std::mutex claiming;     // between threads of the process; never taken by the handler

// Unlinks every `*.tmp-<this pid>-*` in `dir`, by raw getdents64: no allocation, so that a
// signal handler may call it.
void unlink_own_temporaries(const char* dir) {
  const int fd = ::open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) static char buffer[1 << 15];
  for (;;) {
    const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
    if (n <= 0) break;
    for (long at = 0; at < n;) {
      const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + at);
      if (std::strstr(entry->d_name, own_marker.data()) != nullptr)
        ::unlinkat(fd, entry->d_name, 0);
      at += entry->d_reclen;
    }
  }
  ::close(fd);
}

void remember_folder(const std::filesystem::path& file) {
  std::filesystem::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  const std::string& d = dir.native();
  if (d.size() + 1 > kPathBytes) return;
  for (auto& f : folders) {
    if (f.used.load(std::memory_order_relaxed)) {
      if (d == f.path.data()) return;
      continue;
    }
    std::memcpy(f.path.data(), d.c_str(), d.size() + 1);
    f.used.store(true, std::memory_order_release);
    return;
  }
}

extern "C" void remove_temporaries(int sig) {
  remove_temporaries_now();
  // Die of the signal as if it had not been caught (SA_RESETHAND restored the default).
  std::raise(sig);
}

// `<name>.tmp-<pid>-<n>`: the pid, or 0 when `name` is no temporary's name.
long temporary_pid(const std::string& name) {
  const auto at = name.rfind(".tmp-");
  if (at == std::string::npos) return 0;
  const auto dash = name.find('-', at + 5);
  if (dash == std::string::npos || dash == at + 5 || dash + 1 == name.size()) return 0;
  auto digits = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i)
      if (name[i] < '0' || name[i] > '9') return false;
    return to - from <= 9;
  };
  if (!digits(at + 5, dash) || !digits(dash + 1, name.size())) return 0;
  return std::stol(name.substr(at + 5, dash - at - 5));
}

void install_once() {
  static const bool installed = [] {
    std::snprintf(own_marker.data(), own_marker.size(), ".tmp-%ld-", static_cast<long>(::getpid()));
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
  install_once();
  if (p.size() + 1 > kPathBytes) return -1;
  std::lock_guard<std::mutex> lock(claiming);
  remember_folder(path);
  for (std::size_t i = 0; i < kSlots; ++i) {
    if (slots[i].used.load(std::memory_order_relaxed)) continue;
    std::memcpy(slots[i].path.data(), p.c_str(), p.size() + 1);
    slots[i].used.store(true, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

void register_created_folder(const std::filesystem::path& path, int levels) {
  const std::string& p = path.native();
  created_levels = levels;
  if (p.size() + 1 > kPathBytes) return;
  install_once();
  std::lock_guard<std::mutex> lock(claiming);
  std::memcpy(folder.path.data(), p.c_str(), p.size() + 1);
  folder.used.store(true, std::memory_order_release);
}

void forget_created_folder() { folder.used.store(false, std::memory_order_release); }

void remove_temporaries_now() {
  for (auto& s : slots) {
    if (s.used.load(std::memory_order_acquire)) ::unlink(s.path.data());
  }
  for (auto& f : folders) {
    if (f.used.load(std::memory_order_acquire)) unlink_own_temporaries(f.path.data());
  }
  if (!folder.used.load(std::memory_order_acquire)) return;
  // The folder, then each parent the run made, each only if empty (rmdir refuses otherwise).
  char* path = folder.path.data();
  for (int level = 0; level < created_levels; ++level) {
    if (::rmdir(path) != 0) break;
    char* slash = std::strrchr(path, '/');
    if (slash == nullptr || slash == path) break;
    *slash = '\0';
  }
  folder.used.store(false, std::memory_order_release);
}

std::size_t remove_stale_temporaries(const std::filesystem::path& dir) {
  std::size_t removed = 0;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const long pid = temporary_pid(it->path().filename().string());
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours
    std::error_code rm;
    if (it->is_regular_file(rm) && std::filesystem::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

void forget_temporary(int slot) {
  if (slot < 0 || static_cast<std::size_t>(slot) >= kSlots) return;
  std::lock_guard<std::mutex> lock(claiming);
  slots[static_cast<std::size_t>(slot)].used.store(false, std::memory_order_release);
}

}  // namespace labansim::exporters

#include "exporters/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>

#include "exporters/temporaries.hpp"

namespace labansim::exporters {
namespace {

// Distinguishes temporaries of one process (several outputs are open at once).
std::atomic<std::uint64_t> next_temporary{0};

Diagnostic output_error(const std::filesystem::path& target, std::string message) {
  Diagnostic d;
  d.file = target.string();
  d.message = std::move(message);
  return d;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  // Choice: the name carries the pid and a counter rather than random letters (no randomness
  // anywhere, STYLE.md); O_EXCL makes a stale file of the same name a retry, not a reuse.
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::filesystem::path candidate = target_;
    candidate += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(next_temporary++);
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      if (errno == EEXIST) continue;
      open_error_ = std::string("cannot create a file beside it: ") + std::strerror(errno);
      return;
    }
    ::close(fd);
    temporary_ = std::move(candidate);
    slot_ = register_temporary(temporary_);
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!out_) open_error_ = "cannot open its temporary file " + temporary_.string();
    return;
  }
  open_error_ = "cannot find a free temporary name beside it";
}

AtomicFile::~AtomicFile() {
  if (committed_ || temporary_.empty()) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);  // nothing to report from a destructor
  forget_temporary(slot_);
}

Result<void> AtomicFile::fail(const std::string& what) {
  out_.close();
  std::error_code ec;
  if (!temporary_.empty()) std::filesystem::remove(temporary_, ec);
  forget_temporary(slot_);
  slot_ = -1;
  temporary_.clear();
  Diagnostics d;
  d.add(output_error(target_, what));
  return failure(std::move(d));
}

Result<void> AtomicFile::commit() {
  if (!ok()) return fail(open_error_);
  if (committed_) return boost::outcome_v2::success();
  out_.flush();
  if (!out_) return fail("cannot write the output (disk full?)");
  out_.close();
  if (out_.fail()) return fail("cannot close the output");
  std::error_code ec;
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) return fail("cannot rename " + temporary_.string() + " to it: " + ec.message());
  committed_ = true;
  forget_temporary(slot_);
  slot_ = -1;
  return boost::outcome_v2::success();
}

Result<void> write_file_atomically(const std::filesystem::path& target,
                                   const std::function<void(std::ostream&)>& write) {
  AtomicFile file(target);
  if (file.ok()) write(file.stream());
  return file.commit();
}

}  // namespace labansim::exporters

#pragma once
// No partial output file ever exists (issue #4, STYLE.md "Errors"): a writer writes into a
// temporary file beside the target, `<name>.tmp-<pid>-<n>`, and the temporary is renamed over
// the target only on commit. rename(2) within one directory is atomic, so a reader sees the
// old file or the whole new one. A file not committed (an error, an exception, an early
// return) is removed by the destructor, and on SIGINT, SIGTERM or SIGHUP by a handler
// (temporaries.hpp).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>

#include "support/result.hpp"

namespace labansim::exporters {

class AtomicFile {
 public:
  /// Creates the temporary file beside `target` (exclusively: an existing file of that name
  /// is never reused). Check ok() before writing.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// True when the temporary file is open for writing.
  bool ok() const { return open_error_.empty(); }
  /// The stream to write to (binary mode: "\n" stays "\n").
  std::ostream& stream() { return out_; }
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

  /// Flushes, closes and renames the temporary over the target. A failed stream, a failed
  /// close or rename gives a diagnostic naming the target; the temporary is then removed.
  Result<void> commit();

 private:
  Result<void> fail(const std::string& what);

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  std::string open_error_;
  bool committed_ = false;
  int slot_ = -1;  // its place among the temporaries a fatal signal removes
};

/// Writes a whole file through an AtomicFile: `write` fills the stream, then the file is
/// committed. Every exporter's file variant is this.
Result<void> write_file_atomically(const std::filesystem::path& target,
                                   const std::function<void(std::ostream&)>& write);

}  // namespace labansim::exporters

#pragma once
// An output whose head depends on everything after it (a BVH file's "Frames: N", the report's
// "N frames, M events"), written as the simulation runs: the body goes to a spool, a
// temporary beside the target (an AtomicFile never committed, so removed on every exit path and
// by the signal handler), and `finish` writes the head into the output's own AtomicFile and
// copies the spool after it. Memory does not grow with the body; the file is the same bytes as
// one written whole at the end.
#include <filesystem>
#include <functional>
#include <ostream>

#include "exporters/atomic_file.hpp"

namespace labansim::exporters {

class SpooledFile {
 public:
  /// The output's temporary and the spool's, both beside `target`. Check ok() before writing.
  explicit SpooledFile(const std::filesystem::path& target);

  bool ok() const { return file_.ok() && spool_.ok(); }
  /// Where the body goes as it is produced.
  std::ostream& spool() { return spool_.stream(); }
  /// The output file (its head is written by `finish`, before the spool's bytes).
  AtomicFile& file() { return file_; }

  /// Writes the head through `head(out)`, then the spool's bytes after it; false when the
  /// spool cannot be read back.
  bool finish(const std::function<void(std::ostream& out)>& head);

 private:
  AtomicFile file_;
  AtomicFile spool_;
};

}  // namespace labansim::exporters

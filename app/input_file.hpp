#pragma once
// Reading an input file of the command line (`run`, `check`, `fmt`, `convert`): what reaches a
// reader is the text of a regular file, never more than a limit, with its line ends as lines
// (docs/cli.md, "Input files").
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>

#include "support/result.hpp"

namespace labansim::app {

/// What was read, and what was changed on the way.
struct InputText {
  /// The file's text: without a leading UTF-8 byte-order mark, each lone CR (old Mac line
  /// end) read as LF; CRLF stays as written (readers take CR as a space).
  std::string text;
  /// Notes on what was changed (the byte-order mark skipped, CR line ends read), positioned
  /// in `text`, to be rendered as warnings.
  Diagnostics notes;
};

/// Reads `path` whole. Errors (each naming the file and, for I/O, the reason from errno): a
/// file that cannot be opened or read, a directory or anything else that is not a regular
/// file, a character device or a pipe; a file longer than `max_bytes`, positioned at the first
/// byte over it (at most `max_bytes` + 1 bytes are read, so an endless device is refused at
/// once), with `option`, the option that raises the limit.
Result<InputText> read_input(const std::string& path, std::size_t max_bytes,
                             const std::string& option = "--max-input");

/// read_input for a command: on success the notes go to `err` as warnings; on failure the
/// error does, `exit_code` is set (1 for a file over the limit, an input error with its
/// position; 2 for one that cannot be read) and nullopt is returned.
std::optional<std::string> read_input_or_report(const std::string& path, std::size_t max_bytes,
                                                std::ostream& err, int& exit_code);

}  // namespace labansim::app

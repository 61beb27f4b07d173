#pragma once
// Where a request may read (issue #18, "a path that tries to leave the root"): a request target
// is percent-decoded once and split into segments; a `..` segment, a backslash, a NUL or a bad
// escape is a bad request (400); the file must exist and its canonical path (symlinks
// resolved) must lie under the canonical root, else it is not found (404). So `/../`,
// `%2e%2e`, `%2f..` and a symlink out of the root never reach a file outside.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace labansim::serve {

/// `%XX` escapes decoded (and `+` kept as is); nullopt for a malformed escape.
std::optional<std::string> percent_decode(std::string_view text);

/// What a look-up under a root found.
struct Lookup {
  enum class Status { found, bad_request, not_found };
  Status status = Status::not_found;
  /// The canonical path of the regular file found (status found).
  std::filesystem::path file;
};

/// The regular file that `relative` (a decoded path, '/'-separated, leading '/' ignored)
/// names under `root` (canonical, as std::filesystem::canonical gives it). An empty path or a
/// folder names its index.html.
Lookup look_up(const std::filesystem::path& root, std::string_view relative);

/// The request target's path (before any `?`), decoded; nullopt for a malformed escape.
std::optional<std::string> target_path(std::string_view target);
/// The decoded value of the query parameter `name` of a request target; nullopt when absent
/// or malformed.
std::optional<std::string> query_parameter(std::string_view target, std::string_view name);

/// The Content-Type of a file served, by its extension ("application/octet-stream" else).
std::string_view mime_type(const std::filesystem::path& file);

}  // namespace labansim::serve

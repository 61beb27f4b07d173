#pragma once
// A JSON text as a tree whose every value knows where it starts in the text, so that a front
// end can report file:line:col and the JSON pointer of a value (nlohmann::json keeps no
// positions). Parsed by nlohmann's SAX parser (docs/frontends.md, "Positions in JSON").
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "support/result.hpp"

namespace labansim::frontends {

enum class JsonKind : std::uint8_t { null, boolean, number, string, array, object };

/// One JSON value. An object's members keep their written order (duplicates included).
struct JsonValue {
  JsonKind kind = JsonKind::null;
  /// Byte offset of the value's first character in the text.
  std::size_t offset = 0;
  /// string: the decoded text; number: the number exactly as written; boolean: "true"/"false".
  std::string text;
  /// array: the elements; object: the members' values.
  std::vector<JsonValue> items;
  /// object: the members' keys (parallel to `items`) and the offsets of their opening quotes.
  std::vector<std::string> keys;
  std::vector<std::size_t> key_offsets;
};

/// The deepest nesting accepted (a deeper text is refused with a diagnostic: the tree is
/// destroyed recursively, so its depth is bounded).
inline constexpr std::size_t kJsonMaxDepth = 64;

/// The tree of `text`, or one diagnostic: the first syntax error with its line and column.
Result<JsonValue> parse_json(std::string_view text, std::string_view file);

/// A JSON pointer (RFC 6901) component: `~` and `/` escaped.
std::string pointer_token(std::string_view key);

/// Byte offsets of the starts of lines, for offset -> line:col in O(log n).
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);
  SourcePosition position(std::size_t offset) const;

 private:
  std::vector<std::size_t> starts_;
  std::size_t size_ = 0;
};

}  // namespace labansim::frontends

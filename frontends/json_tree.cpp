#include "frontends/json_tree.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace labansim::frontends {
namespace {

/// An input iterator over the text that publishes how far nlohmann's lexer has read: a SAX
/// event comes right after its token is read, so the published end locates the token.
struct TrackedIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  const char* p = nullptr;
  const char** read_to = nullptr;

  reference operator*() const { return *p; }
  TrackedIterator& operator++() {
    ++p;
    *read_to = p;
    return *this;
  }
  TrackedIterator operator++(int) {
    TrackedIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const TrackedIterator& o) const { return p == o.p; }
  bool operator!=(const TrackedIterator& o) const { return p != o.p; }
};

bool number_char(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

class TreeBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  TreeBuilder(std::string_view text, const char* const* read_to) : text_(text), read_to_(read_to) {}

  bool null() override { return scalar(JsonKind::null, "null", 4); }
  bool boolean(bool b) override {
    return scalar(JsonKind::boolean, b ? "true" : "false", b ? 4 : 5);
  }
  bool number_integer(number_integer_t) override { return number(); }
  bool number_unsigned(number_unsigned_t) override { return number(); }
  bool number_float(number_float_t, const string_t&) override { return number(); }
  bool string(string_t& s) override {
    JsonValue* v = open_value(string_start());
    if (v == nullptr) return false;
    v->kind = JsonKind::string;
    v->text = std::move(s);
    return true;
  }
  bool binary(binary_t&) override { return false; }  // not produced by the JSON parser
  bool start_object(std::size_t) override { return start(JsonKind::object); }
  bool key(string_t& k) override {
    JsonValue* o = stack_.back();
    o->key_offsets.push_back(string_start());
    o->keys.push_back(std::move(k));
    o->items.emplace_back();
    return true;
  }
  bool end_object() override {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override { return start(JsonKind::array); }
  bool end_array() override {
    stack_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    error_offset_ = position > 0 ? position - 1 : 0;
    std::string what = ex.what();
    const auto at = what.find("while parsing ");
    const auto dash = what.find(" - ", at == std::string::npos ? 0 : at);
    reason_ = dash == std::string::npos ? what : what.substr(dash + 3);
    found_ = last_token;
    return false;
  }

  JsonValue root;
  bool too_deep = false;
  std::size_t error_offset_ = 0;
  std::string reason_;
  std::string found_;

 private:
  std::size_t read() const { return static_cast<std::size_t>(*read_to_ - text_.data()); }

  /// The opening quote of the string token that ends at the read position.
  std::size_t string_start() const {
    std::size_t i = read() - 1;  // the closing quote
    while (i > 0) {
      --i;
      if (text_[i] != '"') continue;
      std::size_t slashes = 0;
      while (slashes < i && text_[i - 1 - slashes] == '\\') ++slashes;
      if (slashes % 2 == 0) return i;
    }
    return 0;
  }

  JsonValue* open_value(std::size_t offset) {
    JsonValue* v = nullptr;
    if (stack_.empty()) {
      v = &root;
    } else if (stack_.back()->kind == JsonKind::array) {
      v = &stack_.back()->items.emplace_back();
    } else {
      v = &stack_.back()->items.back();
    }
    v->offset = offset;
    return v;
  }

  bool scalar(JsonKind kind, const char* word, std::size_t length) {
    JsonValue* v = open_value(read() - length);
    v->kind = kind;
    v->text = word;
    return true;
  }

  bool number() {
    std::size_t end = read();
    if (end > 0 && !number_char(text_[end - 1])) --end;  // the lexer's one character ahead
    std::size_t start = end;
    while (start > 0 && number_char(text_[start - 1])) --start;
    JsonValue* v = open_value(start);
    v->kind = JsonKind::number;
    v->text.assign(text_.substr(start, end - start));
    return true;
  }

  bool start(JsonKind kind) {
    if (stack_.size() >= kJsonMaxDepth) {
      too_deep = true;
      error_offset_ = read() - 1;
      return false;
    }
    JsonValue* v = open_value(read() - 1);
    v->kind = kind;
    stack_.push_back(v);
    return true;
  }

  std::string_view text_;
  const char* const* read_to_;
  std::vector<JsonValue*> stack_;
};

}  // namespace

Result<JsonValue> parse_json(std::string_view text, std::string_view file) {
  const char* read_to = text.data();
  TreeBuilder builder(text, &read_to);
  TrackedIterator first{text.data(), &read_to};
  TrackedIterator last{text.data() + text.size(), &read_to};
  const bool ok = nlohmann::json::sax_parse(first, last, &builder);
  if (ok) return std::move(builder.root);
  Diagnostics diags;
  Diagnostic d;
  d.file = std::string(file);
  d.position = LineIndex(text).position(builder.error_offset_);
  if (builder.too_deep) {
    d.message = "the JSON nests deeper than " + std::to_string(kJsonMaxDepth) + " levels";
  } else {
    d.message = "malformed JSON: " + builder.reason_;
    if (!builder.found_.empty() && builder.found_.size() <= 40) {
      std::string found = builder.found_;
      for (char& c : found) {  // bytes that are not printable ASCII as '?'
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
      }
      d.found = "'" + found + "'";
    }
  }
  diags.add(std::move(d));
  return failure(std::move(diags));
}

std::string pointer_token(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

LineIndex::LineIndex(std::string_view text) : size_(text.size()) {
  starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') starts_.push_back(i + 1);
  }
}

SourcePosition LineIndex::position(std::size_t offset) const {
  offset = std::min(offset, size_);
  const auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  const auto line = static_cast<std::size_t>(it - starts_.begin());
  return SourcePosition{static_cast<int>(line), static_cast<int>(offset - starts_[line - 1] + 1)};
}

}  // namespace labansim::frontends

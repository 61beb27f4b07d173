#include "frontends/gesture_reader.hpp"

#include <cctype>

#include "frontends/gesture_compile.hpp"
#include "frontends/json_tree.hpp"
#include "frontends/numbers.hpp"
#include "notation/validator.hpp"

namespace labansim::frontends {
namespace {

using messages::Rational;

constexpr std::array<std::string_view, 9> kDirectionNames = {
    "forward", "right forward", "right", "right backward", "backward",
    "left backward", "left", "left forward", "place"};
constexpr std::array<std::string_view, 3> kLevelNames = {"high", "normal", "low"};
constexpr std::array<std::string_view, kSuiteLimbs> kLimbKeys = {
    "head", "right elbow", "right wrist", "left elbow", "left wrist"};
constexpr std::array<std::string_view, 8> kKnownFields = {
    "start time", "duration", "head", "right elbow", "right wrist", "left elbow", "left wrist",
    "rotation"};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string in_quotes(std::string_view s) {
  if (s.size() > 40) return "'" + std::string(s.substr(0, 40)) + "...'";
  return "'" + std::string(s) + "'";
}

std::string_view kind_name(JsonKind k) {
  switch (k) {
    case JsonKind::null: return "null";
    case JsonKind::boolean: return "a boolean";
    case JsonKind::number: return "a number";
    case JsonKind::string: return "a string";
    case JsonKind::array: return "an array";
    case JsonKind::object: return "an object";
  }
  return "a value";
}

const JsonValue* member(const JsonValue& object, std::string_view key) {
  for (std::size_t i = 0; i < object.keys.size(); ++i) {
    if (object.keys[i] == key) return &object.items[i];
  }
  return nullptr;
}

/// What the reader knows of one keyframe before the times are put in order.
struct RawKeyframe {
  Keyframe frame;
  std::optional<Rational> time;
  std::size_t time_offset = 0;
  bool time_given = false;
  /// The suite's `"duration": ["-1"]`: the gesture's last keyframe.
  bool end_flag = false;
  bool complete = true;
};

class Reader {
 public:
  Reader(std::string_view text, std::string_view file, Diagnostics& warnings)
      : text_(text), file_(file), lines_(text), warnings_(warnings) {}

  Result<Gesture> run(const JsonValue& root) {
    if (root.kind != JsonKind::object || root.items.empty()) {
      error(root.offset, "", "a gesture file is an object holding one gesture",
            "{\"name\": {\"Position0\": {...}, ...}}", std::string(kind_name(root.kind)));
      return failure(std::move(errors_));
    }
    for (std::size_t i = 1; i < root.keys.size(); ++i) {
      warn(root.key_offsets[i], "/" + pointer_token(root.keys[i]),
           "not read: a gesture file holds one gesture, and the first is read");
    }
    Gesture g;
    g.name = root.keys.front();
    const JsonValue& body = root.items.front();
    const std::string base = "/" + pointer_token(g.name);
    if (const std::size_t n = figure_name(g.name).size(); n > notation::kMaxFigureName) {
      error(root.key_offsets.front(), base, "the gesture's name is too long for a figure name",
            "at most " + std::to_string(notation::kMaxFigureName) + " characters",
            std::to_string(n) + " characters");
      return failure(std::move(errors_));
    }
    if (body.kind != JsonKind::object || body.items.empty()) {
      error(body.offset, base, "a gesture is an object of keyframes",
            "{\"Position0\": {...}, ...}", std::string(kind_name(body.kind)));
      return failure(std::move(errors_));
    }
    std::vector<RawKeyframe> raw;
    for (std::size_t i = 0; i < body.keys.size(); ++i) {
      const std::string& key = body.keys[i];
      const JsonValue& value = body.items[i];
      raw.push_back(keyframe(key, value, base + "/" + pointer_token(key)));
    }
    if (!errors_.empty()) return failure(std::move(errors_));
    put_in_order(raw, base, g);
    if (!errors_.empty()) return failure(std::move(errors_));
    return g;
  }

 private:
  void error(std::size_t offset, std::string pointer, std::string message,
             std::string expected = {}, std::string found = {}) {
    errors_.add(diagnostic(offset, std::move(pointer), std::move(message), std::move(expected),
                           std::move(found)));
  }
  void warn(std::size_t offset, std::string pointer, std::string message) {
    warnings_.add(diagnostic(offset, std::move(pointer), std::move(message), {}, {}));
  }
  Diagnostic diagnostic(std::size_t offset, std::string pointer, std::string message,
                        std::string expected, std::string found) const {
    Diagnostic d;
    d.file = std::string(file_);
    d.position = lines_.position(offset);
    d.message = std::move(message);
    d.expected = std::move(expected);
    d.found = std::move(found);
    d.path = pointer.empty() ? "/" : std::move(pointer);
    return d;
  }

  /// A number given as a number, a string, or an array of one of those (the suite's
  /// `["500"]`). nullopt after an error.
  std::optional<Rational> number(const JsonValue& v, const std::string& pointer,
                                 std::string_view what) {
    const JsonValue* x = &v;
    std::string at = pointer;
    if (x->kind == JsonKind::array) {
      if (x->items.empty()) {
        error(x->offset, pointer, std::string(what) + " is empty", "[\"<number>\"]", "[]");
        return std::nullopt;
      }
      x = &x->items.front();
      at += "/0";
    }
    if (x->kind != JsonKind::string && x->kind != JsonKind::number) {
      error(x->offset, at, std::string(what) + " is not a number", "a number",
            std::string(kind_name(x->kind)));
      return std::nullopt;
    }
    std::string_view t = x->text;
    while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
    while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
    auto r = parse_decimal(t);
    if (!r) {
      error(x->offset, at, std::string(what) + " is not a decimal number within 10^9",
            "a number such as \"500\"", in_quotes(x->text));
    }
    return r;
  }

  std::optional<SuiteSign> sign(const JsonValue& v, const std::string& pointer) {
    if (v.kind != JsonKind::array || v.items.size() < 2 || v.items[0].kind != JsonKind::string ||
        v.items[1].kind != JsonKind::string) {
      error(v.offset, pointer, "a direction sign is [direction, level]",
            "[\"Forward\", \"Normal\"]", std::string(kind_name(v.kind)));
      return std::nullopt;
    }
    SuiteSign s;
    s.offset = v.offset;
    bool ok = true;
    const std::string d = lower(v.items[0].text);
    std::size_t di = 0;
    while (di < kDirectionNames.size() && kDirectionNames[di] != d) ++di;
    if (di == kDirectionNames.size()) {
      error(v.items[0].offset, pointer + "/0", "unknown direction",
            "Forward, Backward, Left, Right, Left Forward, Right Forward, Left Backward, Right "
            "Backward or Place",
            in_quotes(v.items[0].text));
      ok = false;
    } else {
      s.direction = static_cast<SuiteDirection>(di);
    }
    const std::string l = lower(v.items[1].text);
    std::size_t li = 0;
    while (li < kLevelNames.size() && kLevelNames[li] != l) ++li;
    if (li == kLevelNames.size()) {
      error(v.items[1].offset, pointer + "/1", "unknown level", "High, Normal or Low",
            in_quotes(v.items[1].text));
      ok = false;
    } else {
      s.level = static_cast<SuiteLevel>(li);
    }
    if (!ok) return std::nullopt;
    if (v.items.size() > 2) warn(v.items[2].offset, pointer + "/2", "not read: extra elements");
    if (s.direction == SuiteDirection::place && s.level == SuiteLevel::normal) {
      warn(v.offset, pointer,
           "'Place Normal' is no direction (the suite logs 'Unknown place'); read as the "
           "suite's code does: straight down (theta 180)");
    }
    return s;
  }

  std::optional<Rational> rotation(const JsonValue& v, const std::string& pointer) {
    if (v.kind != JsonKind::array || v.items.size() < 2 || v.items[0].kind != JsonKind::string) {
      error(v.offset, pointer, "a rotation is [\"ToRight\" or \"ToLeft\", degrees]",
            "[\"ToRight\", \"45\"]", std::string(kind_name(v.kind)));
      return std::nullopt;
    }
    const std::string sense = lower(v.items[0].text);
    if (sense != "toright" && sense != "toleft") {
      error(v.items[0].offset, pointer + "/0", "unknown sense of rotation",
            "\"ToRight\" or \"ToLeft\"", in_quotes(v.items[0].text));
      return std::nullopt;
    }
    auto degrees = number(v.items[1], pointer + "/1", "the rotation");
    if (!degrees) return std::nullopt;
    return sense == "toright" ? *degrees : -*degrees;
  }

  RawKeyframe keyframe(const std::string& key, const JsonValue& v, const std::string& pointer) {
    RawKeyframe r;
    r.frame.key = key;
    r.frame.offset = v.offset;
    if (v.kind != JsonKind::object) {
      error(v.offset, pointer, "a keyframe is an object", "{\"start time\": [\"500\"], ...}",
            std::string(kind_name(v.kind)));
      r.complete = false;
      return r;
    }
    for (std::size_t i = 0; i < v.keys.size(); ++i) {
      const std::string& k = v.keys[i];
      bool known = false;
      for (auto f : kKnownFields) known = known || f == k;
      if (!known) {
        warn(v.key_offsets[i], pointer + "/" + pointer_token(k),
             "not read: the suite's keyframes have no field " + in_quotes(k));
      }
    }
    if (const JsonValue* t = member(v, "start time")) {
      r.time_given = true;
      r.time_offset = t->offset;
      r.time = number(*t, pointer + "/start time", "the start time");
      if (!r.time) r.complete = false;
    }
    if (const JsonValue* d = member(v, "duration")) {
      // The suite's flag: -1 marks the last keyframe; other values are not used.
      const JsonValue* x = d->kind == JsonKind::array && !d->items.empty() ? &d->items[0] : d;
      if (x->kind == JsonKind::string || x->kind == JsonKind::number) {
        const auto f = parse_decimal(x->text);
        r.end_flag = f && *f == Rational(-1);
      }
    }
    for (std::size_t l = 0; l < kSuiteLimbs; ++l) {
      const JsonValue* s = member(v, kLimbKeys[l]);
      if (s == nullptr) {
        error(v.offset, pointer, "the keyframe has no " + in_quotes(kLimbKeys[l]),
              "a member " + in_quotes(kLimbKeys[l]), {});
        r.complete = false;
        continue;
      }
      auto got = sign(*s, pointer + "/" + std::string(kLimbKeys[l]));
      if (got) {
        r.frame.signs[l] = *got;
      } else {
        r.complete = false;
      }
    }
    if (const JsonValue* rot = member(v, "rotation")) {
      r.frame.rotation_offset = rot->offset;
      r.frame.rotation = rotation(*rot, pointer + "/rotation");
      if (!r.frame.rotation) r.complete = false;
    }
    return r;
  }

  /// The first time after `k` later than `after` (a neighbour to place a keyframe between).
  static std::optional<Rational> next_time(const std::vector<RawKeyframe>& raw, std::size_t k,
                                           const Rational& after) {
    for (std::size_t j = k + 1; j < raw.size(); ++j) {
      if (raw[j].time && *raw[j].time > after) return raw[j].time;
    }
    return std::nullopt;
  }

  /// The suite plays keyframes in file order, each from the previous one's start time to its
  /// own (docs/frontends.md "Times"). Start times must increase; a start time that is missing
  /// or negative (which the suite cannot play as written) is placed between its neighbours,
  /// and a keyframe after the one the suite marks as last that is earlier than it is not
  /// played (as in the suite); each with a warning. Any other time not later than the one
  /// before is an error.
  void put_in_order(std::vector<RawKeyframe>& raw, const std::string& base, Gesture& g) {
    Rational previous{0};
    std::optional<Rational> interval;
    bool ended = false;
    std::string ended_at;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      RawKeyframe& r = raw[k];
      const std::string pointer = base + "/" + pointer_token(r.frame.key);
      Rational t;
      if (r.time && *r.time > previous) {
        t = *r.time;
      } else if (r.time && *r.time >= 0 && !g.keyframes.empty()) {
        if (ended) {
          warn(r.time_offset, pointer + "/start time",
               "not played: the keyframe comes after " + ended_at +
                   ", which the suite's duration -1 marks as the last, and its start time " +
                   to_text(*r.time) + " ms is not later (the suite never reaches it)");
          continue;
        }
        error(r.time_offset, pointer + "/start time",
              "the start time is not later than the previous keyframe's (" + to_text(previous) +
                  " ms): keyframes are played in their order",
              "a time after " + to_text(previous) + " ms", to_text(*r.time) + " ms");
        continue;
      } else {
        const auto next = next_time(raw, k, previous);
        t = next ? (previous + *next) / 2 : previous + interval.value_or(Rational(1000));
        const std::string why = !r.time_given ? "has no start time"
                                : *r.time < 0 ? "has a negative start time (" + to_text(*r.time) +
                                                    " ms), which the suite cannot play as written"
                                              : "starts at 0, where the standard position is";
        warn(r.time_given ? r.time_offset : r.frame.offset, pointer,
             "the keyframe " + why + "; placed at " + to_text(t) + " ms, " +
                 (next ? "midway between its neighbours" : "one interval after the keyframe before"));
      }
      if (!g.keyframes.empty()) interval = t - previous;
      previous = t;
      r.frame.time = t;
      g.keyframes.push_back(std::move(r.frame));
      if (r.end_flag && !ended) {
        ended = true;
        ended_at = g.keyframes.back().key;
      }
    }
  }

  static std::string to_text(const Rational& r) {
    if (r.denominator() == 1) return std::to_string(r.numerator());
    return std::to_string(r.numerator()) + "/" + std::to_string(r.denominator());
  }

  std::string_view text_;
  std::string_view file_;
  LineIndex lines_;
  Diagnostics& warnings_;
  Diagnostics errors_;
};

}  // namespace

SuiteAngles suite_angles(const SuiteSign& sign) {
  SuiteAngles a;
  a.theta = sign.level == SuiteLevel::high ? 45 : sign.level == SuiteLevel::normal ? 90 : 135;
  constexpr std::array<double, 8> kPhi = {0, -45, -90, -135, 180, 135, 90, 45};
  if (sign.direction == SuiteDirection::place) {
    a.phi = 0;
    a.theta = sign.level == SuiteLevel::high ? 5 : sign.level == SuiteLevel::low ? 175 : 180;
  } else {
    a.phi = kPhi[static_cast<std::size_t>(sign.direction)];
  }
  return a;
}

Result<Gesture> read_gesture(std::string_view text, std::string_view file, Diagnostics& warnings) {
  auto tree = parse_json(text, file);
  if (!tree) return failure(tree.error());
  return Reader(text, file, warnings).run(tree.value());
}

}  // namespace labansim::frontends

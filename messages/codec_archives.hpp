#pragma once
// The archives of the record's codec (messages/codec.hpp): they give the fields that
// `describe` lists (messages/message_fields.hpp, or any struct with a `describe` overload in
// this namespace) an encoding. `BinaryWriter` and `BinaryReader` are the record's compact,
// lossless layout (docs/record.md "Fields"): booleans and enums one byte or a varint, integers
// LEB128 varints (signed ones zig-zag), doubles their 8 IEEE bytes little-endian, rationals
// numerator (zig-zag) and denominator, strings and sequences a varint count, optionals a flag
// byte, variants a varint index. `JsonWriter` writes the same fields as one JSON object for
// people and scripts (doubles in their shortest round-trip form, rationals as "n/d" text,
// joints and segments by name, a variant as {"Alternative": value}).
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "body/data_base.hpp"
#include "messages/optional_box.hpp"
#include "messages/message_fields.hpp"

namespace labansim::messages::codec {

static_assert(std::endian::native == std::endian::little, "the record stores doubles as LE");

/// What a QueryReply's segment is recorded as: the registers a primitive changes; the rest
/// comes from the figure's standard body when decoded.
struct SegmentState {
  body::SegmentName name = body::SegmentName::room;
  body::JointName proximal = body::JointName::center_hip;
  body::JointName distal = body::JointName::center_hip;
  double twist = 0;
  body::Vec3 orientation{0.0};
  body::Mat3 frame{1.0};
  body::Mat3 twist_base{1.0};
};
template <class A>
void describe(A& a, SegmentState& m) {
  a("name", m.name);
  a("proximal", m.proximal);
  a("distal", m.distal);
  a("twist", m.twist);
  a("orientation", m.orientation);
  a("frame", m.frame);
  a("twist_base", m.twist_base);
}
/// What a QueryReply's snapshot is recorded as: all that varies in a data base (its root, its
/// stance, its pose and its forbidden registers); decoded, the figure's standard body is given
/// this state and its derived registers are computed afresh.
struct BodyState {
  body::JointName root = body::JointName::center_hip;
  body::Mat3 stance{1.0};
  std::array<body::Mat3, body::kBodySegmentCount> frames{};
  body::Vec3 root_position{0.0};
  std::array<std::vector<body::Vec3>, body::kJointCount> forbidden{};
};
template <class A>
void describe(A& a, BodyState& m) {
  a("root", m.root);
  a("stance", m.stance);
  a("frames", m.frames);
  a("root_position", m.root_position);
  a("forbidden", m.forbidden);
}
SegmentState state_of(const body::Segment& s);
BodyState state_of(const body::BodyDataBase& db);
/// `standard`'s segment `s.name` with the registers of `s`.
body::Segment rebuilt(const body::BodyDataBase& standard, const SegmentState& s);
/// `standard` given the state `s`.
body::BodyDataBase rebuilt(const body::BodyDataBase& standard, const BodyState& s);

/// Exclusive upper bound of an enum's values (the reader rejects others).
std::uint64_t enum_bound(body::JointName);
std::uint64_t enum_bound(body::SegmentName);
std::uint64_t enum_bound(body::LimitKind);
std::uint64_t enum_bound(Horizontal);
std::uint64_t enum_bound(Level);
std::uint64_t enum_bound(Sagittal);
std::uint64_t enum_bound(BendStretchKind);
std::uint64_t enum_bound(Degree);
std::uint64_t enum_bound(DescriptionKind);
std::uint64_t enum_bound(RevolutionSense);
std::uint64_t enum_bound(RevolutionOrigin);
std::uint64_t enum_bound(RevolutionKind);
std::uint64_t enum_bound(VirtualContact::Location);
std::uint64_t enum_bound(GeneratedContact::Action);
std::uint64_t enum_bound(SupportPart);
std::uint64_t enum_bound(InstructionEvent::Kind);
std::uint64_t enum_bound(Query::Kind);
std::uint64_t enum_bound(Mutation::Kind);
/// The JSON text of an enum's value: a name where the project has one, else its number.
std::string enum_text(body::JointName v);
std::string enum_text(body::SegmentName v);
std::string enum_text(body::LimitKind v);
std::string enum_text(InstructionEvent::Kind v);
std::string enum_text(Query::Kind v);
std::string enum_text(Mutation::Kind v);
template <class E>
std::string enum_text(E v) {
  return std::to_string(static_cast<std::uint64_t>(v));
}
/// The name a variant's alternative is written under in JSON.
template <class T>
std::string_view alternative_name();

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_optional<OptionalBox<T>> : std::true_type {};  // coded as std::optional
template <class T>
struct is_shared : std::false_type {};
template <class T>
struct is_shared<std::shared_ptr<T>> : std::true_type {};
template <class T>
struct is_variant : std::false_type {};
template <class... T>
struct is_variant<std::variant<T...>> : std::true_type {};
template <class T>
concept Sequence = requires(T t) {
  t.size();
  t.begin();
  typename T::value_type;
}
&&!std::is_same_v<T, std::string>;

/// Appends the encoding of fields to `out`.
class BinaryWriter {
 public:
  explicit BinaryWriter(std::string& out) : out_(out) {}
  template <class T>
  void operator()(std::string_view, const T& v) {
    put(v);
  }
  void segment(std::string_view, const std::shared_ptr<const body::Segment>& s) {
    put(s ? std::optional<SegmentState>(state_of(*s)) : std::nullopt);
  }
  void snapshot(std::string_view, const std::shared_ptr<const body::BodyDataBase>& s) {
    put(s ? std::optional<BodyState>(state_of(*s)) : std::nullopt);
  }
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(static_cast<char>(v | 0x80));
      v >>= 7;
    }
    out_.push_back(static_cast<char>(v));
  }
  template <class T>
  void put(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      out_.push_back(v ? 1 : 0);
    } else if constexpr (std::is_enum_v<T>) {
      varint(static_cast<std::uint64_t>(v));
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      const auto s = static_cast<std::int64_t>(v);
      varint((static_cast<std::uint64_t>(s) << 1) ^ static_cast<std::uint64_t>(s >> 63));
    } else if constexpr (std::is_integral_v<T>) {
      varint(static_cast<std::uint64_t>(v));
    } else if constexpr (std::is_same_v<T, double>) {
      char b[8];
      std::memcpy(b, &v, 8);
      out_.append(b, 8);
    } else if constexpr (std::is_same_v<T, Rational>) {
      put(v.numerator());
      put(v.denominator());
    } else if constexpr (std::is_same_v<T, body::Vec3> || std::is_same_v<T, body::Mat3>) {
      // The doubles in their order (a matrix by columns), each as put(double) writes it.
      static_assert(sizeof(T) == sizeof(double) * (std::is_same_v<T, body::Vec3> ? 3 : 9));
      char b[sizeof(T)];
      std::memcpy(b, &v, sizeof(T));
      out_.append(b, sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      varint(v.size());
      out_.append(v);
    } else if constexpr (is_optional<T>::value || is_shared<T>::value) {
      put(static_cast<bool>(v));
      if (v) put(*v);
    } else if constexpr (is_variant<T>::value) {
      varint(v.index());
      std::visit([&](const auto& x) { put(x); }, v);
    } else if constexpr (Sequence<T>) {
      varint(v.size());
      for (const auto& x : v) put(x);
    } else {
      describe(*this, const_cast<T&>(v));
    }
  }

 private:
  std::string& out_;
};

/// A record's bytes that do not decode: where, and what was expected there.
struct DecodeError {
  std::size_t offset = 0;
  std::string what;
};

/// Reads fields from bytes BinaryWriter wrote; throws DecodeError on bytes it did not write.
/// `standard`: the figure's standard body, which a QueryReply's segment and snapshot are
/// rebuilt on (nullptr: the default figure's).
class BinaryReader {
 public:
  BinaryReader(std::string_view bytes, const body::BodyDataBase* standard)
      : bytes_(bytes), standard_(standard) {}
  template <class T>
  void operator()(std::string_view, T& v) {
    get(v);
  }
  void segment(std::string_view, std::shared_ptr<const body::Segment>& s);
  void snapshot(std::string_view, std::shared_ptr<const body::BodyDataBase>& s);
  std::size_t offset() const { return at_; }
  bool done() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(std::string what) const { throw DecodeError{at_, std::move(what)}; }
  /// As fail, at the start of the value being read.
  [[noreturn]] void refuse(std::string what) const { throw DecodeError{start_, std::move(what)}; }
  std::uint8_t byte() {
    if (at_ >= bytes_.size()) fail("a byte (the data ends)");
    return static_cast<std::uint8_t>(bytes_[at_++]);
  }
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t b = byte();
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if ((b & 0x80) == 0) return v;
    }
    fail("a varint of at most 10 bytes");
  }
  std::string_view take(std::size_t n) {
    if (n > bytes_.size() - at_) fail(std::to_string(n) + " more bytes (the data ends)");
    const std::string_view s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <class T>
  void get(T& v) {
    start_ = at_;  // where a value that does not decode began
    if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t b = byte();
      if (b > 1) refuse("a boolean (0 or 1)");
      v = b == 1;
    } else if constexpr (std::is_enum_v<T>) {
      const std::uint64_t x = varint();
      if (x >= enum_bound(T{})) refuse("an enumerator below " + std::to_string(enum_bound(T{})));
      v = static_cast<T>(x);
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      const std::uint64_t z = varint();
      v = static_cast<T>(static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1));
    } else if constexpr (std::is_integral_v<T>) {
      const std::uint64_t x = varint();
      if (x > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) refuse("a smaller count");
      v = static_cast<T>(x);
    } else if constexpr (std::is_same_v<T, double>) {
      std::memcpy(&v, take(8).data(), 8);
    } else if constexpr (std::is_same_v<T, Rational>) {
      std::int64_t n = 0, d = 0;
      get(n);
      get(d);
      if (d <= 0) refuse("a rational with a positive denominator");
      v = Rational(n, d);
      if (v.numerator() != n || v.denominator() != d) refuse("a rational in lowest terms");
    } else if constexpr (std::is_same_v<T, body::Vec3>) {
      for (int i = 0; i < 3; ++i) get(v[i]);
    } else if constexpr (std::is_same_v<T, body::Mat3>) {
      for (int c = 0; c < 3; ++c) get(v[c]);
    } else if constexpr (std::is_same_v<T, std::string>) {
      v = std::string(take(varint()));
    } else if constexpr (is_optional<T>::value) {
      v.reset();
      if (flag()) get(v.emplace());
    } else if constexpr (is_shared<T>::value) {
      v.reset();
      if (flag()) {
        auto p = std::make_shared<std::remove_const_t<typename T::element_type>>();
        get(*p);
        v = std::move(p);
      }
    } else if constexpr (is_variant<T>::value) {
      const std::uint64_t i = varint();
      if (i >= std::variant_size_v<T>)
        fail("an alternative below " + std::to_string(std::variant_size_v<T>));
      nested([&] { emplace(v, i, std::make_index_sequence<std::variant_size_v<T>>{}); });
    } else if constexpr (Sequence<T>) {
      const std::uint64_t n = varint();
      if constexpr (requires { v.resize(n); }) {
        if (n > bytes_.size() - at_) fail("a count no larger than the bytes left");
        v.clear();
        v.resize(n);
      } else if (n != v.size()) {
        fail("a count of " + std::to_string(v.size()));
      }
      nested([&] {
        for (auto& x : v) get(x);
      });
    } else {
      nested([&] { describe(*this, v); });
    }
  }

 private:
  bool flag() {
    bool b = false;
    get(b);
    return b;
  }
  template <class F>
  void nested(F&& f) {
    if (++depth_ > 64) fail("data nested at most 64 deep");
    f();
    --depth_;
  }
  template <class V, std::size_t... I>
  void emplace(V& v, std::uint64_t i, std::index_sequence<I...>) {
    (void)((i == I ? (get(v.template emplace<I>()), true) : false) || ...);
  }

  std::string_view bytes_;
  const body::BodyDataBase* standard_;
  std::size_t at_ = 0;
  std::size_t start_ = 0;
  int depth_ = 0;
};

/// Writes fields as a JSON object's members (`"name":value`) to `out`.
class JsonWriter {
 public:
  explicit JsonWriter(std::string& out) : out_(out) {}
  template <class T>
  void operator()(std::string_view name, const T& v) {
    key(name);
    put(v);
  }
  void segment(std::string_view name, const std::shared_ptr<const body::Segment>& s) {
    key(name);
    put(s ? std::optional<SegmentState>(state_of(*s)) : std::nullopt);
  }
  void snapshot(std::string_view name, const std::shared_ptr<const body::BodyDataBase>& s) {
    key(name);
    put(s ? std::optional<BodyState>(state_of(*s)) : std::nullopt);
  }
  void key(std::string_view name) {
    if (!first_) out_.push_back(',');
    first_ = false;
    string(name);
    out_.push_back(':');
  }
  void string(std::string_view s);
  void number(double d);
  template <class T>
  void put(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      out_ += v ? "true" : "false";
    } else if constexpr (std::is_enum_v<T>) {
      const std::string t = enum_text(v);
      if (!t.empty() && (t[0] < '0' || t[0] > '9'))
        string(t);
      else
        out_ += t;
    } else if constexpr (std::is_integral_v<T>) {
      out_ += std::to_string(v);
    } else if constexpr (std::is_same_v<T, double>) {
      number(v);
    } else if constexpr (std::is_same_v<T, Rational>) {
      string(to_string(v));
    } else if constexpr (std::is_same_v<T, body::Vec3>) {
      out_.push_back('[');
      for (int i = 0; i < 3; ++i) {
        if (i) out_.push_back(',');
        number(v[i]);
      }
      out_.push_back(']');
    } else if constexpr (std::is_same_v<T, body::Mat3>) {
      out_.push_back('[');
      for (int c = 0; c < 3; ++c) {
        if (c) out_.push_back(',');
        put(body::Vec3(v[c]));
      }
      out_.push_back(']');
    } else if constexpr (std::is_same_v<T, std::string>) {
      string(v);
    } else if constexpr (is_optional<T>::value || is_shared<T>::value) {
      if (v)
        put(*v);
      else
        out_ += "null";
    } else if constexpr (is_variant<T>::value) {
      std::visit(
          [this](const auto& x) {
            out_.push_back('{');
            string(alternative_name<std::decay_t<decltype(x)>>());
            out_.push_back(':');
            put(x);
            out_.push_back('}');
          },
          v);
    } else if constexpr (Sequence<T>) {
      out_.push_back('[');
      bool first = true;
      for (const auto& x : v) {
        if (!first) out_.push_back(',');
        first = false;
        put(x);
      }
      out_.push_back(']');
    } else {
      object(v);
    }
  }
  /// `{` the fields of `v` `}`.
  template <class T>
  void object(const T& v) {
    out_.push_back('{');
    const bool outer = first_;
    first_ = true;
    describe(*this, const_cast<T&>(v));
    first_ = outer;
    out_.push_back('}');
  }

 private:
  std::string& out_;
  bool first_ = true;
};

}  // namespace labansim::messages::codec

#include "messages/codec.hpp"

#include <bitset>
#include <cstdio>

#include "messages/codec_archives.hpp"

namespace labansim::messages {
namespace codec {

std::uint64_t enum_bound(body::JointName) { return body::kJointCount; }
std::uint64_t enum_bound(body::SegmentName) { return body::kSegmentCount; }
std::uint64_t enum_bound(body::LimitKind) { return 4; }
std::uint64_t enum_bound(Horizontal) { return 3; }
std::uint64_t enum_bound(Level) { return 3; }
std::uint64_t enum_bound(Sagittal) { return 3; }
std::uint64_t enum_bound(BendStretchKind) { return 4; }
std::uint64_t enum_bound(Degree) { return 3; }
std::uint64_t enum_bound(DescriptionKind) { return 2; }
std::uint64_t enum_bound(RevolutionSense) { return 2; }
std::uint64_t enum_bound(RevolutionOrigin) { return 3; }
std::uint64_t enum_bound(RevolutionKind) { return 2; }
std::uint64_t enum_bound(VirtualContact::Location) { return 2; }
std::uint64_t enum_bound(GeneratedContact::Action) { return 2; }
std::uint64_t enum_bound(SupportPart) { return 3; }
std::uint64_t enum_bound(InstructionEvent::Kind) { return 4; }
std::uint64_t enum_bound(Query::Kind) { return 9; }
std::uint64_t enum_bound(Mutation::Kind) { return 6; }

std::string enum_text(body::JointName v) { return std::string(body::name(v)); }
std::string enum_text(body::SegmentName v) { return std::string(body::name(v)); }
std::string enum_text(body::LimitKind v) {
  static constexpr const char* k[] = {"stop", "twist", "forbidden", "reach"};
  return k[static_cast<int>(v)];
}
std::string enum_text(InstructionEvent::Kind v) {
  static constexpr const char* k[] = {"started", "finished", "limit", "refused"};
  return k[static_cast<int>(v)];
}
std::string enum_text(Query::Kind v) {
  static constexpr const char* k[] = {
      "position", "cross",   "resolve", "segment", "rooting", "relation", "resolve_with_position",
      "point",    "snapshot"};
  return k[static_cast<int>(v)];
}
std::string enum_text(Mutation::Kind v) {
  static constexpr const char* k[] = {"MOVE", "ROTATE", "TWIST", "BEND", "FORBID", "SEQUENCE"};
  return k[static_cast<int>(v)];
}

#define LABANSIM_ALTERNATIVE(T, NAME)      \
  template <>                              \
  std::string_view alternative_name<T>() { \
    return NAME;                           \
  }
LABANSIM_ALTERNATIVE(body::JointName, "joint")
LABANSIM_ALTERNATIVE(body::AbsoluteVector, "AbsoluteVector")
LABANSIM_ALTERNATIVE(body::LocalVector, "LocalVector")
LABANSIM_ALTERNATIVE(body::FixedDirection, "FixedDirection")
LABANSIM_ALTERNATIVE(body::BodyDirection, "BodyDirection")
LABANSIM_ALTERNATIVE(body::TangentDirection, "TangentDirection")
LABANSIM_ALTERNATIVE(Surface, "Surface")
LABANSIM_ALTERNATIVE(Segment, "Segment")
LABANSIM_ALTERNATIVE(Leading, "Leading")
LABANSIM_ALTERNATIVE(Following, "Following")
LABANSIM_ALTERNATIVE(Outward, "Outward")
LABANSIM_ALTERNATIVE(Inward, "Inward")
LABANSIM_ALTERNATIVE(Guidance, "Guidance")
LABANSIM_ALTERNATIVE(DirectionDescription, "DirectionDescription")
LABANSIM_ALTERNATIVE(CoordinateTriple, "CoordinateTriple")
LABANSIM_ALTERNATIVE(ModifiedCoordinateTriple, "ModifiedCoordinateTriple")
LABANSIM_ALTERNATIVE(AngularModifier, "AngularModifier")
LABANSIM_ALTERNATIVE(BendStretch, "BendStretch")
LABANSIM_ALTERNATIVE(WholeBody, "WholeBody")
LABANSIM_ALTERNATIVE(WholeRoom, "WholeRoom")
LABANSIM_ALTERNATIVE(InternalOrigin, "InternalOrigin")
LABANSIM_ALTERNATIVE(ExternalOrigin, "ExternalOrigin")
LABANSIM_ALTERNATIVE(SpaceOrientation, "SpaceOrientation")
LABANSIM_ALTERNATIVE(BodyOrientation, "BodyOrientation")
LABANSIM_ALTERNATIVE(PerpendicularOrientation, "PerpendicularOrientation")
LABANSIM_ALTERNATIVE(LineOfDirection, "LineOfDirection")
LABANSIM_ALTERNATIVE(DirectionSign, "DirectionSign")
LABANSIM_ALTERNATIVE(RevolutionSign, "RevolutionSign")
LABANSIM_ALTERNATIVE(FacingSign, "FacingSign")
LABANSIM_ALTERNATIVE(ShapeDescription, "ShapeDescription")
LABANSIM_ALTERNATIVE(NullInstruction, "NullInstruction")
LABANSIM_ALTERNATIVE(ContactBodySource, "body")
LABANSIM_ALTERNATIVE(ContactObjectSource, "object")
#undef LABANSIM_ALTERNATIVE

SegmentState state_of(const body::Segment& s) {
  return SegmentState{s.name,        s.proximal, s.distal,    s.twist.current,
                      s.orientation, s.frame,    s.twist_base};
}

BodyState state_of(const body::BodyDataBase& db) {
  BodyState s;
  s.root = db.rooting().root();
  s.stance = db.stance();
  s.frames = db.pose().frames;
  s.root_position = db.pose().root_position;
  for (int j = 0; j < body::kJointCount; ++j)
    s.forbidden[static_cast<std::size_t>(j)] = db.forbidden(body::joint_at(j));
  return s;
}

body::Segment rebuilt(const body::BodyDataBase& standard, const SegmentState& s) {
  body::Segment out = standard.segment(s.name);
  out.proximal = s.proximal;
  out.distal = s.distal;
  out.twist.current = s.twist;
  out.orientation = s.orientation;
  out.frame = s.frame;
  out.twist_base = s.twist_base;
  return out;
}

body::BodyDataBase rebuilt(const body::BodyDataBase& standard, const BodyState& s) {
  body::BodyDataBase db = standard;
  if (db.rooting().root() != s.root) db.reroot(s.root);
  db.set_stance(s.stance);
  for (int j = 0; j < body::kJointCount; ++j) {
    const auto& f = s.forbidden[static_cast<std::size_t>(j)];
    if (f != db.forbidden(body::joint_at(j))) db.set_forbidden(body::joint_at(j), f);
  }
  body::Pose pose;
  pose.frames = s.frames;
  pose.root_position = s.root_position;
  std::bitset<body::kBodySegmentCount> all;
  all.set();
  db.commit(pose, all);
  return db;
}

namespace {

// The body a segment or snapshot is rebuilt on when the reader is given none: the default
// figure (only the recorded registers differ from figure to figure, and JSON prints only them).
const body::BodyDataBase& default_body() {
  static const body::BodyDataBase db = body::BodyDataBase::standard();
  return db;
}

}  // namespace

void BinaryReader::segment(std::string_view, std::shared_ptr<const body::Segment>& s) {
  std::optional<SegmentState> state;
  get(state);
  s.reset();
  if (!state) return;
  if (static_cast<int>(state->name) >= body::kBodySegmentCount) fail("a body segment");
  s = std::make_shared<const body::Segment>(
      rebuilt(standard_ ? *standard_ : default_body(), *state));
}

void BinaryReader::snapshot(std::string_view, std::shared_ptr<const body::BodyDataBase>& s) {
  std::optional<BodyState> state;
  get(state);
  s.reset();
  if (!state) return;
  if (state->root == body::JointName::center_of_gravity) fail("a body joint as the root");
  s = std::make_shared<const body::BodyDataBase>(
      rebuilt(standard_ ? *standard_ : default_body(), *state));
}

void JsonWriter::string(std::string_view s) {
  out_.push_back('"');
  for (const char c : s) {
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      case '\r':
        out_ += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", static_cast<unsigned>(c));
          out_ += b;
        } else {
          out_.push_back(c);
        }
    }
  }
  out_.push_back('"');
}

void JsonWriter::number(double d) {
  if (!std::isfinite(d)) {
    string(std::isnan(d) ? "nan" : d > 0 ? "inf" : "-inf");
    return;
  }
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, d);
  out_.append(b, r.ptr);
}

}  // namespace codec

void encode(const NetworkMessage& m, std::string& out) {
  codec::BinaryWriter w(out);
  std::visit([&w](const auto& x) { w.put(x); }, m);
}

namespace {

template <std::size_t... I>
NetworkMessage decode_as(codec::BinaryReader& r, std::uint8_t type, std::index_sequence<I...>) {
  NetworkMessage m;
  (void)((type == I ? (r.get(m.emplace<I>()), true) : false) || ...);
  return m;
}

}  // namespace

Result<NetworkMessage> decode(std::string_view bytes, std::uint8_t type,
                              const body::BodyDataBase* standard, const std::string& file,
                              std::size_t at) {
  codec::BinaryReader r(bytes, standard);
  const auto error = [&](std::size_t offset, std::string what) {
    Diagnostics d;
    d.add(Diagnostic{file,
                     {},
                     "a message's fields do not decode",
                     what,
                     "byte " + std::to_string(at + offset),
                     "byte " + std::to_string(at + offset)});
    return failure(std::move(d));
  };
  if (type >= kMessageTypes)
    return error(0, "a message type below " + std::to_string(kMessageTypes));
  try {
    NetworkMessage m = decode_as(r, type, std::make_index_sequence<kMessageTypes>{});
    if (!r.done()) return error(r.offset(), "the message's end (bytes are left)");
    return m;
  } catch (const codec::DecodeError& e) {
    return error(e.offset, e.what);
  }
}

void append_json(const NetworkMessage& m, std::string& out) {
  codec::JsonWriter w(out);
  std::visit([&w](const auto& x) { w.object(x); }, m);
}

bool append_json(std::string_view bytes, std::uint8_t type, const body::BodyDataBase* standard,
                 std::string& out) {
  auto m = decode(bytes, type, standard);
  if (!m) return false;
  append_json(m.value(), out);
  return true;
}

namespace {

// Collects each field's JSON text.
class FieldTexts {
 public:
  template <class T>
  void operator()(std::string_view name, const T& v) {
    std::string text;
    codec::JsonWriter(text).put(v);
    out.emplace_back(std::string(name), std::move(text));
  }
  template <class P>
  void segment(std::string_view name, const P& p) {
    special(name, p, &codec::JsonWriter::segment);
  }
  template <class P>
  void snapshot(std::string_view name, const P& p) {
    special(name, p, &codec::JsonWriter::snapshot);
  }
  std::vector<std::pair<std::string, std::string>> out;

 private:
  template <class P, class F>
  void special(std::string_view name, const P& p, F f) {
    std::string text;
    codec::JsonWriter w(text);
    (w.*f)("", p);
    out.emplace_back(std::string(name), text.substr(3));  // without the empty key `"":`
  }
};

}  // namespace

std::vector<std::pair<std::string, std::string>> field_texts(const NetworkMessage& m) {
  FieldTexts t;
  std::visit([&t](const auto& x) { codec::describe(t, const_cast<std::decay_t<decltype(x)>&>(x)); },
             m);
  return std::move(t.out);
}

std::uint8_t type_index(std::string_view name) {
  NetworkMessage m;
  for (std::uint8_t i = 0; i < kMessageTypes; ++i) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (void)((i == I ? (m.emplace<I>(), true) : false) || ...);
    }
    (std::make_index_sequence<kMessageTypes>{});
    if (type_name(m) == name) return i;
  }
  return kMessageTypes;
}

}  // namespace labansim::messages

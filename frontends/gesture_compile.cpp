#include "frontends/gesture_compile.hpp"

#include <cmath>

#include "frontends/directions.hpp"
#include "frontends/json_tree.hpp"
#include "frontends/numbers.hpp"

namespace labansim::frontends {
namespace {

using body::JointName;
using messages::Rational;

constexpr std::array<std::string_view, kSuiteLimbs> kLimbKeys = {
    "head", "right elbow", "right wrist", "left elbow", "left wrist"};

messages::DirectionSign direction_sign(const Rational& duration, const Vec3& v, JointName proximal) {
  messages::DirectionSign s;
  s.duration = duration;
  s.direction = direction_of(v);
  s.proximal_joint = proximal;
  s.kind = messages::DescriptionKind::position;
  return s;
}

/// The cross of a segment (from `proximal` to `distal`): origin `distal`, up along the
/// segment, forward its front (its surface's point 0).
messages::PlacementModifier segment_cross(JointName proximal, JointName distal) {
  messages::PlacementModifier p;
  p.origin = messages::InternalOrigin{distal};
  p.orientation.low_high = messages::BodyOrientation{proximal, distal};
  p.orientation.backward_forward = messages::PerpendicularOrientation{
      messages::Surface{{proximal, distal}, Rational(1, 2), Rational(0)}};
  return p;
}

/// The forearm's direction sign in the upper arm's own cross (origin the elbow, up toward the
/// shoulder, forward the upper arm's front, which is the elbow's flexion direction): the
/// elbow's flexion, so that every cycle's target lies in the hinge's plane however the upper
/// arm moves and twists meanwhile; at the sign's end the forearm has the room direction of
/// the plan (docs/frontends.md "Gestures").
messages::DirectionSign forearm_sign(const Rational& duration, double flexion, bool left) {
  const JointName shoulder = left ? JointName::left_shoulder : JointName::right_shoulder;
  const JointName elbow = left ? JointName::left_elbow : JointName::right_elbow;
  messages::DirectionSign s =
      direction_sign(duration, Vec3(std::sin(flexion), 0, -std::cos(flexion)), elbow);
  messages::PlacementModifier p;
  p.origin = messages::InternalOrigin{elbow};
  p.orientation.low_high = messages::BodyOrientation{elbow, shoulder};
  p.orientation.backward_forward = messages::PerpendicularOrientation{
      messages::Surface{{shoulder, elbow}, Rational(1, 2), Rational(0)}};
  s.modifiers.placement = p;
  return s;
}

/// A stream of direction signs with, beside them, the twists of the same segment (from the
/// joint `proximal` to `joint`): the twist that each keyframe needs minus the twists already
/// written, to 1/1000 degree, so that rounding does not add up.
class TwistedStream {
 public:
  TwistedStream(JointName joint, JointName proximal, std::size_t keyframes)
      : joint_(joint), proximal_(proximal) {
    directions_.instructions.reserve(keyframes);
    twists_.instructions.reserve(2 * keyframes);
  }

  void add(const Rational& duration, const Vec3& direction, double twist,
           const messages::OptionalBox<messages::PlacementModifier>& cross = std::nullopt) {
    auto sign = direction_sign(duration, direction, proximal_);
    sign.modifiers.placement = cross;
    directions_.instructions.push_back(std::move(sign));
    const auto goal = static_cast<std::int64_t>(
        std::llround(twist / (2 * body::kPi) * static_cast<double>(kTurnDenominator)));
    const std::int64_t change = goal - written_;
    if (change == 0) {
      twists_.instructions.push_back(messages::NullInstruction{duration});
      return;
    }
    any_twist_ = true;
    written_ = goal;
    // The twist takes the second half of the interval: a twist's sense is the segment's
    // direction when it begins (actors/execution.cpp), and from the middle of the segment's
    // path on it stays within 90 degrees of it (the path turns at most 180 degrees).
    const Rational first_half = duration / 2;
    twists_.instructions.push_back(messages::NullInstruction{first_half});
    messages::RevolutionSign r;
    r.duration = duration - first_half;
    r.proximal_joint = proximal_;
    r.axis = messages::Segment{proximal_, joint_};
    // Counterclockwise about the segment from the proximal joint: a positive twist (docs/body.md
    // "The primitives": right-hand rule about the direction from the fixed end to the joint).
    r.amount.sign = change > 0 ? messages::RevolutionSense::counterclockwise
                               : messages::RevolutionSense::clockwise;
    r.amount.magnitude = Rational(change > 0 ? change : -change, kTurnDenominator);
    r.amount.origin = messages::RevolutionOrigin::current;
    r.kind = messages::RevolutionKind::twist;
    twists_.instructions.push_back(r);
  }

  messages::JointStream stream() && {
    messages::JointStream s;
    s.joint = joint_;
    if (any_twist_) {
      messages::Concurrency c;
      c.substreams.push_back(std::move(directions_));
      c.substreams.push_back(std::move(twists_));
      s.stream.elements.push_back(std::move(c));
    } else {
      s.stream.elements.push_back(std::move(directions_));
    }
    return s;
  }

 private:
  JointName joint_, proximal_;
  messages::Substream directions_, twists_;
  /// The twist written so far, in 1/kTurnDenominator of a turn.
  std::int64_t written_ = 0;
  bool any_twist_ = false;
};

/// The base's turn to `degrees` clockwise from the room's front (a whole-body revolution
/// `from absolute`), starting at `start` for `duration`.
messages::ProgressionInstruction base_turn(const Rational& start, const Rational& duration,
                                           const Rational& degrees) {
  messages::RevolutionSign r;
  r.duration = duration;
  r.proximal_joint = JointName::center_hip;
  r.axis = messages::DirectionDescription{messages::CoordinateTriple{
      messages::Horizontal::place, messages::Level::high, messages::Sagittal::place}};
  const Rational turns = degrees / 360;
  r.amount.sign = turns >= 0 ? messages::RevolutionSense::clockwise
                             : messages::RevolutionSense::counterclockwise;
  r.amount.magnitude = nearest_rational(std::abs(messages::to_double(turns)), kTurnDenominator);
  r.amount.origin = messages::RevolutionOrigin::absolute;
  r.kind = messages::RevolutionKind::rotate;
  messages::ProgressionInstruction turn;
  turn.agent = messages::WholeBody{};
  turn.start = start;
  messages::Substream one;
  one.instructions.push_back(r);
  turn.action.substreams.push_back(std::move(one));
  return turn;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

}  // namespace

std::vector<KeyframePlan> plan_gesture(const Gesture& gesture, const GestureBody& body) {
  std::vector<KeyframePlan> plans;
  std::array<double, 2> twists{0, 0};
  Rational base{0};
  for (const Keyframe& k : gesture.keyframes) {
    KeyframePlan p;
    p.time = k.time;
    for (std::size_t l = 0; l < kSuiteLimbs; ++l) p.goals[l] = suite_vector(suite_angles(k.signs[l]));
    using L = SuiteLimb;
    const auto at = [&](L limb) { return p.goals[static_cast<std::size_t>(limb)]; };
    p.arms[0] = body.arm(false, at(L::right_elbow), at(L::right_wrist), twists[0]);
    p.arms[1] = body.arm(true, at(L::left_elbow), at(L::left_wrist), twists[1]);
    twists = {p.arms[0].twist, p.arms[1].twist};
    p.head = body.head(k.signs[static_cast<std::size_t>(L::head)]);
    if (k.rotation) base = *k.rotation;
    p.base = base;
    plans.push_back(std::move(p));
  }
  return plans;
}

namespace {

/// A warning at each limb of a keyframe whose pose the limits do not admit.
template <class Warn>
void warn_limits(const KeyframePlan& p, const Keyframe& k, const std::string& pointer,
                 const Warn& warn) {
  const std::array<std::pair<std::size_t, const std::vector<std::string>*>, 3> limits = {{
      {static_cast<std::size_t>(SuiteLimb::right_elbow), &p.arms[0].limits},
      {static_cast<std::size_t>(SuiteLimb::left_elbow), &p.arms[1].limits},
      {static_cast<std::size_t>(SuiteLimb::head), &p.head.limits},
  }};
  for (const auto& [limb, list] : limits) {
    if (list->empty()) continue;
    const std::string part = limb == 0 ? "the head" : limb == 1 ? "the right arm" : "the left arm";
    warn(k.signs[limb].offset, pointer + "/" + std::string(kLimbKeys[limb]),
         "the body's limits do not admit " + part + "'s pose (" + joined(*list) +
             "): the nearest admissible pose is taken");
  }
}

}  // namespace

messages::Program compile_gesture(const Gesture& gesture, const std::vector<KeyframePlan>& plans,
                                  std::string_view file, std::string_view text,
                                  Diagnostics& warnings) {
  const LineIndex lines(text);
  const auto warn = [&](std::size_t offset, std::string pointer, std::string message) {
    Diagnostic d;
    d.file = std::string(file);
    d.position = lines.position(offset);
    d.message = std::move(message);
    d.path = std::move(pointer);
    warnings.add(std::move(d));
  };
  messages::Program program;
  program.settings.seconds_per_time_unit = Rational(1, 1000);
  program.settings.convention = messages::CoordinateConvention::sphere;
  messages::FigureProgram figure;
  figure.name = figure_name(gesture.name);

  const std::size_t n = plans.size();
  TwistedStream right_upper(JointName::right_elbow, JointName::right_shoulder, n);
  TwistedStream left_upper(JointName::left_elbow, JointName::left_shoulder, n);
  TwistedStream neck(JointName::neck, JointName::center_shoulder, n);
  TwistedStream head(JointName::head, JointName::neck, n);
  messages::Substream right_forearm, left_forearm;
  right_forearm.instructions.reserve(n);
  left_forearm.instructions.reserve(n);
  Rational previous{0}, base{0};
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const KeyframePlan& p = plans[i];
    const Keyframe& k = gesture.keyframes[i];
    const Rational d = p.time - previous;
    const std::string pointer = "/" + pointer_token(gesture.name) + "/" + pointer_token(k.key);
    right_upper.add(d, p.arms[0].upper, p.arms[0].twist);
    left_upper.add(d, p.arms[1].upper, p.arms[1].twist);
    right_forearm.instructions.push_back(forearm_sign(d, p.arms[0].flexion, false));
    left_forearm.instructions.push_back(forearm_sign(d, p.arms[1].flexion, true));
    neck.add(d, p.head.neck, p.head.neck_twist);
    // The head's direction in the neck's own cross: each cycle's target keeps the head's
    // relation to the neck between the two admissible ones, however the neck moves.
    head.add(d, p.head.head_in_neck, p.head.head_twist,
             segment_cross(JointName::center_shoulder, JointName::neck));
    warn_limits(p, k, pointer, warn);
    if (p.base != base) {
      figure.progression.instructions.push_back(base_turn(previous, d, p.base));
      base = p.base;
    }
    previous = p.time;
  }
  const auto plain = [](JointName joint, messages::Substream&& sub) {
    messages::JointStream s;
    s.joint = joint;
    s.stream.elements.push_back(std::move(sub));
    return s;
  };
  figure.streams.push_back(std::move(right_upper).stream());
  figure.streams.push_back(plain(JointName::right_wrist, std::move(right_forearm)));
  figure.streams.push_back(std::move(left_upper).stream());
  figure.streams.push_back(plain(JointName::left_wrist, std::move(left_forearm)));
  figure.streams.push_back(std::move(neck).stream());
  figure.streams.push_back(std::move(head).stream());
  program.figures.push_back(std::move(figure));
  return program;
}

std::string figure_name(std::string_view text) {
  std::string out;
  for (char c : text) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-';
    out += word ? c : '_';
  }
  if (out.empty() || !((out[0] >= 'a' && out[0] <= 'z') || (out[0] >= 'A' && out[0] <= 'Z') ||
                       out[0] == '_')) {
    out = "g_" + out;
  }
  return out;
}

}  // namespace labansim::frontends

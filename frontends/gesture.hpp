#pragma once
// A Microsoft LabanotationSuite gesture as read from its JSON (docs/frontends.md, "Gestures"):
// keyframes of five direction signs and a turn of the base, each with the place it was read
// from.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "messages/rational.hpp"

namespace labansim::frontends {

/// The suite's nine directions (`Forward` ... `Place`).
enum class SuiteDirection : std::uint8_t {
  forward,
  right_forward,
  right,
  right_backward,
  backward,
  left_backward,
  left,
  left_forward,
  place
};
/// The suite's three levels.
enum class SuiteLevel : std::uint8_t { high, normal, low };

/// One `[direction, level]` of a keyframe, with the offset of its array in the text.
struct SuiteSign {
  SuiteDirection direction = SuiteDirection::place;
  SuiteLevel level = SuiteLevel::low;
  std::size_t offset = 0;
};

/// The limbs of a keyframe, in this order.
enum class SuiteLimb : std::uint8_t { head, right_elbow, right_wrist, left_elbow, left_wrist };
inline constexpr std::size_t kSuiteLimbs = 5;

/// One keyframe (`"PositionN": {...}`).
struct Keyframe {
  /// The member's key (`Position3`) and the offset of its object.
  std::string key;
  std::size_t offset = 0;
  /// When the pose is reached, milliseconds from the start, after the repairs the reader makes
  /// (docs/frontends.md "Times"); strictly increasing over the gesture.
  messages::Rational time{0};
  std::array<SuiteSign, kSuiteLimbs> signs{};
  /// The turn of the base from the start, degrees clockwise seen from above; nullopt: as the
  /// keyframe before (none given).
  std::optional<messages::Rational> rotation;
  std::size_t rotation_offset = 0;
};

struct Gesture {
  /// The gesture's name (the top-level key).
  std::string name;
  std::vector<Keyframe> keyframes;
};

/// The suite's angles of a sign (its README): theta from the vertical, phi from forward toward
/// the left, degrees. Place high 5 and place low 175 (tilted toward forward); place normal,
/// which the suite logs as unknown, is 180 as in its code.
struct SuiteAngles {
  double theta = 0;
  double phi = 0;
};
SuiteAngles suite_angles(const SuiteSign& sign);

}  // namespace labansim::frontends

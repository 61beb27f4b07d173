#pragma once
// A gesture compiled into the programs of one figure (docs/frontends.md "Gestures"): per arm a
// direction sign of the upper arm (the elbow's processor, proximal the shoulder) with the
// shoulder's twist beside it, and of the forearm (the wrist's processor, proximal the elbow);
// the face turned by the neck and the head; the base's turn as a whole-body revolution. Each
// keyframe is reached at its start time (milliseconds are the time unit).
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "frontends/gesture.hpp"
#include "frontends/gesture_geometry.hpp"
#include "messages/program.hpp"
#include "support/diagnostic.hpp"

namespace labansim::frontends {

/// What a keyframe asks and what the body will do: the suite's vectors and the admissible
/// poses the program aims at.
struct KeyframePlan {
  messages::Rational time{0};
  /// The suite's unit vectors, in SuiteLimb order (the head's: the face).
  std::array<Vec3, kSuiteLimbs> goals{};
  /// [0] the right arm, [1] the left arm.
  std::array<ArmPose, 2> arms{};
  HeadPose head;
  /// The base's turn from the start (degrees clockwise), as given or kept from before.
  messages::Rational base{0};
};

/// The plan of every keyframe (the geometry the program is made of).
std::vector<KeyframePlan> plan_gesture(const Gesture& gesture, const GestureBody& body);

/// The program of `gesture`, with a warning for every keyframe whose pose the body's limits do
/// not admit (at the sign's line:col); `text` is the file's text, for the positions.
messages::Program compile_gesture(const Gesture& gesture, const std::vector<KeyframePlan>& plans,
                                  std::string_view file, std::string_view text,
                                  Diagnostics& warnings);

/// A figure name (a word of the score language) for any text: other characters become `_`.
std::string figure_name(std::string_view text);

}  // namespace labansim::frontends

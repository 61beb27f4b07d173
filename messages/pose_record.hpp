#pragma once
// §2.3 step 6: "final positions for the graphic processor". The monitor's record of one figure
// at one output time, the one form in which poses leave the network: the exporters write it,
// the tests read it. Plain data.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "body/collision.hpp"
#include "body/geometry.hpp"
#include "body/skeleton.hpp"
#include "messages/rational.hpp"
#include "messages/support.hpp"

namespace labansim::body {
class BodyDataBase;
}

namespace labansim::messages {

/// One figure at one output time, as step 6 leaves it.
struct PoseRecord {
  /// Simulation time in time units, exact.
  Rational time{0};
  /// Room positions in metres, index = body::JointName (the 24 body joints, then
  /// center_of_gravity).
  std::array<body::Vec3, body::kJointCount> joints{};
  /// World rotation of each body segment's cross at its distal end, twist included, index =
  /// body::SegmentName, as body::BodyDataBase::cross() gives it.
  std::array<body::Mat3, body::kBodySegmentCount> crosses{};
  /// Pairs of non-adjacent segments that overlap (body::find_collisions), in its order.
  std::vector<body::Collision> collisions;
  /// §5.2 the contacts in force ("place - place"), in the contact processing's order.
  std::vector<std::string> contacts;
  /// What the figure stands on: the progression processor's supports (the support ledger's
  /// `joint:part` names), then the joints of the score's support contacts.
  std::vector<std::string> supports;
  /// §6.2 the support ledger's support points.
  std::vector<SupportPoint> support_points;
  /// §5.2 the weight register: the newtons each support contact in force bears ("a - b", the
  /// names of `contacts`), each pair once; the supports bearing none are left out.
  std::vector<std::pair<std::string, double>> weights;
};

/// The positions and crosses of `db` at `time`; every other member empty (no collisions
/// checked: the monitor adds them at step 6).
PoseRecord pose_of(const body::BodyDataBase& db, const Rational& time);

}  // namespace labansim::messages

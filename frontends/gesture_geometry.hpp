#pragma once
// What a gesture keyframe asks of the standard body, computed with the body data base's own
// conventions (docs/body.md "Twist", "Stop functions"): for an arm, the upper arm's direction,
// its twist about its own axis (the shoulder's twist) that brings the elbow's hinge plane to
// the forearm's direction, and the forearm's direction; for the head, the neck's and the
// head's directions and twists that turn the face to the suite's head vector. Where the body's
// limits do not admit the pose, the nearest admissible one and the limits met
// (docs/frontends.md "Gestures").
#include <array>
#include <string>
#include <vector>

#include "body/data_base.hpp"
#include "frontends/gesture.hpp"

namespace labansim::frontends {

using body::Mat3;
using body::Vec3;

/// The suite's unit vector of `angles` in the figure's cross (X forward, Y left, Z up).
Vec3 suite_vector(const SuiteAngles& angles);

/// One arm's pose for a keyframe, in the figure's stance cross.
struct ArmPose {
  /// The upper arm's direction (shoulder -> elbow), admissible.
  Vec3 upper{0, 0, -1};
  /// The upper arm's twist (radians, the body's `twist.current`), within its limits.
  double twist = 0;
  /// The forearm's direction (elbow -> wrist), admissible.
  Vec3 forearm{0, 0, -1};
  /// The elbow's flexion (radians from the straight arm toward the hinge's flexion direction,
  /// which is the upper arm's front): the forearm's direction in the upper arm's own cross.
  double flexion = 0;
  /// The limits that made the pose differ from the one asked (empty: exactly the goal).
  std::vector<std::string> limits;
};

/// The head's pose for a keyframe: the neck (center shoulder -> neck) and the head (neck ->
/// top of the head), their twists, and the face's direction they give.
struct HeadPose {
  Vec3 neck{0, 0, 1};
  double neck_twist = 0;
  Vec3 head{0, 0, 1};
  /// The head's direction in the neck's own cross (X its front, Z along it toward the head).
  Vec3 head_in_neck{0, 0, 1};
  double head_twist = 0;
  Vec3 face{1, 0, 0};
  std::vector<std::string> limits;
};

/// The standard body's frames and limits that the gesture compiler needs, read once.
class GestureBody {
 public:
  /// The standard body of docs/body.md (the conventions do not depend on its size).
  static const GestureBody& standard();
  explicit GestureBody(const body::BodyDataBase& db);

  /// The pose for an arm (`left`: the left arm) whose upper arm should point along `upper` and
  /// forearm along `forearm`. `previous_twist` is kept where the twist is free (a straight arm).
  ArmPose arm(bool left, const Vec3& upper, const Vec3& forearm, double previous_twist) const;
  /// The pose for the head whose face should look along `face`.
  HeadPose head(const Vec3& face) const;
  /// The pose for a suite's head sign (one of 27, computed when the body is made).
  const HeadPose& head(const SuiteSign& sign) const;

  /// The upper arm's frame for a direction (admissible, stance cross) and twist.
  Mat3 upper_arm_frame(bool left, const Vec3& upper, double twist) const;

 private:
  /// The neck's and head's frames for six relations brought within the limits, and the
  /// limits that brought them (named when `name_limits`).
  struct HeadFrames {
    Mat3 neck{1.0}, head{1.0};
    Vec3 neck_dir{0, 0, 1}, head_dir{0, 0, 1};
    double neck_twist = 0, head_twist = 0;
    std::vector<std::string> limits;
  };
  HeadFrames head_frames(const std::array<double, 6>& q, bool name_limits) const;

  struct Arm {
    body::Segment upper;
    Mat3 reference{1.0};
    body::StopFunction forearm_stop;
  };
  body::BodyDataBase db_;
  Arm arms_[2];  // [0] right, [1] left
  body::Segment cervical_, skull_;
  Mat3 thorax_{1.0}, cervical_rest_{1.0}, skull_rest_{1.0};
  /// head(sign) by direction * 3 + level.
  std::vector<HeadPose> heads_;
};

}  // namespace labansim::frontends

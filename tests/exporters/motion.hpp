#pragma once
// A non-trivial motion for the exporter tests, built with the body primitives (no simulator):
// the right arm swings forward through the horizontal (an Euler-angle singularity of the BVH
// channel order) while the forearm twists, the left elbow and knee bend, the thigh, neck and
// head twist, the thorax leans, the whole body translates and, standing on the right foot, the
// pelvis turns about the right hip (the root rotates).
#include <string>
#include <vector>

#include "body/primitives.hpp"
#include "exporters/records.hpp"

namespace labansim::exporters::testing {

inline constexpr double kRate = 25.0;

/// The standard position, the BVH's rest pose.
inline messages::PoseRecord rest_pose() {
  return messages::pose_of(body::BodyDataBase::standard(), messages::Rational(0));
}

/// One figure's records and the frames that show them (views into `poses`: a Motion is moved,
/// never copied).
struct Motion {
  std::string name;
  std::vector<messages::PoseRecord> poses;
  std::vector<Frame> frames;

  Motion() = default;
  Motion(Motion&&) = default;
  Motion(const Motion&) = delete;
  /// Makes `frames` from `poses` (a time unit is a second).
  void frame() {
    frames.clear();
    for (const auto& p : poses)
      frames.push_back({p.time, messages::to_double(p.time), {{name, &p}}});
  }
};

/// Record k at time k/25 (k = 0 is the standard position). Every primitive is checked for a
/// malformed request; limits may stop some of them, which only makes the motion less regular.
inline Motion sample_motion(int count = 13, const std::string& figure = "dancer") {
  using body::JointName;
  using body::kDegree;
  using body::Vec3;
  auto db = body::BodyDataBase::standard();
  Motion m;
  m.name = figure;
  std::vector<std::string> refused;
  auto check = [&](const body::PrimitiveResult& r, const char* what) {
    if (r.refused) refused.push_back(std::string(what) + ": " + *r.refused);
  };
  for (int k = 0; k < count; ++k) {
    if (k > 0) {
      check(body::rotate(db, JointName::right_wrist, Vec3(0, -1, 0), 12 * kDegree,
                         JointName::right_shoulder),
            "arm forward");
      check(body::twist(db, JointName::right_wrist, -9 * kDegree, JointName::right_shoulder),
            "forearm twist");
      check(body::bend(db, JointName::left_elbow, JointName::left_wrist, 0.06 * k), "elbow bend");
      check(body::bend(db, JointName::left_knee, JointName::left_ankle, 0.05 * k), "knee bend");
      check(body::twist(db, JointName::left_knee, 3 * kDegree, JointName::left_hip), "thigh twist");
      check(body::twist(db, JointName::neck, 4 * kDegree, JointName::center_shoulder),
            "neck twist");
      check(body::twist(db, JointName::head, -3 * kDegree, JointName::neck), "head twist");
      check(body::rotate(db, JointName::center_shoulder, Vec3(1, 0, 0), 1.5 * kDegree,
                         JointName::lower_rim_of_rib_cage),
            "thorax lean");
      check(body::move(db, JointName::center_of_gravity,
                       db.position(JointName::center_of_gravity) + Vec3(0.02, 0.01, 0),
                       JointName::center_of_gravity),
            "translate");
      if (k >= count / 2) {
        db.reroot(JointName::right_ankle);
        check(body::rotate(db, JointName::center_hip, Vec3(0, 0, 1), 4 * kDegree,
                           JointName::right_hip),
              "pelvis turn");
        db.reroot(JointName::center_hip);
      }
    }
    m.poses.push_back(messages::pose_of(db, messages::Rational(k, static_cast<int>(kRate))));
    m.poses.back().supports = {"right_end_of_foot"};
  }
  EXPECT_TRUE(refused.empty()) << refused.front();
  m.frame();
  return m;
}

}  // namespace labansim::exporters::testing

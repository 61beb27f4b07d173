#include "messages/pose_record.hpp"

#include "body/data_base.hpp"

namespace labansim::messages {

PoseRecord pose_of(const body::BodyDataBase& db, const Rational& time) {
  PoseRecord p;
  p.time = time;
  for (int i = 0; i < body::kJointCount; ++i)
    p.joints[static_cast<std::size_t>(i)] = db.position(body::joint_at(i));
  for (int i = 0; i < body::kBodySegmentCount; ++i)
    p.crosses[static_cast<std::size_t>(i)] = db.cross(body::segment_at(i));
  return p;
}

}  // namespace labansim::messages

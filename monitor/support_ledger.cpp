#include "monitor/support_ledger.hpp"

#include <algorithm>

namespace labansim::monitor {
namespace {

// A sphere touches the floor when its lowest point is within this of z = 0 (1 mm, as the
// progression processor's kFloorTolerance).
constexpr double kTouch = 1e-3;

// Calls touch(centre, k, count) for every surface sphere k (of count) of the joint's distal
// segments that touches the floor, segment by segment in surface order. The centres are the
// data base's, computed once per pose for every caller.
template <class Touch>
void for_each_touching(const body::BodyDataBase& db, body::JointName joint, Touch&& touch) {
  for (body::SegmentName s : db.rooting().distal_segments(joint)) {
    const auto& spheres = db.segment(s).surface;
    const auto centres = db.sphere_centres(s);
    for (std::size_t k = 0; k < spheres.size(); ++k) {
      if (centres[k].z - spheres[k].radius > kTouch) continue;
      touch(centres[k], k, spheres.size());
    }
  }
}

// At most one point per sphere of the distal segments of the joints in contact.
template <class Map>
std::size_t sphere_bound(const body::BodyDataBase& db, const Map& in_contact) {
  std::size_t n = 0;
  for (const auto& [joint, part] : in_contact) {
    for (body::SegmentName s : db.rooting().distal_segments(joint))
      n += db.segment(s).surface.size();
  }
  return n;
}

}  // namespace

void SupportLedger::assimilate(const std::vector<messages::GeneratedContact>& contacts) {
  for (const auto& c : contacts) pending_.push_back(c);
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const auto& a, const auto& b) { return a.at < b.at; });
}

std::vector<messages::GeneratedContact> SupportLedger::update(const messages::Rational& time) {
  std::vector<messages::GeneratedContact> applied;
  while (!pending_.empty() && pending_.front().at <= time) {
    const auto c = pending_.front();
    pending_.erase(pending_.begin());
    if (c.action == messages::GeneratedContact::Action::make)
      in_contact_[c.joint] = c.part;
    else
      in_contact_.erase(c.joint);
    applied.push_back(c);
  }
  return applied;
}

std::vector<messages::SupportPoint> SupportLedger::supports(const body::BodyDataBase& db) const {
  std::vector<messages::SupportPoint> out;
  out.reserve(sphere_bound(db, in_contact_));  // one allocation, not one per doubling
  for (const auto& [joint, part] : in_contact_) {
    for_each_touching(db, joint, [&out, j = joint](const body::Vec3& c, std::size_t, std::size_t) {
      out.push_back({j, {c.x, c.y, 0.0}});
    });
  }
  return out;
}

std::vector<body::JointName> SupportLedger::supporting_joints(const body::BodyDataBase& db) const {
  // The joints of supports() once each: in_contact_ is in joint order, as supports() is.
  std::vector<body::JointName> out;
  out.reserve(in_contact_.size());
  for (const auto& [joint, part] : in_contact_) {
    bool any = false;
    for_each_touching(db, joint,
                      [&any](const body::Vec3&, std::size_t, std::size_t) { any = true; });
    if (any) out.push_back(joint);
  }
  return out;
}

std::vector<std::string> SupportLedger::names(const body::BodyDataBase& db) const {
  std::vector<std::string> out;
  out.reserve(in_contact_.size());
  for (const auto& [joint, part] : in_contact_) {
    bool any = false, rear = false, front = false;
    for_each_touching(db, joint, [&](const body::Vec3&, std::size_t k, std::size_t count) {
      any = true;
      rear |= k == 0;
      front |= k + 1 == count;
    });
    if (!any) continue;
    const char* where = rear && front ? "sole" : rear ? "heel" : front ? "toe" : "sole";
    if (joint == body::JointName::left_knee || joint == body::JointName::right_knee)
      where = "knee";  // a kneel (progression/kneel.cpp): the knee sphere on the floor
    out.push_back(std::string(body::name(joint)) + ":" + where);
  }
  return out;
}

}  // namespace labansim::monitor

#include "monitor/support_ledger.hpp"

#include <algorithm>

namespace labansim::monitor {
namespace {

// A sphere touches the floor when its lowest point is within this of z = 0 (1 mm, as the
// progression processor's kFloorTolerance).
constexpr double kTouch = 1e-3;

struct Touching {
  std::vector<body::Vec3> points;
  bool rear = false, front = false;
};

Touching touching(const body::BodyDataBase& db, body::JointName joint) {
  Touching t;
  for (body::SegmentName s : db.rooting().distal_segments(joint)) {
    const auto& spheres = db.segment(s).surface;
    for (std::size_t k = 0; k < spheres.size(); ++k) {
      const body::Vec3 c = db.sphere_centre(s, k);
      if (c.z - spheres[k].radius > kTouch) continue;
      t.points.push_back({c.x, c.y, 0.0});
      if (k == 0) t.rear = true;
      if (k + 1 == spheres.size()) t.front = true;
    }
  }
  return t;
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
  for (const auto& [joint, part] : in_contact_) {
    for (const auto& p : touching(db, joint).points) out.push_back({joint, p});
  }
  return out;
}

std::vector<body::JointName> SupportLedger::supporting_joints(const body::BodyDataBase& db) const {
  std::vector<body::JointName> out;
  for (const auto& s : supports(db)) {
    if (std::find(out.begin(), out.end(), s.joint) == out.end()) out.push_back(s.joint);
  }
  return out;
}

std::vector<std::string> SupportLedger::names(const body::BodyDataBase& db) const {
  std::vector<std::string> out;
  for (const auto& [joint, part] : in_contact_) {
    const Touching t = touching(db, joint);
    if (t.points.empty()) continue;
    const char* where = t.rear && t.front ? "sole" : t.rear ? "heel" : t.front ? "toe" : "sole";
    out.push_back(std::string(body::name(joint)) + ":" + where);
  }
  return out;
}

}  // namespace labansim::monitor

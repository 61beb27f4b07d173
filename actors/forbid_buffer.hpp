#pragma once
// A BodyPort that passes every call on to another one but holds forbidden registers back until
// they matter (docs/architecture.md, "Forbidden registers"). §3.2's forbidden register only
// constrains the primitives, so a forbid() is noted and sent just before the next primitive,
// or by flush(); a register set back to what was last sent is not sent at all. The
// progression processor frees the supporting feet before its own movements and holds them
// again after (support_movements.cpp): in a cycle where it moves nothing, nothing is sent.
#include <map>
#include <vector>

#include "actors/body_port.hpp"

namespace labansim::actors {

/// What was last sent for each joint (kept by the port's owner from one message to the next);
/// a joint not in it is unknown (the data base may hold anything there, e.g. the floor's
/// "cannot move downward" of §3.2) and is always sent.
using ForbiddenSent = std::map<body::JointName, std::vector<body::Vec3>>;

class ForbidBuffer final : public BodyPort {
 public:
  ForbidBuffer(BodyPort& inner, ForbiddenSent& sent) : inner_(inner), sent_(sent) {}
  ForbidBuffer(const ForbidBuffer&) = delete;
  ForbidBuffer& operator=(const ForbidBuffer&) = delete;

  /// Sends the registers wanted now that differ from those last sent, in joint order.
  void flush() {
    for (auto& [joint, directions] : wanted_) {
      const auto known = sent_.find(joint);
      if (known != sent_.end() && known->second == directions) continue;
      sent_[joint] = directions;
      inner_.forbid(joint, std::move(directions));
    }
    wanted_.clear();
  }

  void forbid(body::JointName joint, std::vector<body::Vec3> directions) override {
    wanted_[joint] = std::move(directions);
  }

  body::PrimitiveResult move(body::JointName joint, const body::Vec3& target,
                             body::JointName fixed_end) override {
    flush();
    return inner_.move(joint, target, fixed_end);
  }
  body::PrimitiveResult rotate(body::JointName joint, const body::Vec3& axis, double angle,
                               body::JointName fixed_end) override {
    flush();
    return inner_.rotate(joint, axis, angle, fixed_end);
  }
  body::PrimitiveResult twist(body::JointName joint, double amount,
                              body::JointName fixed_end) override {
    flush();
    return inner_.twist(joint, amount, fixed_end);
  }
  body::PrimitiveResult bend(body::JointName joint, body::JointName distal_joint, double fraction,
                             std::optional<body::Vec3> toward) override {
    flush();
    return inner_.bend(joint, distal_joint, fraction, toward);
  }

  std::shared_ptr<const body::BodyDataBase> snapshot() override {
    flush();  // the copy holds the registers asked for
    return inner_.snapshot();
  }
  std::vector<body::PrimitiveResult> apply(std::vector<messages::Mutation> steps) override {
    flush();
    return inner_.apply(std::move(steps));
  }

  body::Vec3 position(body::JointName j) override { return inner_.position(j); }
  body::Mat3 cross(body::SegmentName s) override { return inner_.cross(s); }
  std::optional<body::Frame> resolve(const body::Reference& r) override {
    return inner_.resolve(r);
  }
  const body::Segment& segment(body::SegmentName s) override { return inner_.segment(s); }
  const body::Rooting& rooting() override { return inner_.rooting(); }
  body::BodyDataBase::Relation relation(body::SegmentName s) override { return inner_.relation(s); }
  std::pair<std::optional<body::Frame>, body::Vec3> resolve_with_position(
      const body::Reference& r, body::JointName j) override {
    return inner_.resolve_with_position(r, j);
  }
  void expect(const body::Reference* cross, body::JointName joint,
              const messages::StepAnswer* answer) override {
    inner_.expect(cross, joint, answer);
  }
  body::Vec3 point_on(body::SegmentName s, const body::Vec3& local) override {
    return inner_.point_on(s, local);
  }
  messages::ContactPoint contact_point(const messages::ContactQuery& q) override {
    return inner_.contact_point(q);
  }

 private:
  BodyPort& inner_;
  ForbiddenSent& sent_;
  std::map<body::JointName, std::vector<body::Vec3>> wanted_;
};

}  // namespace labansim::actors

#pragma once
// The BodyPort of a joint processor in the network: every call is a typed message to the
// monitor through the router, and the fiber waits for the reply in its own mailbox (the
// monitor sends a processor nothing else while it waits).
#include "actors/body_port.hpp"
#include "actors/router.hpp"

namespace labansim::actors {

class MessageBodyPort final : public BodyPort {
 public:
  MessageBodyPort(Router& router, messages::ActorId self, messages::ActorId monitor)
      : router_(router), self_(self), monitor_(monitor) {}

  /// The conversation this port speaks in (copied from the monitor's last message).
  void set_context(const Envelope& from_monitor) { context_ = from_monitor; }

  body::Vec3 position(body::JointName j) override;
  body::Mat3 cross(body::SegmentName s) override;
  std::optional<body::Frame> resolve(const body::Reference& r) override;
  const body::Segment& segment(body::SegmentName s) override;
  const body::Rooting& rooting() override;
  body::BodyDataBase::Relation relation(body::SegmentName s) override;
  body::Vec3 point_on(body::SegmentName s, const body::Vec3& local) override;
  body::PrimitiveResult move(body::JointName joint, const body::Vec3& target,
                             body::JointName fixed_end) override;
  body::PrimitiveResult rotate(body::JointName joint, const body::Vec3& axis, double angle,
                               body::JointName fixed_end) override;
  body::PrimitiveResult twist(body::JointName joint, double amount,
                              body::JointName fixed_end) override;
  body::PrimitiveResult bend(body::JointName joint, body::JointName distal_joint, double fraction,
                             std::optional<body::Vec3> toward) override;
  void forbid(body::JointName joint, std::vector<body::Vec3> directions) override;

 private:
  messages::NetworkMessage ask(messages::NetworkMessage m);
  messages::QueryReply query(messages::Query q);
  body::PrimitiveResult mutate(messages::Mutation m);

  Router& router_;
  messages::ActorId self_;
  messages::ActorId monitor_;
  Envelope context_;
  // Segment data and rooting handed out by reference live here until the next call.
  std::vector<std::unique_ptr<body::Segment>> segments_;
  std::unique_ptr<body::Rooting> rooting_;
};

}  // namespace labansim::actors

#pragma once
// The BodyPort of a joint processor in the network: every call is a typed message to the
// monitor through the router, and the fiber waits for the reply in its own mailbox (the
// monitor sends a processor nothing else while it waits).
//
// The rooting is the one thing kept between calls, exactly: every reply carries the current
// root, and within one conversation the monitor does nothing but this processor's queries and
// primitives (none of which reroots), so the root of the last reply is the root now. A new
// conversation (set_context) forgets it; the first rooting() of a conversation that has had no
// reply yet asks.
#include "actors/body_port.hpp"
#include "actors/router.hpp"

namespace labansim::actors {

class MessageBodyPort final : public BodyPort {
 public:
  MessageBodyPort(Router& router, messages::ActorId self, messages::ActorId monitor)
      : router_(router), self_(self), monitor_(monitor) {}

  /// The conversation this port speaks in (that of the monitor's last message).
  void set_context(const Envelope& from_monitor) {
    context_ = from_monitor.conversation;
    root_known_ = false;
    expected_ = nullptr;
  }
  void expect(const body::Reference* cross, body::JointName joint,
              const messages::StepAnswer* answer) override {
    expected_ = answer != nullptr ? cross : nullptr;
    expected_joint_ = joint;
    if (answer != nullptr) answer_ = *answer;
  }

  body::Vec3 position(body::JointName j) override;
  body::Mat3 cross(body::SegmentName s) override;
  std::optional<body::Frame> resolve(const body::Reference& r) override;
  const body::Segment& segment(body::SegmentName s) override;
  const body::Rooting& rooting() override;
  body::BodyDataBase::Relation relation(body::SegmentName s) override;
  std::pair<std::optional<body::Frame>, body::Vec3> resolve_with_position(
      const body::Reference& r, body::JointName j) override;
  body::Vec3 point_on(body::SegmentName s, const body::Vec3& local) override;
  body::PrimitiveResult move(body::JointName joint, const body::Vec3& target,
                             body::JointName fixed_end) override;
  body::PrimitiveResult rotate(body::JointName joint, const body::Vec3& axis, double angle,
                               body::JointName fixed_end) override;
  body::PrimitiveResult twist(body::JointName joint, double amount,
                              body::JointName fixed_end) override;
  body::PrimitiveResult bend(body::JointName joint, body::JointName distal_joint, double fraction,
                             std::optional<body::Vec3> toward) override;
  messages::ContactPoint contact_point(const messages::ContactQuery& q) override;
  void forbid(body::JointName joint, std::vector<body::Vec3> directions) override;
  std::shared_ptr<const body::BodyDataBase> snapshot() override;
  std::vector<body::PrimitiveResult> apply(std::vector<messages::Mutation> steps) override;

 private:
  /// Sends `m` and waits for the reply (valid until the next call).
  template <typename M>
  messages::NetworkMessage& ask(M&& m) {
    expected_ = nullptr;  // another call came first: the monitor's answer is not for it
    reply_.reset();       // the last reply's envelope back to the pool, to carry this one
    router_.send(self_, monitor_, context_, std::forward<M>(m));
    reply_ = router_.take(self_, monitor_);
    return reply_->message;
  }
  messages::QueryReply query(messages::Query q);
  void note_root(body::JointName root);
  body::PrimitiveResult mutate(messages::Mutation m);

  Router& router_;
  messages::ActorId self_;
  messages::ActorId monitor_;
  Conversation context_;
  Letter reply_;  // the last reply, until the next call
  // Segment data and rooting handed out by reference live here until the next call.
  std::vector<std::shared_ptr<const body::Segment>> segments_;
  std::unique_ptr<body::Rooting> rooting_;
  bool root_known_ = false;  // rooting_ is the root of this conversation's last reply
  // The answer the monitor sent with its Execute (expect), until the next call.
  const body::Reference* expected_ = nullptr;
  body::JointName expected_joint_ = body::JointName::center_hip;
  messages::StepAnswer answer_;
};

}  // namespace labansim::actors

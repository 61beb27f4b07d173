#include "actors/message_body_port.hpp"

namespace labansim::actors {

void MessageBodyPort::note_root(body::JointName root) {
  if (!rooting_ || rooting_->root() != root) rooting_ = std::make_unique<body::Rooting>(root);
  root_known_ = true;
}

messages::QueryReply MessageBodyPort::query(messages::Query q) {
  auto& reply = std::get<messages::QueryReply>(ask(std::move(q)));
  note_root(reply.root);
  return std::move(reply);
}

body::PrimitiveResult MessageBodyPort::mutate(messages::Mutation m) {
  auto& reply = std::get<messages::MutationReply>(ask(std::move(m)));
  note_root(reply.root);
  return std::move(reply.result);
}

body::Vec3 MessageBodyPort::position(body::JointName j) {
  messages::Query q;
  q.kind = messages::Query::Kind::position;
  q.joint = j;
  return query(q).vector;
}

body::Mat3 MessageBodyPort::cross(body::SegmentName s) {
  messages::Query q;
  q.kind = messages::Query::Kind::cross;
  q.segment = s;
  return query(q).matrix;
}

std::optional<body::Frame> MessageBodyPort::resolve(const body::Reference& r) {
  messages::Query q;
  q.kind = messages::Query::Kind::resolve;
  q.reference = r;
  return query(q).frame;
}

const body::Segment& MessageBodyPort::segment(body::SegmentName s) {
  messages::Query q;
  q.kind = messages::Query::Kind::segment;
  q.segment = s;
  auto reply = query(q);
  if (segments_.size() > 64) segments_.erase(segments_.begin(), segments_.begin() + 32);
  segments_.push_back(std::move(reply.segment));
  return *segments_.back();
}

const body::Rooting& MessageBodyPort::rooting() {
  if (!root_known_) {
    messages::Query q;
    q.kind = messages::Query::Kind::rooting;
    query(q);  // notes the root
  }
  return *rooting_;
}

std::pair<std::optional<body::Frame>, body::Vec3> MessageBodyPort::resolve_with_position(
    const body::Reference& r, body::JointName j) {
  if (expected_ == &r && expected_joint_ == j) {
    // Computed by the monitor when it sent the Execute, which is when it would answer this.
    expected_ = nullptr;
    note_root(answer_.root);
    std::optional<body::Frame> frame;
    if (answer_.resolved) frame = body::Frame{answer_.origin, answer_.axes};
    return {std::move(frame), answer_.position};
  }
  messages::Query q;
  q.kind = messages::Query::Kind::resolve_with_position;
  q.reference = r;
  q.joint = j;
  auto reply = query(std::move(q));
  return {std::move(reply.frame), reply.vector};
}

body::BodyDataBase::Relation MessageBodyPort::relation(body::SegmentName s) {
  messages::Query q;
  q.kind = messages::Query::Kind::relation;
  q.segment = s;
  const auto reply = query(q);
  return {reply.vector, reply.twist};
}

body::Vec3 MessageBodyPort::point_on(body::SegmentName s, const body::Vec3& local) {
  messages::Query q;
  q.kind = messages::Query::Kind::point;
  q.segment = s;
  q.local = local;
  return query(q).vector;
}

body::PrimitiveResult MessageBodyPort::move(body::JointName joint, const body::Vec3& target,
                                            body::JointName fixed_end) {
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::move;
  m.joint = joint;
  m.other = fixed_end;
  m.vector = target;
  return mutate(m);
}

body::PrimitiveResult MessageBodyPort::rotate(body::JointName joint, const body::Vec3& axis,
                                              double angle, body::JointName fixed_end) {
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::rotate;
  m.joint = joint;
  m.other = fixed_end;
  m.vector = axis;
  m.amount = angle;
  return mutate(m);
}

body::PrimitiveResult MessageBodyPort::twist(body::JointName joint, double amount,
                                             body::JointName fixed_end) {
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::twist;
  m.joint = joint;
  m.other = fixed_end;
  m.amount = amount;
  return mutate(m);
}

body::PrimitiveResult MessageBodyPort::bend(body::JointName joint, body::JointName distal_joint,
                                            double fraction, std::optional<body::Vec3> toward) {
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::bend;
  m.joint = joint;
  m.other = distal_joint;
  m.amount = fraction;
  m.toward = toward;
  return mutate(m);
}

messages::ContactPoint MessageBodyPort::contact_point(const messages::ContactQuery& q) {
  return std::get<messages::ContactPoint>(ask(q));
}

void MessageBodyPort::forbid(body::JointName joint, std::vector<body::Vec3> directions) {
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::forbid;
  m.joint = joint;
  m.directions = std::move(directions);
  mutate(m);
}

std::shared_ptr<const body::BodyDataBase> MessageBodyPort::snapshot() {
  messages::Query q;
  q.kind = messages::Query::Kind::snapshot;
  return query(q).snapshot;
}

std::vector<body::PrimitiveResult> MessageBodyPort::apply(std::vector<messages::Mutation> steps) {
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::sequence;
  m.steps = std::move(steps);
  auto& reply = std::get<messages::MutationReply>(ask(std::move(m)));
  note_root(reply.root);
  return std::move(reply.results);
}

}  // namespace labansim::actors

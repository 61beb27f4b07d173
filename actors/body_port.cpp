#include "actors/body_port.hpp"

#include <algorithm>

namespace labansim::actors {

namespace {

body::PrimitiveResult primitive(body::BodyDataBase& db, const messages::Mutation& m) {
  using M = messages::Mutation::Kind;
  switch (m.kind) {
    case M::move:
      return body::move(db, m.joint, m.vector, m.other);
    case M::rotate:
      return body::rotate(db, m.joint, m.vector, m.amount, m.other);
    case M::twist:
      return body::twist(db, m.joint, m.amount, m.other);
    case M::bend:
      return body::bend(db, m.joint, m.other, m.amount, m.toward);
    case M::forbid:
      db.set_forbidden(m.joint, m.directions);
      return {};
    case M::sequence:
      break;
  }
  body::PrimitiveResult refused;
  refused.completed = false;
  refused.refused = "a sequence within a sequence";
  return refused;
}

// The Mutation that would send a primitive (MessageBodyPort's fields).
messages::Mutation mutation(messages::Mutation::Kind kind, body::JointName joint,
                            body::JointName other, const body::Vec3& vector, double amount) {
  messages::Mutation m;
  m.kind = kind;
  m.joint = joint;
  m.other = other;
  m.vector = vector;
  m.amount = amount;
  return m;
}

}  // namespace

void apply_mutation(body::BodyDataBase& db, const messages::Mutation& m,
                    messages::MutationReply& reply) {
  if (m.kind != messages::Mutation::Kind::sequence) {
    reply.result = primitive(db, m);
    return;
  }
  reply.results.reserve(m.steps.size());
  for (const messages::Mutation& step : m.steps) {
    body::PrimitiveResult r = primitive(db, step);
    body::PrimitiveResult& all = reply.result;
    all.completed = all.completed && r.completed;
    all.limits.insert(all.limits.end(), r.limits.begin(), r.limits.end());
    all.residual = std::max(all.residual, r.residual);
    if (r.refused && !all.refused) all.refused = r.refused;
    reply.results.push_back(std::move(r));
  }
}

body::PrimitiveResult DirectBodyPort::move(body::JointName joint, const body::Vec3& target,
                                           body::JointName fixed_end) {
  if (journal != nullptr)
    journal->push_back(mutation(messages::Mutation::Kind::move, joint, fixed_end, target, 0));
  return body::move(db_, joint, target, fixed_end);
}

body::PrimitiveResult DirectBodyPort::rotate(body::JointName joint, const body::Vec3& axis,
                                             double angle, body::JointName fixed_end) {
  if (journal != nullptr)
    journal->push_back(mutation(messages::Mutation::Kind::rotate, joint, fixed_end, axis, angle));
  return body::rotate(db_, joint, axis, angle, fixed_end);
}

body::PrimitiveResult DirectBodyPort::twist(body::JointName joint, double amount,
                                            body::JointName fixed_end) {
  if (journal != nullptr)
    journal->push_back(
        mutation(messages::Mutation::Kind::twist, joint, fixed_end, body::Vec3(0.0), amount));
  return body::twist(db_, joint, amount, fixed_end);
}

body::PrimitiveResult DirectBodyPort::bend(body::JointName joint, body::JointName distal_joint,
                                           double fraction, std::optional<body::Vec3> toward) {
  if (journal != nullptr) {
    journal->push_back(
        mutation(messages::Mutation::Kind::bend, joint, distal_joint, body::Vec3(0.0), fraction));
    journal->back().toward = toward;
  }
  return body::bend(db_, joint, distal_joint, fraction, toward);
}

void DirectBodyPort::forbid(body::JointName joint, std::vector<body::Vec3> directions) {
  if (journal != nullptr) {
    journal->push_back(
        mutation(messages::Mutation::Kind::forbid, joint, joint, body::Vec3(0.0), 0));
    journal->back().directions = directions;
  }
  db_.set_forbidden(joint, std::move(directions));
}

std::vector<body::PrimitiveResult> DirectBodyPort::apply(std::vector<messages::Mutation> steps) {
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::sequence;
  m.steps = std::move(steps);
  messages::MutationReply reply;
  apply_mutation(db_, m, reply);
  return std::move(reply.results);
}

}  // namespace labansim::actors

#pragma once
// What a joint processor may ask of the monitor (§2.1: "all information exchanged among
// processors is transferred through a common monitor"): queries of the body data base and the
// §3.3 primitives. In the network every call is a typed message to the monitor actor and a
// reply (actors/message_body_port); `DirectBodyPort` calls a data base directly, for tests,
// for the direct-call baseline of the benchmarks, and for searches that try primitives on a
// private copy of the data base (a snapshot) before they send the monitor what they keep.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "body/primitives.hpp"
#include "body/reference.hpp"
#include "messages/network.hpp"

namespace labansim::actors {

class BodyPort {
 public:
  virtual ~BodyPort() = default;

  /// Room position of a joint (center_of_gravity included), up to date.
  virtual body::Vec3 position(body::JointName j) = 0;
  /// World rotation of a segment's cross at its distal end (room, whole_body included).
  virtual body::Mat3 cross(body::SegmentName s) = 0;
  /// Resolves a reference; nullopt when its axes are degenerate.
  virtual std::optional<body::Frame> resolve(const body::Reference& r) = 0;
  /// Fixed data of a segment (length, limits, surface) and its derived twist and orientation.
  virtual const body::Segment& segment(body::SegmentName s) = 0;
  /// The current root of the body tree.
  virtual const body::Rooting& rooting() = 0;
  /// The relation of a segment to its reference (direction, twist).
  virtual body::BodyDataBase::Relation relation(body::SegmentName s) = 0;
  /// `resolve(r)` and `position(j)` together: the queries of one §4.2 step of a direction
  /// sign, batched (one exchange in the network). Queries change nothing, so the pair is what
  /// the two calls would give.
  virtual std::pair<std::optional<body::Frame>, body::Vec3> resolve_with_position(
      const body::Reference& r, body::JointName j) {
    auto frame = resolve(r);
    return {std::move(frame), position(j)};
  }
  /// The monitor has answered resolve_with_position(*cross, joint) already (with its
  /// Execute, messages::StepAnswer): if the next call is that one, with that very reference
  /// object, it returns `answer` instead of asking; any other call first forgets it. nullptr:
  /// forget it. A port that calls the data base directly has nothing to save and ignores it.
  virtual void expect(const body::Reference* cross, body::JointName joint,
                      const messages::StepAnswer* answer) {
    (void)cross, (void)joint, (void)answer;
  }
  /// Room position of a point given in a segment's cross (body::BodyDataBase::point_on).
  virtual body::Vec3 point_on(body::SegmentName s, const body::Vec3& local) = 0;

  virtual body::PrimitiveResult move(body::JointName joint, const body::Vec3& target,
                                     body::JointName fixed_end) = 0;
  virtual body::PrimitiveResult rotate(body::JointName joint, const body::Vec3& axis, double angle,
                                       body::JointName fixed_end) = 0;
  virtual body::PrimitiveResult twist(body::JointName joint, double amount,
                                      body::JointName fixed_end) = 0;
  virtual body::PrimitiveResult bend(body::JointName joint, body::JointName distal_joint,
                                     double fraction, std::optional<body::Vec3> toward) = 0;
  /// §5.2.2 step 1: the other virtual contact point of a contact block, from the monitor's
  /// contact processing.
  virtual messages::ContactPoint contact_point(const messages::ContactQuery& q) = 0;
  /// §3.2: sets a joint's forbidden register (unit room directions; empty: free).
  virtual void forbid(body::JointName joint, std::vector<body::Vec3> directions) = 0;
  /// A copy of the whole data base as it is now, which nobody changes: a search tries its
  /// primitives on copies of it (DirectBodyPort) and changes nothing here.
  virtual std::shared_ptr<const body::BodyDataBase> snapshot() = 0;
  /// The primitives `steps` (no sequence among them), applied here in order, each as its own
  /// call would apply it (every limit checked), in one exchange; their results, in order.
  virtual std::vector<body::PrimitiveResult> apply(std::vector<messages::Mutation> steps) = 0;
};

/// What `m` does to `db` (the monitor's part of a Mutation, §3.3): the primitive applied, or
/// the forbidden register set, or a sequence's steps applied in order; the reply's `result`
/// (for a sequence: every step's limits in order, the largest residual, the first refusal,
/// completed when all were) and `results` (a sequence's, one per step). The reply's root is
/// not set.
void apply_mutation(body::BodyDataBase& db, const messages::Mutation& m,
                    messages::MutationReply& reply);

/// A BodyPort that calls a data base directly. With a `journal`, every change it makes (the
/// primitives and forbid) is also appended to it as the Mutation that would send it.
class DirectBodyPort final : public BodyPort {
 public:
  explicit DirectBodyPort(body::BodyDataBase& db) : db_(db) {}

  body::Vec3 position(body::JointName j) override { return db_.position(j); }
  body::Mat3 cross(body::SegmentName s) override { return db_.cross(s); }
  std::optional<body::Frame> resolve(const body::Reference& r) override {
    return body::resolve(r, db_);
  }
  const body::Segment& segment(body::SegmentName s) override { return db_.segment(s); }
  const body::Rooting& rooting() override { return db_.rooting(); }
  body::BodyDataBase::Relation relation(body::SegmentName s) override {
    return db_.relation_of(db_.pose(), s);
  }
  body::Vec3 point_on(body::SegmentName s, const body::Vec3& local) override {
    return db_.point_on(s, local);
  }
  body::PrimitiveResult move(body::JointName joint, const body::Vec3& target,
                             body::JointName fixed_end) override;
  body::PrimitiveResult rotate(body::JointName joint, const body::Vec3& axis, double angle,
                               body::JointName fixed_end) override;
  body::PrimitiveResult twist(body::JointName joint, double amount,
                              body::JointName fixed_end) override;
  body::PrimitiveResult bend(body::JointName joint, body::JointName distal_joint, double fraction,
                             std::optional<body::Vec3> toward) override;
  void forbid(body::JointName joint, std::vector<body::Vec3> directions) override;
  std::shared_ptr<const body::BodyDataBase> snapshot() override {
    return std::make_shared<const body::BodyDataBase>(db_);
  }
  std::vector<body::PrimitiveResult> apply(std::vector<messages::Mutation> steps) override;

  /// No monitor here: the answer comes from `contacts` (a test sets it); without it the other
  /// point is taken to be the asking point itself (distance 0).
  messages::ContactPoint contact_point(const messages::ContactQuery& q) override {
    return contacts ? contacts(q) : messages::ContactPoint{q.from, true};
  }

  body::BodyDataBase& data_base() { return db_; }
  std::function<messages::ContactPoint(const messages::ContactQuery&)> contacts;
  /// Where the changes made are written down (nullptr: nowhere).
  std::vector<messages::Mutation>* journal = nullptr;

 private:
  body::BodyDataBase& db_;
};

}  // namespace labansim::actors

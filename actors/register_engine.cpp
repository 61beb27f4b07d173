#include "actors/register_engine.hpp"

#include <algorithm>

namespace labansim::actors {
namespace {

const Environment& env_of(const Registers& r) {
  return std::visit([](const auto& x) -> const Environment& { return x.env; }, r);
}

// An interpreted instruction: its registers (and any the processor generated for it) run
// together, in §4.3 order, every cycle of its duration; a generated register with a delay
// begins that long after the instruction (within the cycle that reaches it, for the part of the
// cycle after it).
class RegisterState final : public ExecutionState {
 public:
  // `scope_floor`: the joint toward the root from the processor's, for a pair whose
  // registers scope it at the processor's own joint (below).
  RegisterState(Interpretation in, ExecutionOptions options, body::JointName processor,
                body::JointName scope_floor)
      : notes_(std::move(in.notes)), options_(options) {
    for (std::size_t k = 0; k < in.registers.size(); ++k)
      registers_.push_back({std::move(in.registers[k]),
                            k < in.delays.size() ? in.delays[k] : messages::Rational(0)});
    // The pair's scope is the instruction's own register's (the first), not that of one it
    // generated (e.g. guidance's facing of the hand, scoped at the wrist itself).
    fixed_end_ = env_of(registers_.front().registers).fixed_end;
    augmented_scope_joint_ = env_of(registers_.front().registers).augmented_scope_joint;
    // §4.1.3 a facing's fixed end is "the joint processor itself": the §5.1 scope trees need
    // the segment into the joint, so such a pair is scoped at the joint's parent (as a refused
    // one is): one segment more than the facing turns (docs/priorities.md).
    if (augmented_scope_joint_ == processor) augmented_scope_joint_ = scope_floor;
    local_order_ = actors::local_order(registers_.front().registers);
    delayed_ = std::any_of(registers_.begin(), registers_.end(),
                           [](const Delayed& d) { return d.delay > messages::Rational(0); });
    std::stable_sort(registers_.begin(), registers_.end(), [](const Delayed& a, const Delayed& b) {
      return actors::local_order(a.registers) < actors::local_order(b.registers);
    });
  }

  body::JointName fixed_end() const override { return fixed_end_; }
  body::JointName augmented_scope_joint() const override { return augmented_scope_joint_; }
  int local_order() const override { return local_order_; }

  // The first register still running asks first; a direction register begins its step with
  // resolve_with_position (execution.cpp) unless it has bends to make before it. A delayed
  // register not begun at the cycle's start is passed over; should it begin within the cycle
  // and ask first, the answer is not used (the step asks itself), so a wrong guess costs only
  // the round trip.
  const body::Reference* step_query(body::JointName& joint) const override {
    for (const Delayed& dl : registers_) {
      if (delayed_ && elapsed_ < dl.delay) continue;
      const Registers& r = dl.registers;
      const auto remaining = std::visit([](const auto& x) { return x.duration_remaining; }, r);
      if (remaining <= messages::Rational(0)) continue;
      const auto* d = std::get_if<DirectionRegisters>(&r);
      if (d == nullptr) return nullptr;
      for (const Bend& b : d->modifiers.bends) {
        if (b.role != BendRole::intermediate && b.achieve) return nullptr;
      }
      joint = d->joint;
      return &d->env.cross;
    }
    return nullptr;
  }

  void step(const messages::Rational& interval, const messages::Rational&, BodyPort& port,
            std::vector<messages::InstructionEvent>& events) override {
    for (const auto& n : notes_) {
      events.push_back({messages::InstructionEvent::Kind::limit, 0, {}, {}, "note: " + n, {}, 0});
    }
    notes_.clear();
    // Without a delayed register every register has begun and runs the whole interval: the
    // time since the start is then read by nothing (it is kept only for delays, its exact sum
    // being costly: docs/performance.md "Seventh round").
    const messages::Rational end = delayed_ ? elapsed_ + interval : interval;
    for (Delayed& d : registers_) {
      if (delayed_ && !(d.delay < end)) continue;  // not begun by the end of this cycle
      Registers& r = d.registers;
      const auto remaining = std::visit([](const auto& x) { return x.duration_remaining; }, r);
      if (remaining <= messages::Rational(0)) continue;  // a generated register already done
      // end - max(elapsed_, delay): the interval itself once the register has begun (exact).
      const messages::Rational part = delayed_ && elapsed_ < d.delay ? end - d.delay : interval;
      const StepReport report = actors::step(r, std::min(part, remaining), port, options_);
      for (const auto& hit : report.limits) {
        events.push_back({messages::InstructionEvent::Kind::limit,
                          0,
                          {},
                          {},
                          describe(hit),
                          hit,
                          report.residual});
      }
      for (const auto& why : report.refusals) {
        events.push_back({messages::InstructionEvent::Kind::refused, 0, {}, {}, why, {}, 0});
      }
    }
    if (delayed_) elapsed_ = end;
  }

 private:
  struct Delayed {
    Registers registers;
    messages::Rational delay;
  };
  std::vector<Delayed> registers_;
  body::JointName fixed_end_;
  body::JointName augmented_scope_joint_;
  int local_order_ = 0;
  std::vector<std::string> notes_;
  ExecutionOptions options_;
  /// Some register begins after the instruction (a delay above zero).
  bool delayed_ = false;
  /// The time since the instruction began: kept only when `delayed_`.
  messages::Rational elapsed_{0};
};

// An instruction that cannot be executed: reported once, then it only takes its time.
class RefusedState final : public ExecutionState {
 public:
  // A pair the priorities accept (§5.1: the augmented scope joint is not the processor's own;
  // §4.3 order within 1..7): scoped at the joint's parent, last in the processor's order.
  RefusedState(body::JointName parent, std::string why) : parent_(parent), why_(std::move(why)) {}
  body::JointName fixed_end() const override { return parent_; }
  body::JointName augmented_scope_joint() const override { return parent_; }
  int local_order() const override { return 7; }
  void step(const messages::Rational&, const messages::Rational&, BodyPort&,
            std::vector<messages::InstructionEvent>& events) override {
    if (!why_.empty())
      events.push_back({messages::InstructionEvent::Kind::refused, 0, {}, {}, why_, {}, 0});
    why_.clear();
  }

 private:
  body::JointName parent_;
  std::string why_;
};

}  // namespace

std::unique_ptr<ExecutionState> RegisterEngine::interpret(const messages::Instruction& instruction,
                                                          body::JointName processor,
                                                          BodyPort& port) {
  if (std::holds_alternative<messages::NullInstruction>(instruction)) return nullptr;
  if (!cross_) cross_ = ProcessorCross{default_cross(processor), true};
  Interpretation in = actors::interpret(instruction, processor, *cross_, port, interpret_options_);
  // The root has no parent: any neighbour serves as the scope joint.
  const auto& rooting = port.rooting();
  const auto& below = rooting.distal_segments(processor);
  const body::JointName parent = rooting.parent(processor).value_or(
      below.empty() ? processor : rooting.distal_of(below.front()));
  if (in.refused) return std::make_unique<RefusedState>(parent, *in.refused);
  if (in.registers.empty()) return nullptr;
  return std::make_unique<RegisterState>(std::move(in), execution_options_, processor, parent);
}

}  // namespace labansim::actors

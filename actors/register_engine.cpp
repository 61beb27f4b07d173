#include "actors/register_engine.hpp"

namespace labansim::actors {
namespace {

const Environment& env_of(const Registers& r) {
  return std::visit([](const auto& x) -> const Environment& { return x.env; }, r);
}

// An interpreted instruction: its registers (and any the processor generated for it) run
// together, in §4.3 order, every cycle of its duration.
class RegisterState final : public ExecutionState {
 public:
  RegisterState(std::vector<Registers> registers, std::vector<std::string> notes,
                ExecutionOptions options)
      : registers_(std::move(registers)), notes_(std::move(notes)), options_(options) {
    std::stable_sort(registers_.begin(), registers_.end(),
                     [](const Registers& a, const Registers& b) {
                       return actors::local_order(a) < actors::local_order(b);
                     });
  }

  body::JointName fixed_end() const override { return env_of(registers_.front()).fixed_end; }
  body::JointName augmented_scope_joint() const override {
    return env_of(registers_.front()).augmented_scope_joint;
  }
  int local_order() const override { return actors::local_order(registers_.front()); }

  void step(const messages::Rational& interval, const messages::Rational&, BodyPort& port,
            std::vector<messages::InstructionEvent>& events) override {
    for (const auto& n : notes_) {
      events.push_back({messages::InstructionEvent::Kind::limit, 0, {}, {}, "note: " + n, {}, 0});
    }
    notes_.clear();
    for (Registers& r : registers_) {
      const auto remaining = std::visit([](const auto& x) { return x.duration_remaining; }, r);
      if (remaining <= messages::Rational(0)) continue;  // a generated register already done
      const StepReport report = actors::step(r, std::min(interval, remaining), port, options_);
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
  }

 private:
  std::vector<Registers> registers_;
  std::vector<std::string> notes_;
  ExecutionOptions options_;
};

// An instruction that cannot be executed: reported once, then it only takes its time.
class RefusedState final : public ExecutionState {
 public:
  RefusedState(body::JointName joint, std::string why) : joint_(joint), why_(std::move(why)) {}
  body::JointName fixed_end() const override { return joint_; }
  body::JointName augmented_scope_joint() const override { return joint_; }
  int local_order() const override { return 8; }
  void step(const messages::Rational&, const messages::Rational&, BodyPort&,
            std::vector<messages::InstructionEvent>& events) override {
    if (!why_.empty())
      events.push_back({messages::InstructionEvent::Kind::refused, 0, {}, {}, why_, {}, 0});
    why_.clear();
  }

 private:
  body::JointName joint_;
  std::string why_;
};

}  // namespace

std::unique_ptr<ExecutionState> RegisterEngine::interpret(const messages::Instruction& instruction,
                                                          body::JointName processor,
                                                          BodyPort& port) {
  if (std::holds_alternative<messages::NullInstruction>(instruction)) return nullptr;
  if (!cross_) cross_ = ProcessorCross{default_cross(processor), true};
  Interpretation in = actors::interpret(instruction, processor, *cross_, port, interpret_options_);
  if (in.refused) return std::make_unique<RefusedState>(processor, *in.refused);
  if (in.registers.empty()) return nullptr;
  return std::make_unique<RegisterState>(std::move(in.registers), std::move(in.notes),
                                         execution_options_);
}

}  // namespace labansim::actors

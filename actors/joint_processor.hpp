#pragma once
// A joint processor (§4): its instruction stream, program counters (§4.1) and the register
// sets of its active instructions (held by the engine's ExecutionStates). It never touches the
// body data base: everything goes through a BodyPort, which in the network is messages to the
// monitor. `handle` is the whole behaviour, one message in, one reply out, so that a test can
// drive a processor alone (in the manner of CAF's deterministic test fixture); `run` is the
// fiber's loop around it.
#include <cstdint>
#include <memory>
#include <vector>

#include "actors/body_port.hpp"
#include "actors/engine.hpp"
#include "actors/program_counters.hpp"
#include "actors/router.hpp"

namespace labansim::actors {

class JointProcessor {
 public:
  /// The stream must outlive the processor.
  JointProcessor(body::JointName joint, const messages::Stream& stream,
                 std::shared_ptr<InstructionEngine> engine);

  body::JointName joint() const { return joint_; }
  messages::ActorId id() const { return messages::processor_actor(joint_); }

  /// Handles one message from the monitor (BeginCycle, Execute); returns the reply
  /// (CycleReport, ExecuteDone). Queries and mutations go through `port` meanwhile.
  messages::NetworkMessage handle(const messages::NetworkMessage& in, BodyPort& port);

  /// The fiber's loop: receive from the mailbox, handle, reply to the monitor; returns on Stop.
  void run(Router& router);

  bool dormant() const { return counters_.dormant() && active_.empty(); }

 private:
  struct Active {
    std::uint32_t id;
    const messages::Instruction* instruction;  // nullptr: generated for a contact (§5.2.1)
    messages::Rational remaining;
    std::unique_ptr<ExecutionState> state;  // nullptr: null instruction
    /// The cross of axes its next step asks first (ExecutionState::step_query): the
    /// register itself and the copy the monitor is sent (ActivePair::query_cross).
    const body::Reference* query_source = nullptr;
    std::shared_ptr<const body::Reference> query_cross{};
    body::JointName query_joint = body::JointName::center_hip;
  };
  /// §4.1.1 the "contacts" register of an active direction instruction: one attached block.
  struct Attached {
    messages::AttachContact block;
    std::uint32_t pair = 0;
    bool generated = false;
    /// The contact displacement applied in the last cycle of the approach: taken back before
    /// the direction instruction's next step, so that the path is the instruction's own plus
    /// the current contact displacement (docs/contacts.md).
    body::Vec3 applied{0.0};
  };

  messages::CycleReport begin_cycle(const messages::BeginCycle& b, BodyPort& port);
  messages::ExecuteDone execute(const messages::Execute& e, BodyPort& port);
  messages::ContactAck attach(const messages::AttachContact& a);
  messages::ExecuteDone achieve_other_figures(const messages::AchieveContacts& a, BodyPort& port);
  /// §5.2.2 the five steps for the blocks attached to `a` (of this or of other figures), or
  /// for the blocks `turn` names (`further`: with influence 1).
  void run_contacts(const Active& a, const messages::Rational& interval, bool other_figure,
                    BodyPort& port, messages::ExecuteDone& done,
                    const std::vector<std::uint32_t>* turn = nullptr, bool further = true);
  messages::ActivePair pair_of(const Active& a) const;

  body::JointName joint_;
  ProgramCounters counters_;
  std::shared_ptr<InstructionEngine> engine_;
  std::vector<Active> active_;
  std::vector<Attached> contacts_;
  messages::Rational time_{0};
  std::uint32_t next_id_;
};

}  // namespace labansim::actors

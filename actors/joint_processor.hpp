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

  /// Handles one message from the monitor (BeginCycle, Execute, AttachContact, AchieveContacts,
  /// Dispatch); returns the reply (CycleReport, ExecuteDone, ContactAck, ExecuteDone,
  /// DispatchAck). Queries and mutations go through `port` meanwhile.
  messages::NetworkMessage handle(const messages::NetworkMessage& in, BodyPort& port);

  /// The fiber's loop: receive from the mailbox, handle, reply to the monitor; returns on Stop.
  void run(Router& router);

  bool dormant() const;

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

  /// §2.4, §6: an instruction the progression processor dispatched (through the monitor): a
  /// substream of its own in the processor's input with its own program counter (§4.1),
  /// opened at its absolute start time (the processor asks for a cycle boundary there).
  struct Dispatched {
    messages::Rational start;
    std::unique_ptr<messages::Stream> stream;  // the counters refer to it
    std::unique_ptr<ProgramCounters> counters;
    bool opened = false;
    const messages::Instruction* instruction = nullptr;  // its one instruction, in `stream`
  };

  messages::CycleReport begin_cycle(const messages::BeginCycle& b, BodyPort& port);
  messages::DispatchAck accept(const messages::Dispatch& d);
  void fetch(ProgramCounters& counters, bool dispatched, BodyPort& port,
             messages::CycleReport& report);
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
  std::vector<Dispatched> dispatched_;
  messages::Rational time_{0};
  bool begun_ = false;  // a BeginCycle has come (time_ is the time of the last fetch)
  std::uint32_t next_id_;
};

}  // namespace labansim::actors

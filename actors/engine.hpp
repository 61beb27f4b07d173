#pragma once
// The seam between a joint processor's sequence control (joint_processor.hpp) and what its
// instructions compute (registers, execution): the processor fetches instructions and asks
// the engine to interpret them (§4.1) and to execute them one cycle at a time (§4.2).
#include <memory>
#include <string>
#include <vector>

#include "actors/body_port.hpp"
#include "messages/instructions.hpp"
#include "messages/network.hpp"

namespace labansim::actors {

/// An interpreted instruction: its registers and how to execute it.
class ExecutionState {
 public:
  virtual ~ExecutionState() = default;
  /// §5.1: the pair's fixed end and augmented scope joint, and §4.3's order within the processor.
  virtual body::JointName fixed_end() const = 0;
  virtual body::JointName augmented_scope_joint() const = 0;
  virtual int local_order() const = 0;
  /// §4.2: one cycle of `interval` with `remaining` of the instruction's duration left
  /// (interval <= remaining; equal in the last cycle). Appends what went wrong to `events`.
  virtual void step(const messages::Rational& interval, const messages::Rational& remaining,
                    BodyPort& port, std::vector<messages::InstructionEvent>& events) = 0;
  /// The cross of axes (and in `joint`, the joint) of the resolve_with_position that the next
  /// step certainly asks first, or nullptr when that is not certain. The reference must not
  /// change while the state lives (messages::ActivePair::query_cross).
  virtual const body::Reference* step_query(body::JointName& joint) const {
    (void)joint;
    return nullptr;
  }
};

class InstructionEngine {
 public:
  virtual ~InstructionEngine() = default;
  /// §4.1: interpret an instruction just fetched by `processor`. nullptr for a null
  /// instruction (a rest, which only takes time).
  virtual std::unique_ptr<ExecutionState> interpret(const messages::Instruction& instruction,
                                                    body::JointName processor, BodyPort& port) = 0;
};

}  // namespace labansim::actors

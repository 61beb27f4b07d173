#pragma once
// §6 the progression registers and what the progression processor reads off them: for every
// support joint the "present" instructions (starting at "begin") and the "prepare"
// instructions (the next set, starting at "onset"), and the action "between" them (ground,
// step or jump). From these the plan of lift-offs and landings follows, and with it the
// contact instructions issued to the monitor in advance (§6.1). Plain data and free functions.
#include <cstdint>
#include <string_view>
#include <vector>

#include "messages/network.hpp"
#include "messages/stream.hpp"
#include "messages/support.hpp"

namespace labansim::progression {

using messages::Rational;

/// §6 `between: (ground, step, jump)`.
enum class Between : std::uint8_t { ground, step, jump };
std::string_view name(Between b);

/// §6 `support joint = (present: sequence instruction; begin: rational; prepare: sequence
/// instruction; onset: rational; between: (ground, step, jump))`.
struct SupportJoint {
  body::JointName joint = body::JointName::left_ankle;
  std::vector<messages::Instruction> present;
  Rational begin{0};
  std::vector<messages::Instruction> prepare;
  Rational onset{0};
  Between between = Between::ground;
};

/// The time a support joint's direction sign occupies.
struct SignInterval {
  body::JointName joint = body::JointName::left_ankle;
  Rational start{0};
  Rational end{0};
};

/// §6: "The progression processor may dispatch any of these instructions to another joint
/// processor; so the original instruction, as well as its interpretation into the appropriate
/// set of joint registers, must be saved". One instruction of the stream (its agent, absolute
/// start and the instruction itself) and what the processor made of it for the joint
/// processors: the instructions it dispatched (the joint registers they fill are those
/// processors' own, §4.1, interpreted when each starts). docs/progression.md, "Dispatching".
struct InterpretedInstruction {
  messages::Agent agent;
  Rational start{0};
  messages::Instruction original;
  std::vector<messages::Dispatch> dispatched;
};

/// §6 `progression registers = (supports: sequence support joint; interpreted: joint
/// registers)`. `interpreted` holds every instruction that dispatched something, in the order
/// of the dispatches, while the original or one of its dispatched instructions has not ended
/// (forget_finished): a run's memory does not grow with its length (docs/progression.md,
/// "Dispatching").
struct ProgressionRegisters {
  std::vector<SupportJoint> supports;
  std::vector<InterpretedInstruction> interpreted;
};

/// Drops from `r.interpreted` every instruction whose original and dispatched instructions all
/// end by `t`.
void forget_finished(ProgressionRegisters& r, const Rational& t);

/// The direction signs of the stream whose agent is a joint, in start order.
std::vector<SignInterval> sign_intervals(const messages::ProgressionStream& stream);

/// §6: the action between a joint's present and prepare instructions. "If the duration of the
/// present causes its end to coincide with onset, then the between action is ground"; "time
/// gaps between direction signs result in a value of step; and if no other support joint has a
/// direction sign during this gap, then the result is jump". Our choice where the paper is
/// silent (nothing prepared): step when another support joint has a sign ending after the
/// present (the weight goes over to it and this joint is freed), else ground.
Between classify(const SupportJoint& j, const std::vector<SignInterval>& signs);

/// Every (present, prepare) pair of `joint` in time order, starting from the empty present at
/// `start` (a joint standing on the floor before its first instruction), each classified.
std::vector<SupportJoint> register_sequence(const messages::ProgressionStream& stream,
                                            body::JointName joint, const Rational& start);

/// One swing of a support joint: it leaves the floor at `lift` and lands at `land` (none: it
/// stays free, §2.4's left foot at the end), its path ending at `swing_end`.
struct Swing {
  body::JointName joint = body::JointName::left_ankle;
  Between kind = Between::step;
  Rational lift{0};
  std::optional<Rational> land;
  Rational swing_end{0};
};

/// The processor's look-ahead over the whole stream: the signs, the swings and the generated
/// contacts (sorted by time, then joint, releases first) that the support joints' registers
/// imply (the registers themselves are not kept: nothing reads them once planned).
struct Plan {
  std::vector<SignInterval> signs;
  std::vector<Swing> swings;
  std::vector<messages::GeneratedContact> contacts;
};

/// Plans the stream for `joints` (the support joints, standing at `start`).
/// §6.1 assumption 2: "the preparation phase is a fixed percentage of the previous direction
/// sign": a step landing at onset o lifts off at max(end of present, o - preparation * D),
/// D the duration of the last direction sign starting before o (§2.4: 1 - 1/2 * 1 = 0.5); a
/// freed joint lifts off at start + (1 - preparation) * D of the sign that takes the weight; a
/// jump lifts off at the end of the present and lands at the onset.
Plan plan_progression(const messages::ProgressionStream& stream,
                      const std::vector<body::JointName>& joints, const Rational& start,
                      const Rational& preparation);

}  // namespace labansim::progression

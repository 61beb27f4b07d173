#pragma once
// What the progression processor asks of its plan (registers.hpp) at a time: whether a support
// sign is active, when the next one begins, which feet are in the air and for how long. Plain
// functions of the plan, exact in rationals (docs/progression.md).
#include <optional>
#include <utility>
#include <vector>

#include "progression/registers.hpp"

namespace labansim::progression {

/// An instruction of the progression stream with its absolute start (the stream outlives it).
using TimedInstruction = std::pair<const messages::Instruction*, Rational>;

/// Whether some support sign of the plan is active at t (start <= t < end).
bool supported_at(const Plan& plan, const Rational& t);
/// The start of the first support sign (plan order) that begins at or after t.
std::optional<Rational> next_support_start(const Plan& plan, const Rational& t);
/// §6.1 "in advance": the start of the last support sign (plan order) that begins before `at`,
/// 0 when none does. A generated contact is issued then, and a swing dispatched.
Rational issue_time(const Plan& plan, const Rational& at);
/// Whether the foot of `ankle` is in the air at t by the plan (a swing lifted and not landed).
bool lifted_at(const Plan& plan, body::JointName ankle, const Rational& t);
/// The measure of the times in [a, b) ∩ [from, to) at which a step's swing (not a jump's: one
/// foot stays on the floor) is in the air.
Rational stepping_during(const Plan& plan, const Rational& a, const Rational& b,
                         const Rational& from, const Rational& to);
/// The measure of [a, b) ∩ [from, to) ∩ the jumps' flights [lift, land).
Rational flying_during(const Plan& plan, const Rational& a, const Rational& b, const Rational& from,
                       const Rational& to);
/// Whether a whole-body turn (a revolution or a facing sign of `whole_body`) overlaps a step's
/// swing within [lift, end): §6.1 "unless a simultaneous step is called for", the step takes it.
bool turn_taken_by_step(const Plan& plan, const std::vector<TimedInstruction>& whole_body,
                        const Rational& lift, const Rational& end);
/// Whether the support sign `sign` (plan index) lands a jump: a jump's swing of its joint lands
/// at its start (chosen: its displacement was flown in the air; on the floor it only takes the
/// weight).
bool lands_from_jump(const Plan& plan, std::size_t sign);

}  // namespace labansim::progression

// §6 jumps that travel: "if no other support joint has a direction sign during this gap, then
// the result is jump"; the direction of the support signs that land it is the jump's direction
// (Labanotation: a forward support after a gap is a jump forward). The centre of gravity flies
// a ballistic path: its horizontal displacement grows linearly in time, its height as
// z0 + g τ (T − τ) / 2 (docs/progression.md, "Travelling jumps").
#include "progression/progression_processor.hpp"

namespace labansim::progression {

Vec3 ProgressionProcessor::jump_travel(const Rational& land, actors::BodyPort& port) const {
  // The mean displacement of the signs that land the jump (each the step length in its
  // direction, read in the stance, changed by bend/stretch like a step); none: on the spot.
  Vec3 sum(0.0);
  int n = 0;
  for (std::size_t k = 0; k < plan_.signs.size(); ++k) {
    if (plan_.signs[k].start != land || !sign_at(k) || !feet_.count(plan_.signs[k].joint)) continue;
    sum += displacement_of(*sign_at(k), port);
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : sum;
}

bool ProgressionProcessor::lands_from_jump(std::size_t sign) const {
  // Chosen: the landing sign's displacement was flown in the air; on the floor it only takes
  // the weight (its centre of gravity does not travel a step again).
  if (sign >= plan_.signs.size()) return false;
  const SignInterval& sg = plan_.signs[sign];
  for (const auto& s : plan_.swings) {
    if (s.kind == Between::jump && s.land && *s.land == sg.start && s.joint == sg.joint)
      return true;
  }
  return false;
}

}  // namespace labansim::progression

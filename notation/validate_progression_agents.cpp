// The validator, the agents of the progression block (docs/language.md rule 15): accepted is
// what the progression processor does (§6, §6.1). The support joints (the ankles; the knees,
// validate_kneel.cpp), the center hip's twist (§4.2.1: a revolution or a facing sign) and the
// whole body (shapes, revolutions, facing signs). Anything else was read as a support sign or
// not read at all, so it is refused at its place.
#include "notation/validator_impl.hpp"

namespace labansim::notation::detail {

namespace {

bool supports_or_kneels(body::JointName j) {
  using body::JointName;
  return j == JointName::left_ankle || j == JointName::right_ankle || j == JointName::left_knee ||
         j == JointName::right_knee;
}

std::string_view kind_phrase(const m::Instruction& i) {
  if (std::holds_alternative<m::DirectionSign>(i)) return "a direction sign";
  if (std::holds_alternative<m::RevolutionSign>(i)) return "a revolution sign";
  if (std::holds_alternative<m::FacingSign>(i)) return "a facing sign";
  if (std::holds_alternative<m::ShapeDescription>(i)) return "a shape description";
  return "a null instruction";
}

}  // namespace

void Validator::progression_agents(const m::ProgressionStream& p, const std::string& path) {
  for (std::size_t k = 0; k < p.instructions.size(); ++k) {
    const auto& pi = p.instructions[k];
    const std::string pp = path_index(path, "progression", k);
    const auto* joint = std::get_if<body::JointName>(&pi.agent);
    if (joint && *joint == body::JointName::center_of_gravity) continue;  // validator.cpp
    if (joint && !supports_or_kneels(*joint) && *joint != body::JointName::center_hip) {
      // §6: the progression processor moves the support joints; a gesture of another joint
      // is that joint's own stream (read as support signs, they would lift the feet off the
      // floor).
      report(pp + "/agent", "the progression block's agents are the support joints",
             "'left ankle', 'right ankle', 'left knee', 'right knee', 'center hip' or 'whole "
             "body'; another joint's instructions go in its own stream",
             quoted_joint(*joint));
      continue;
    }
    if (joint && supports_or_kneels(*joint)) continue;  // progression_shapes(), kneels()
    // The center hip twists (§4.2.1); the whole body turns and follows shapes (§6.1).
    const bool hip = joint != nullptr;
    for (std::size_t n = 0; n < pi.action.substreams.size(); ++n) {
      const auto& sub = pi.action.substreams[n];
      for (std::size_t i = 0; i < sub.instructions.size(); ++i) {
        const auto& in = sub.instructions[i];
        const bool direction = std::holds_alternative<m::DirectionSign>(in);
        const bool shape = std::holds_alternative<m::ShapeDescription>(in);
        if (!direction && !(hip && shape)) continue;
        const std::string ip = path_index(path_index(pp, "sub", n), "i", i);
        if (hip) {
          report(ip, "the center hip in the progression block twists the hips",
                 "a revolution or a facing sign (docs/progression.md, \"The twist of the hips "
                 "between fixed feet\")",
                 std::string(kind_phrase(in)));
        } else {
          report(ip, "the whole body in the progression block has no direction sign",
                 "a shape description (its path), a revolution or a facing sign; a step is a "
                 "direction sign of an ankle",
                 std::string(kind_phrase(in)));
        }
      }
    }
  }
}

}  // namespace labansim::notation::detail

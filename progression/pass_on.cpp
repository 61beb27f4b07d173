#include "progression/pass_on.hpp"

#include <cmath>

#include "progression/horizontal.hpp"

namespace labansim::progression {

using body::JointName;

namespace {

bool turns(const messages::Instruction& i) {
  return std::holds_alternative<messages::FacingSign>(i) ||
         std::holds_alternative<messages::RevolutionSign>(i);
}

}  // namespace

PassOn::PassOn(const ProgressionContext& context, Stance& stance)
    : context_(context), stance_(stance), passed_(context.passed_on.size(), false) {}

void PassOn::due(const Rational& t1, std::vector<messages::Dispatch>& out,
                 std::vector<InterpretedInstruction>& interpreted) {
  for (std::size_t i = 0; i < context_.passed_on.size(); ++i) {
    const auto& p = context_.passed_on[i];
    if (passed_[i] || p.dispatch.start > t1) continue;
    passed_[i] = true;
    out.push_back(p.dispatch);
    interpreted.push_back({p.agent, p.dispatch.start, p.original, {p.dispatch}});
  }
}

bool PassOn::turns_foot(JointName ankle, const Rational& t) const {
  for (const auto& p : context_.passed_on) {
    const auto& d = p.dispatch;
    if (d.processor == ankle && turns(d.instruction) && d.start <= t &&
        t < d.start + messages::duration_of(d.instruction))
      return true;
  }
  return false;
}

void PassOn::adopt_turns(const Rational& t, actors::BodyPort& port) {
  for (auto& [ankle, f] : stance_.feet()) {
    bool turned = false;
    for (const auto& p : context_.passed_on) {
      const auto& d = p.dispatch;
      if (d.processor == ankle && turns(d.instruction) && d.start < t &&
          t <= d.start + messages::duration_of(d.instruction))
        turned = true;
    }
    if (!turned || !f.planted) continue;
    const Vec3 a0 = flat(f.frame * f.toe), a1 = flat(port.cross(f.leg.foot) * f.toe);
    if (glm::length(a0) < 1e-9 || glm::length(a1) < 1e-9) continue;
    const double yaw = std::atan2(glm::cross(a0, a1).z, glm::dot(a0, a1));
    f.frame = body::orthonormalized(body::rotation_about(Vec3(0, 0, 1), yaw) * f.frame);
    f.flat_local = glm::transpose(port.cross(body::SegmentName::whole_body)) * f.frame;
  }
}

}  // namespace labansim::progression

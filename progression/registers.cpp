#include "progression/registers.hpp"

#include <algorithm>

namespace labansim::progression {
namespace {

const Rational kZero(0);

// The instructions of an action, in time order: its first substream (the validator makes all
// substreams of a concurrency fill the same time).
std::vector<messages::Instruction> instructions_of(const messages::Concurrency& c) {
  if (c.substreams.empty()) return {};
  return c.substreams.front().instructions;
}

Rational duration_of(const std::vector<messages::Instruction>& is) {
  Rational d(0);
  for (const auto& i : is) d += messages::duration_of(i);
  return d;
}

bool is_direction(const messages::Instruction& i) {
  return std::holds_alternative<messages::DirectionSign>(i);
}

// The part a step lands on: the heel when its first direction sign steps forward (§2.4's heel
// strike), the toe (the ball of the foot) when that sign is at high level (chosen, Labanotation:
// a high support is on the ball of the foot), else the sole.
messages::SupportPart landing_part(const std::vector<messages::Instruction>& is) {
  for (const auto& i : is) {
    const auto* d = std::get_if<messages::DirectionSign>(&i);
    if (!d) continue;
    const messages::CoordinateTriple* t = std::get_if<messages::CoordinateTriple>(&d->direction);
    if (!t) {
      const auto& m = std::get<messages::ModifiedCoordinateTriple>(d->direction);
      if (m.head) t = &*m.head;
    }
    if (t && t->level == messages::Level::high) return messages::SupportPart::toe;
    return t && t->sagittal == messages::Sagittal::forward ? messages::SupportPart::heel
                                                           : messages::SupportPart::sole;
  }
  return messages::SupportPart::sole;
}

}  // namespace

std::string_view name(Between b) {
  switch (b) {
    case Between::ground:
      return "ground";
    case Between::step:
      return "step";
    case Between::jump:
      return "jump";
  }
  return "ground";
}

std::vector<SignInterval> sign_intervals(const messages::ProgressionStream& stream) {
  std::vector<SignInterval> out;
  for (const auto& pi : stream.instructions) {
    const auto* joint = std::get_if<body::JointName>(&pi.agent);
    if (!joint) continue;
    for (const auto& sub : pi.action.substreams) {
      Rational t = pi.start;
      for (const auto& i : sub.instructions) {
        const Rational d = messages::duration_of(i);
        if (is_direction(i)) out.push_back({*joint, t, t + d});
        t += d;
      }
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const SignInterval& a, const SignInterval& b) { return a.start < b.start; });
  return out;
}

Between classify(const SupportJoint& j, const std::vector<SignInterval>& signs) {
  const Rational end = j.begin + duration_of(j.present);
  if (j.prepare.empty()) {
    for (const auto& s : signs) {
      if (s.joint != j.joint && s.end > end) return Between::step;
    }
    return Between::ground;
  }
  if (end == j.onset) return Between::ground;
  for (const auto& s : signs) {
    if (s.joint != j.joint && s.start < j.onset && s.end > end) return Between::step;
  }
  // Chosen (§6 speaks of gaps "between direction signs"): before a joint's first sign nothing
  // has ended, so an uncovered wait there is standing, not a jump from the floor.
  return j.present.empty() ? Between::ground : Between::jump;
}

std::vector<SupportJoint> register_sequence(const messages::ProgressionStream& stream,
                                            body::JointName joint, const Rational& start) {
  std::vector<const messages::ProgressionInstruction*> mine;
  for (const auto& pi : stream.instructions) {
    const auto* a = std::get_if<body::JointName>(&pi.agent);
    if (a && *a == joint) mine.push_back(&pi);
  }
  std::stable_sort(mine.begin(), mine.end(),
                   [](const auto* a, const auto* b) { return a->start < b->start; });
  const auto signs = sign_intervals(stream);
  std::vector<SupportJoint> out;
  SupportJoint r;
  r.joint = joint;
  r.begin = start;
  for (std::size_t k = 0; k <= mine.size(); ++k) {
    r.prepare =
        k < mine.size() ? instructions_of(mine[k]->action) : std::vector<messages::Instruction>{};
    r.onset = k < mine.size() ? mine[k]->start : r.begin + duration_of(r.present);
    // §6: "the prepare instructions are the next set with starting time onset not equal to
    // begin" (an instruction at the same start joins the present).
    if (k < mine.size() && r.onset == r.begin && !out.empty()) {
      for (const auto& i : r.prepare) r.present.push_back(i);
      continue;
    }
    r.between = classify(r, signs);
    out.push_back(r);
    if (k == mine.size()) break;
    r.present = r.prepare;
    r.begin = r.onset;
  }
  return out;
}

Plan plan_progression(const messages::ProgressionStream& stream,
                      const std::vector<body::JointName>& joints, const Rational& start,
                      const Rational& preparation) {
  using Action = messages::GeneratedContact::Action;
  Plan plan;
  plan.signs = sign_intervals(stream);
  for (body::JointName j : joints) {
    for (const SupportJoint& r : register_sequence(stream, j, start)) {
      const Rational end = r.begin + duration_of(r.present);
      if (r.between == Between::ground) continue;
      Swing s;
      s.joint = j;
      s.kind = r.between;
      if (r.between == Between::jump) {
        s.lift = end;
        s.land = r.onset;
        s.swing_end = r.onset;
      } else if (!r.prepare.empty()) {
        // The last direction sign starting before the onset: the "previous direction sign".
        std::optional<Rational> previous;
        for (const auto& sg : plan.signs) {
          if (sg.start < r.onset) previous = sg.end - sg.start;
        }
        s.lift = previous ? std::max(end, r.onset - preparation * *previous) : end;
        s.land = r.onset;
        s.swing_end = r.onset;
      } else {
        // Freed: the weight goes over to the first other sign ending after the present.
        for (const auto& sg : plan.signs) {
          if (sg.joint == j || sg.end <= end) continue;
          s.lift = std::max(end, sg.start + (Rational(1) - preparation) * (sg.end - sg.start));
          s.swing_end = sg.end;
          break;
        }
      }
      plan.swings.push_back(s);
      plan.contacts.push_back({Action::release, j, messages::SupportPart::toe, s.lift});
      if (s.land) {
        const auto part =
            s.kind == Between::step ? landing_part(r.prepare) : messages::SupportPart::sole;
        plan.contacts.push_back({Action::make, j, part, *s.land});
      }
    }
  }
  std::stable_sort(plan.contacts.begin(), plan.contacts.end(), [](const auto& a, const auto& b) {
    if (a.at != b.at) return a.at < b.at;
    if (a.joint != b.joint) return a.joint < b.joint;
    return a.action == Action::release && b.action == Action::make;
  });
  return plan;
}

void forget_finished(ProgressionRegisters& r, const Rational& t) {
  std::erase_if(r.interpreted, [&](const InterpretedInstruction& in) {
    if (in.start + messages::duration_of(in.original) > t) return false;
    return std::none_of(in.dispatched.begin(), in.dispatched.end(), [&](const messages::Dispatch& d) {
      return d.start + messages::duration_of(d.instruction) > t;
    });
  });
}

}  // namespace labansim::progression

#include "progression/plan_queries.hpp"

#include <algorithm>

namespace labansim::progression {

namespace {

const Rational kZero(0);

}  // namespace

bool supported_at(const Plan& plan, const Rational& t) {
  for (const auto& sg : plan.signs) {
    if (sg.start <= t && t < sg.end) return true;
  }
  return false;
}

std::optional<Rational> next_support_start(const Plan& plan, const Rational& t) {
  for (const auto& sg : plan.signs) {
    if (sg.start >= t) return sg.start;
  }
  return std::nullopt;
}

Rational issue_time(const Plan& plan, const Rational& at) {
  Rational issue(0);
  for (const auto& sg : plan.signs) {
    if (sg.start < at) issue = sg.start;
  }
  return issue;
}

bool lifted_at(const Plan& plan, body::JointName ankle, const Rational& t) {
  for (const auto& s : plan.swings) {
    if (s.joint == ankle && s.lift <= t && (!s.land || t < *s.land)) return true;
  }
  return false;
}

Rational stepping_during(const Plan& plan, const Rational& a, const Rational& b,
                         const Rational& from, const Rational& to) {
  // Exact: between consecutive break points a swing covers all or nothing.
  const Rational lo = std::max(a, from), hi = std::min(b, to);
  if (hi <= lo) return kZero;
  std::vector<Rational> cuts = {lo, hi};
  for (const auto& s : plan.swings) {
    if (s.kind == Between::jump) continue;
    for (const Rational& c : {s.lift, s.swing_end}) {
      if (lo < c && c < hi) cuts.push_back(c);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  Rational sum(0);
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const Rational mid = (cuts[i] + cuts[i + 1]) / Rational(2);
    const bool air = std::any_of(plan.swings.begin(), plan.swings.end(), [&](const Swing& s) {
      return s.kind != Between::jump && s.lift <= mid && mid < s.swing_end;
    });
    if (air) sum += cuts[i + 1] - cuts[i];
  }
  return sum;
}

Rational flying_during(const Plan& plan, const Rational& a, const Rational& b, const Rational& from,
                       const Rational& to) {
  // Exact: the flights of one jump share their times; distinct jumps do not overlap.
  const Rational lo = std::max(a, from), hi = std::min(b, to);
  Rational sum(0);
  std::vector<std::pair<Rational, Rational>> seen;
  for (const auto& s : plan.swings) {
    if (s.kind != Between::jump || !s.land) continue;
    const std::pair<Rational, Rational> f{s.lift, *s.land};
    if (std::find(seen.begin(), seen.end(), f) != seen.end()) continue;
    seen.push_back(f);
    const Rational l = std::max(lo, f.first), h = std::min(hi, f.second);
    if (l < h) sum += h - l;
  }
  return sum;
}

bool turn_taken_by_step(const Plan& plan, const std::vector<TimedInstruction>& whole_body,
                        const Rational& lift, const Rational& end) {
  for (const auto& [in, start] : whole_body) {
    const bool turns = std::holds_alternative<messages::RevolutionSign>(*in) ||
                       std::holds_alternative<messages::FacingSign>(*in);
    const Rational to = start + messages::duration_of(*in);
    if (turns && stepping_during(plan, lift, end, start, to) > kZero) return true;
  }
  return false;
}

bool lands_from_jump(const Plan& plan, std::size_t sign) {
  if (sign >= plan.signs.size()) return false;
  const SignInterval& sg = plan.signs[sign];
  for (const auto& s : plan.swings) {
    if (s.kind == Between::jump && s.land && *s.land == sg.start && s.joint == sg.joint)
      return true;
  }
  return false;
}

}  // namespace labansim::progression

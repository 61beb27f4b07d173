#include "progression/progression_processor.hpp"

#include <algorithm>
#include <cmath>

#include "actors/message_body_port.hpp"

namespace labansim::progression {

using body::JointName;
using messages::Rational;
using messages::to_double;

namespace {

const Rational kZero(0);
constexpr JointName kAnkles[] = {JointName::left_ankle, JointName::right_ankle};

Vec3 flat(const Vec3& v) { return {v.x, v.y, 0.0}; }

std::string text_of(const messages::Instruction& i) {
  const Rational d = messages::duration_of(i);
  const std::string dur =
      d.denominator() == 1 ? std::to_string(d.numerator())
                           : std::to_string(d.numerator()) + "/" + std::to_string(d.denominator());
  const char* kinds[] = {"direction", "revolution", "facing", "shape", "null"};
  return std::string(kinds[i.index()]) + " " + dur;
}

JointName agent_joint(const messages::Agent& a) {
  const auto* j = std::get_if<JointName>(&a);
  return j ? *j : JointName::center_of_gravity;
}

// An instruction of a support joint made of revolution signs only.
bool turns_only(const messages::ProgressionInstruction& pi) {
  if (!std::holds_alternative<JointName>(pi.agent)) return false;
  bool any = false;
  for (const auto& sub : pi.action.substreams) {
    for (const auto& i : sub.instructions) {
      if (!std::holds_alternative<messages::RevolutionSign>(i)) return false;
      any = true;
    }
  }
  return any;
}

// Chosen (the paper is silent): an instruction of revolution signs only for a support joint whose
// foot the plan made without such instructions has in the air at its start (a freed foot, or
// one in a swing) is a gesture of the lifted leg, not a support: it is left out of the plan
// (registers) and passed on to the joint's processor (docs/progression.md, "Revolution of a
// lifted foot").
messages::ProgressionStream without_lifted_turns(const messages::ProgressionStream& stream,
                                                 const Rational& preparation) {
  messages::ProgressionStream base = stream;
  std::erase_if(base.instructions, turns_only);
  const Plan p0 = plan_progression(base, {kAnkles[0], kAnkles[1]}, kZero, preparation);
  messages::ProgressionStream out = stream;
  std::erase_if(out.instructions, [&](const messages::ProgressionInstruction& pi) {
    if (!turns_only(pi)) return false;
    const JointName j = std::get<JointName>(pi.agent);
    return std::any_of(p0.swings.begin(), p0.swings.end(), [&](const Swing& s) {
      return s.joint == j && s.lift <= pi.start && (!s.land || pi.start < *s.land);
    });
  });
  return out;
}

// The landing time of the step's swing (not a jump's, not a freed foot's) of `joint` in the
// air at t, if any.
std::optional<Rational> step_swing_at(const Plan& plan, JointName joint, const Rational& t) {
  for (const auto& s : plan.swings) {
    if (s.joint == joint && s.kind != Between::jump && s.land && s.lift <= t && t < s.swing_end)
      return s.swing_end;
  }
  return std::nullopt;
}

}  // namespace

ProgressionProcessor::ProgressionProcessor(const messages::ProgressionStream& stream,
                                           ProgressionOptions options)
    : stream_(stream), options_(options) {
  const std::vector<KneelSign> kneels = kneel_signs(stream_);  // kneel.cpp
  kneels_.resize(kneels.size());
  for (std::size_t i = 0; i < kneels.size(); ++i) kneels_[i].sign = kneels[i];
  // The plan starts when the feet stop standing by the position shapes (shape_positions.cpp).
  plan_ =
      plan_progression(without_kneels(without_lifted_turns(stream_, options_.preparation), kneels),
                       {kAnkles[0], kAnkles[1]}, standing_until(stream_), options_.preparation);
  passed_on_ = passed_on(stream_, {kAnkles[0], kAnkles[1]});
  // §6.1 "introduce revolution signs to the support joints": not for a turn that a step takes
  // (turns.cpp): the processor pivots the supporting foot and turns the landing itself.
  std::erase_if(passed_on_, [&](const PassedOn& p) {
    if (!std::holds_alternative<messages::WholeBody>(p.agent) ||
        !std::holds_alternative<messages::RevolutionSign>(p.original))
      return false;
    const Rational from = p.dispatch.start;
    const Rational to = from + messages::duration_of(p.original);
    return stepping_during(from, to, from, to) > Rational(0) ||
           flying_during(from, to, from, to) > Rational(0);
  });
  passed_.assign(passed_on_.size(), false);
  for (const auto& pi : stream_.instructions) {
    actions_.push_back(messages::Stream{{pi.action}});
    starts_.push_back(pi.start);
  }
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    counters_.push_back(std::make_unique<actors::ProgramCounters>(actions_[i]));
    opened_.push_back(false);
  }
  // The direction signs in plan order, and the whole body's instructions with their starts.
  for (const auto& sg : plan_.signs) {
    const messages::DirectionSign* found = nullptr;
    for (const auto& pi : stream_.instructions) {
      if (agent_joint(pi.agent) != sg.joint || pi.action.substreams.empty()) continue;
      Rational t = pi.start;
      for (const auto& i : pi.action.substreams.front().instructions) {
        if (t == sg.start && std::holds_alternative<messages::DirectionSign>(i))
          found = &std::get<messages::DirectionSign>(i);
        t += messages::duration_of(i);
      }
    }
    signs_.push_back(found);
  }
  for (const auto& pi : stream_.instructions) {
    const auto* joint = std::get_if<JointName>(&pi.agent);
    if (!joint) continue;
    // Every substream: a revolution beside the support sign (a concurrency) pivots too.
    for (const auto& sub : pi.action.substreams) {
      Rational t = pi.start;
      for (const auto& i : sub.instructions) {
        if (*joint == JointName::center_hip && std::holds_alternative<messages::FacingSign>(i))
          hip_twists_.push_back({&i, t});  // the twist that faces the hips (hip_twist.cpp)
        if (const auto* r = std::get_if<messages::RevolutionSign>(&i)) {
          if (*joint == JointName::center_hip) {
            hip_twists_.push_back({&i, t});  // §4.2.1 (hip_twist.cpp)
          } else if (const auto sw = step_swing_at(plan_, *joint, t)) {
            // A revolution of a foot in a step's swing turns the foot as it swings to its
            // planned landing (swing_dispatch.cpp; chosen: about the vertical through the ankle,
            // `current`, `stance` and `absolute` all read as current; what is left of it at the
            // landing is not done).
            const double sense = r->amount.sign == messages::RevolutionSense::clockwise ? -1 : 1;
            swing_turns_.push_back({*joint, t, std::min(t + r->duration, *sw),
                                    sense * to_double(r->amount.magnitude) * 2 * body::kPi *
                                        to_double(std::min(Rational(1), (*sw - t) / r->duration))});
          } else if (lifted_at(*joint, t)) {
            // A revolution of a lifted foot turns the foot (a leg gesture): passed on to its
            // processor; only a supporting foot pivots the body (turns.cpp, lifted_at).
            passed_on_.push_back({pi.agent, i, {*joint, t, i}});
            passed_.push_back(false);
          } else {
            pivots_.push_back({r, t, *joint});
          }
        }
        t += messages::duration_of(i);
      }
    }
  }
  for (const auto& pi : stream_.instructions) {
    if (!std::holds_alternative<messages::WholeBody>(pi.agent) || pi.action.substreams.empty())
      continue;
    // Every substream: a turn beside a shape path is written as a second one (turns.cpp).
    for (const auto& sub : pi.action.substreams) {
      Rational t = pi.start;
      for (const auto& i : sub.instructions) {
        whole_body_.push_back({&i, t});
        t += messages::duration_of(i);
      }
    }
  }
}

double ProgressionProcessor::seconds(const Rational& r) const {
  return to_double(r * options_.seconds_per_unit);
}

Vec3 ProgressionProcessor::displacement_of(const messages::DirectionSign& d,
                                           actors::BodyPort& port) const {
  // §2.4: "moved forward from its present location by a fixed amount depending on the step
  // length"; the direction is read in the stance (the whole body's cross of axes).
  const messages::CoordinateTriple* t = std::get_if<messages::CoordinateTriple>(&d.direction);
  double factor = 1;
  if (!t) {
    const auto& m = std::get<messages::ModifiedCoordinateTriple>(d.direction);
    if (m.head) t = &*m.head;
    for (const auto& mod : m.tail) {
      const auto* b = std::get_if<messages::BendStretch>(&mod);
      if (!b) continue;
      const double deg = to_double(b->kind.degree);
      const bool shorter = b->kind.kind == messages::BendStretchKind::bend ||
                           b->kind.kind == messages::BendStretchKind::fold;
      factor *= shorter ? 1 - deg / 2 : 1 + deg / 2;  // chosen: a full bend halves the step
    }
  }
  if (!t) return Vec3(0.0);
  Vec3 local(0.0);
  if (t->sagittal == messages::Sagittal::forward) local.x = 1;
  if (t->sagittal == messages::Sagittal::backward) local.x = -1;
  if (t->horizontal == messages::Horizontal::left) local.y = 1;
  if (t->horizontal == messages::Horizontal::right) local.y = -1;
  if (glm::length(local) < 1e-12) return Vec3(0.0);
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  // The sagittal part a step length, the side part a side step's (side_steps.cpp).
  local = glm::normalize(local);
  local.x *= step_length_;
  local.y *= options_.side_fraction * leg_length_;
  return flat(stance * local) * factor;
}

const messages::DirectionSign* ProgressionProcessor::sign_at(std::size_t k) const {
  return k < signs_.size() ? signs_[k] : nullptr;
}

std::vector<messages::GeneratedContact> ProgressionProcessor::due_contacts(const Rational& t) {
  // §6.1 "generates contact instructions for the monitor in advance": each at the start of
  // the last support sign that begins before it (so §2.4's two contacts for the right foot go
  // out at time 0, with the first instruction).
  if (issued_.size() != plan_.contacts.size()) issued_.assign(plan_.contacts.size(), false);
  std::vector<messages::GeneratedContact> out;
  for (std::size_t i = 0; i < plan_.contacts.size(); ++i) {
    const auto& c = plan_.contacts[i];
    Rational issue(0);
    for (const auto& sg : plan_.signs) {
      if (sg.start < c.at) issue = sg.start;
    }
    if (!issued_[i] && issue <= t) {
      issued_[i] = true;
      out.push_back(c);
    }
  }
  return out;
}

bool ProgressionProcessor::supported_at(const Rational& t) const {
  for (const auto& sg : plan_.signs) {
    if (sg.start <= t && t < sg.end) return true;
  }
  return false;
}

std::optional<Rational> ProgressionProcessor::next_support_start(const Rational& t) const {
  for (const auto& sg : plan_.signs) {
    if (sg.start >= t) return sg.start;
  }
  return std::nullopt;
}

messages::CycleReport ProgressionProcessor::begin_cycle(const messages::BeginCycle& b) {
  messages::CycleReport report;
  now_ = b.time;
  // §6: "each substream of a concurrency has an associated program counter with the same
  // semantics as that of a joint processor".
  for (std::size_t i = 0; i < counters_.size(); ++i) {
    auto& c = *counters_[i];
    if (!opened_[i]) {
      if (starts_[i] > b.time) continue;
      opened_[i] = true;
    } else if (b.elapsed > kZero && !c.dormant()) {
      c.advance(b.elapsed);
    }
    const JointName agent = agent_joint(stream_.instructions[i].agent);
    for (const messages::Instruction* in : c.fetch()) {
      report.events.push_back(
          {messages::InstructionEvent::Kind::started, next_id_++, agent, text_of(*in), "", {}, 0});
    }
  }
  // The next time the processor needs a cycle boundary: an instruction's start or end, a
  // counter's delay, a generated contact, the end of a swing.
  std::vector<Rational> times;
  for (const auto& s : starts_) times.push_back(s);
  for (const auto& sg : plan_.signs) times.push_back(sg.end);
  for (const auto& [i, t] : whole_body_) times.push_back(t + messages::duration_of(*i));
  for (const auto& pv : pivots_) times.push_back(pv.start + pv.sign->duration);
  for (const auto& h : hip_twists_) times.push_back(h.start + messages::duration_of(*h.sign));
  for (const auto& c : plan_.contacts) times.push_back(c.at);
  for (const auto& s : plan_.swings) times.push_back(s.swing_end);
  position_times(times);  // §6.1 shapes of the position kind (shape_positions.cpp)
  for (const auto& t : times) {
    if (t > b.time && (!report.shortest_delay || t - b.time < *report.shortest_delay))
      report.shortest_delay = t - b.time;
  }
  for (std::size_t i = 0; i < counters_.size(); ++i) {
    const auto d = opened_[i] ? counters_[i]->shortest_delay() : std::nullopt;
    if (d && (!report.shortest_delay || *d < *report.shortest_delay)) report.shortest_delay = d;
  }
  report.dormant = dormant();
  return report;
}

bool ProgressionProcessor::dormant() const {
  for (std::size_t i = 0; i < counters_.size(); ++i) {
    if (!opened_[i] || !counters_[i]->dormant()) return false;
  }
  return true;
}

messages::ProgressReport ProgressionProcessor::progress(const messages::Progress& p,
                                                        actors::BodyPort& port) {
  measure(port);
  messages::ProgressReport report;
  const Rational t = p.time;
  const Rational t1 = p.time + p.interval;
  free_feet(port);
  lay_shapes(t, port);
  check_positions(t, report.events);  // §6.1 position shapes (shape_positions.cpp)
  adopt_turns(t, port);
  // Landings and lift-offs due now.
  for (auto it = swinging_.begin(); it != swinging_.end();) {
    if (it->second.end > t) {
      ++it;
      continue;
    }
    Foot& f = feet_[it->first];
    if (it->second.lands) {
      f.planted = true;
      f.spot = it->second.p1;
      f.frame = body::rotation_about(Vec3(0, 0, 1), it->second.yaw) * it->second.f1;
      f.rise = it->second.rise;
      f.crossed = it->second.cross;
      steer_.reset();
    }
    it = swinging_.erase(it);
  }
  if (flight_ && flight_->land <= t) {
    for (const auto& s : plan_.swings) {
      if (s.kind != Between::jump || s.land != flight_->land) continue;
      feet_[s.joint].planted = true;
      feet_[s.joint].spot += flight_->travel;  // a travelling jump lands on the new spot
      if (const auto l = flight_->feet.find(s.joint); l != flight_->feet.end())
        feet_[s.joint].rise = l->second.rise;  // on the balls of the feet (jumps.cpp)
    }
    flight_.reset();
  }
  if (swing_begun_.size() != plan_.swings.size()) swing_begun_.assign(plan_.swings.size(), false);
  // The active support sign (the latest begun), interpreted when it begins.
  std::optional<std::size_t> k;
  for (std::size_t i = 0; i < plan_.signs.size(); ++i) {
    if (plan_.signs[i].start <= t && t < plan_.signs[i].end) k = i;
  }
  if (!k) active_.reset();
  if (k && (!active_ || active_->sign != *k)) begin_sign(*k, port);
  // §6: in advance, the swings the active sign implies and the instructions passed on.
  dispatch_swings(t, port, report.dispatches);
  pass_on_due(t1, report.dispatches);
  for (std::size_t i = 0; i < plan_.swings.size(); ++i) {
    if (!swing_begun_[i] && plan_.swings[i].lift <= t) {
      swing_begun_[i] = true;
      begin_swing(plan_.swings[i], port);
    }
  }
  turn(t, p.interval, port);
  pivot(t, p.interval, port);
  twist_hips(t, p.interval, port, report.events);
  follow_path(t, t1, port);
  update_levels(t, t1);
  std::vector<messages::GeneratedContact> kneel_contacts;
  if (kneel(t, t1, port, kneel_contacts)) {
    // A kneel (kneel.cpp) moves the body this cycle.
  } else if (flight_ && flight_->lift <= t) {
    const double tau = std::max(0.0, seconds(t1 - flight_->lift));
    const double flight = seconds(flight_->land - flight_->lift);
    const double done = flight > 0 ? std::min(tau, flight) / flight : 1.0;
    const double z = flight_->z0 + (flight_->z1 - flight_->z0) * done +
                     0.5 * options_.gravity * std::min(tau, flight) * std::max(0.0, flight - tau);
    settle(t1, flight_->c + done * flight_->travel, JointName::center_hip, z, port);
    fly_feet(done, port);
  } else if (active_) {
    const auto& a = *active_;
    const double f = std::clamp(to_double((t1 - a.start) / (a.end - a.start)), 0.0, 1.0);
    const double theta = a.theta0 + (a.theta1 - a.theta0) * f;
    const double w = std::abs(a.s1 - a.s0) > 1e-12 ? (std::sin(theta) - a.s0) / (a.s1 - a.s0) : f;
    settle(t1, a.c0 + w * (a.c1 - a.c0), feet_[a.joint].leg.hip, a.z_offset * (1 - f), port);
    pivot_under_path(t1, port);  // a turn taken by a step under a shape path (turns.cpp)
  } else if (assume_position(t, t1, port, report.events)) {
    // §6.1 a whole-body shape of the position kind moved the body (shape_positions.cpp).
  } else if (!swinging_.empty()) {
    place_feet(t1, port);
  }
  hold_feet(port);
  report.contacts = due_contacts(t);
  report.contacts.insert(report.contacts.end(), position_contacts_.begin(),
                         position_contacts_.end());
  position_contacts_.clear();
  report.contacts.insert(report.contacts.end(), kneel_contacts.begin(), kneel_contacts.end());
  now_ = t1;
  return report;
}

messages::NetworkMessage ProgressionProcessor::handle(const messages::NetworkMessage& in,
                                                      actors::BodyPort& inner) {
  // The feet's forbidden registers go out only when a primitive needs them or the message is
  // answered, and only where they changed (actors/forbid_buffer.hpp).
  actors::ForbidBuffer port(inner, forbidden_sent_);
  messages::NetworkMessage out = messages::Stop{};
  if (const auto* s = std::get_if<messages::ProgressionStart>(&in)) out = start(*s, port);
  if (const auto* b = std::get_if<messages::BeginCycle>(&in)) out = begin_cycle(*b);
  if (const auto* p = std::get_if<messages::Progress>(&in)) out = progress(*p, port);
  if (const auto* b = std::get_if<messages::Balance>(&in)) out = balance(*b, port);
  port.flush();
  return out;
}

void ProgressionProcessor::run(actors::Router& router) {
  actors::MessageBodyPort port(router, id(), messages::kMonitor);
  for (;;) {
    actors::Letter in = router.take(id(), messages::kMonitor);
    if (std::holds_alternative<messages::Stop>(in->message)) return;
    port.set_context(*in);
    // The reply goes back in the request's own letter, in the same conversation.
    actors::fill(in->message, handle(in->message, port));
    in->to = in->from;
    in->from = id();
    router.send(std::move(in));
  }
}

}  // namespace labansim::progression

#include "actors/contact_achievement.hpp"

#include "actors/contact_achievement_slide.hpp"
#include "actors/contact_facing.hpp"
#include "actors/contact_facing_search.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::actors {

using body::Vec3;
using messages::Rational;

Difference difference_of(const Vec3& mine, const Vec3& other) {
  const Vec3 d = other - mine;
  return {d, glm::length(d)};
}

double distance_influence(double initial_distance, double current_distance, double lower_limit,
                          double minimum) {
  // §5.2.2 step 2.
  const double starting = std::abs(initial_distance - lower_limit);
  const double current = std::abs(current_distance - lower_limit);
  if (starting <= 1e-12) return 1.0;  // our choice: already in relation when first encountered
  return std::max(1.0 - std::min(current / starting, 1.0), minimum);
}

double time_influence(const Rational& duration_remaining, const Rational& duration_interval) {
  // §5.2.2 step 3.
  if (duration_interval <= Rational(0)) return 1.0;
  const double t = 1.0 - boost::rational_cast<double>(duration_remaining / duration_interval);
  return std::clamp(t, 0.0, 1.0);
}

double combined_influence(double distance_influence, double time_influence) {
  // §5.2.2 step 4: "associating half of the resulting weight with each contact".
  return distance_influence * time_influence * 0.5;
}

Vec3 contact_displacement(const Vec3& difference, double current_distance, double lower_limit,
                          double influence) {
  // §5.2.2 step 5.
  if (current_distance <= 1e-15) return Vec3(0.0);
  return difference * ((current_distance - lower_limit) / current_distance) * influence;
}

Vec3 contact_point(BodyPort& port, const messages::VirtualContact& contact) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&contact.source);
  if (b == nullptr) return contact.point;
  const auto ends = body::anatomical_ends(b->which);
  return port.position(ends.proximal) + port.cross(b->which) * contact.point;
}

bool free_on_sphere(const messages::VirtualContact& contact) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&contact.source);
  return b != nullptr && b->using_sphere &&
         contact.location == messages::VirtualContact::Location::sliding && !contact.direction;
}

Vec3 sphere_point_toward(const body::Sphere& sphere, const Vec3& origin, const body::Mat3& cross,
                         const Vec3& toward) {
  const Vec3 centre = origin + cross * sphere.origin;
  const Vec3 d = toward - centre;
  const double length = glm::length(d);
  if (length < 1e-12) return centre;
  return centre + d * (sphere.radius / length);
}

bool slides_on_segment(const messages::VirtualContact& contact) {
  return std::holds_alternative<messages::VirtualContact::BodySource>(contact.source) &&
         contact.location == messages::VirtualContact::Location::sliding && contact.direction;
}

void move_contact_point(BodyPort& port, body::JointName joint, const ContactChain& chain,
                        const messages::VirtualContact& contact, const Vec3& target,
                        StepReport& report) {
  // §5.2.2: "as if the joint itself were situated at the virtual contact point": from the
  // near fixed end; what that MOVE leaves, from the whole augmented scope (contact_chain).
  int moves = 6;
  double last = std::numeric_limits<double>::infinity();
  for (int k = 0; k < moves; ++k) {
    const Vec3 residual = target - contact_point(port, contact);
    const double r = glm::length(residual);
    if (r < 1e-11 || r > last * 0.999) break;
    last = r;
    const Vec3 goal = port.position(joint) + residual;
    body::PrimitiveResult result = port.move(joint, goal, chain.near);
    const bool out_of_reach =
        std::any_of(result.limits.begin(), result.limits.end(),
                    [](const body::LimitHit& h) { return h.kind == body::LimitKind::reach; });
    if (out_of_reach && !result.refused && chain.whole != chain.near) {
      // Out of the near chain's reach: the whole chain goes on from where it left the joint.
      // With the torso leaning the segment turns more with each MOVE, so the point approaches
      // more slowly: more MOVEs (our choice).
      result = port.move(joint, goal, chain.whole);
      moves = kLongChainMoves;
    }
    report.add(result);
  }
}

namespace {

// Touch and support blocks a limit still cuts short after the face-and-move rounds: the turn
// the limits admit nearest the goal (contact_facing_search) and the MOVE that puts the point
// back, together (docs/contacts.md, "Facing beyond the limits"). Our choice, the paper being
// silent: trials of a first turn by each of these fractions, then whole turns, each followed by
// the MOVE; the best round of all is kept when the point stays on its target.
constexpr double kTrialFractions[] = {1.0, 0.5, 0.25};
constexpr int kTrialRounds = 4;
// The point counts as on its target within this (m, the rounds' own criterion) or as near as
// the rounds left it, whichever is larger.
constexpr double kPointHeld = 1e-5;
// A trial must gain this much (radians: 0.01 deg) over the rounds to be kept.
constexpr double kTrialGain = 0.01 * 3.14159265358979323846 / 180.0;

// `rounds` rounds of the facing with the search (the first by `fraction`), each followed by the
// MOVE of the point to `target`; `each` sees the angle left and the point's distance from its
// target after each round. Returns the last limit the facing met.
template <typename Each>
std::optional<body::LimitHit> trial_rounds(BodyPort& port, body::JointName joint,
                                           body::JointName fixed_end, const ContactChain& chain,
                                           const messages::VirtualContact& own, const Vec3& goal,
                                           const Vec3& target, double fraction, int rounds,
                                           StepReport& report, Each each) {
  std::optional<body::LimitHit> limit;
  for (int k = 0; k < rounds; ++k) {
    const std::size_t before = report.limits.size();
    face_contact(port, own, fixed_end, goal, k == 0 ? fraction : 1.0, true, true, report);
    if (report.limits.size() > before) limit = report.limits.back();
    move_contact_point(port, joint, chain, own, target, report);
    each(k, body::angle_between(*contact_direction(port, own), goal),
         glm::length(contact_point(port, own) - target));
  }
  return limit;
}

// The trials from the pose the rounds left, each taken back (restore_chain); the best one
// carried out again, or nothing when none keeps the point and gains on the angle.
void face_with_point(BodyPort& port, body::JointName joint, body::JointName fixed_end,
                     const ContactChain& chain, const messages::VirtualContact& own,
                     const Vec3& goal, const Vec3& target, StepReport& report,
                     messages::ContactProgress& out) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&own.source);
  const auto direction = contact_direction(port, own);
  if (b == nullptr || !direction) return;
  const ChainPose saved = save_chain(port, chain.whole, b->which);
  if (saved.crosses.empty()) return;
  const double left = body::angle_between(*direction, goal);
  const double allowed = std::max(glm::length(contact_point(port, own) - target), kPointHeld);
  double best_left = left - kTrialGain;
  int best_f = -1, best_k = -1;
  StepReport scratch;
  for (int f = 0; f < static_cast<int>(std::size(kTrialFractions)); ++f) {
    if (f > 0) restore_chain(port, saved, scratch);
    trial_rounds(port, joint, fixed_end, chain, own, goal, target, kTrialFractions[f], kTrialRounds,
                 scratch, [&](int k, double angle, double off) {
                   if (off <= allowed && angle < best_left)
                     best_left = angle, best_f = f, best_k = k;
                 });
  }
  restore_chain(port, saved, scratch);
  if (best_f < 0) return;
  const auto limit =
      trial_rounds(port, joint, fixed_end, chain, own, goal, target, kTrialFractions[best_f],
                   best_k + 1, report, [](int, double, double) {});
  out.facing_left = body::angle_between(*contact_direction(port, own), goal);
  out.facing_limit = limit;
}

}  // namespace

messages::ContactProgress contact_step(BodyPort& port, body::JointName joint,
                                       body::JointName fixed_end, const ContactChain& chain,
                                       const messages::AttachContact& a, const ContactCycle& c,
                                       StepReport& report, bool apply) {
  messages::ContactProgress out;
  out.block = a.block;
  out.place = a.place;
  // The place as this cycle uses it: a place free on its sphere (§5.2) takes the sphere's point
  // nearest the other place, held on the segment for this cycle's moves.
  messages::VirtualContact own = a.contact;
  Vec3 mine = contact_point(port, own);
  const bool free = free_on_sphere(own);
  const auto* src = std::get_if<messages::VirtualContact::BodySource>(&own.source);
  const Vec3 origin = src ? port.position(body::anatomical_ends(src->which).proximal) : Vec3(0.0);
  const body::Mat3 cross = src ? port.cross(src->which) : body::Mat3(1.0);
  const body::Sphere* sphere = nullptr;
  if (free && *src->using_sphere < port.segment(src->which).surface.size())
    sphere = &port.segment(src->which).surface[*src->using_sphere];
  const Vec3 from = sphere ? origin + cross * sphere->origin : mine;
  // §5.2 a sliding active body place after the contact time: the point of its segment's
  // surface nearest the other place (docs/contacts.md, "Sliding active places"); the facing
  // keeps turning the sign's own direction, so the segment keeps its orientation.
  const bool slide = src != nullptr && slides_on_segment(own) && c.end > a.at;
  const messages::VirtualContact facing_place = a.contact;
  messages::ContactPoint other;
  auto slide_now = [&] {
    const Vec3 o = port.position(body::anatomical_ends(src->which).proximal);
    const body::Mat3 x = port.cross(src->which);
    mine = slide_on_spheres(port.segment(src->which).surface, o, x, contact_point(port, a.contact),
                            [&](const Vec3& p) {
                              return port.contact_point({a.block, a.place, p}).point;
                            });
    own.point = glm::transpose(x) * (mine - o);
    other = port.contact_point({a.block, a.place, mine});
  };
  if (slide) {
    slide_now();
  } else {
    other = port.contact_point({a.block, a.place, from});
  }
  if (sphere) {
    mine = sphere_point_toward(*sphere, origin, cross, other.point);
    own.point = glm::transpose(cross) * (mine - origin);
  }
  // §5.2.1 the facing that aligns the contact directions, before step 1 ("The facing
  // instructions will insure that the actual contact directions line up").
  const auto my_direction = contact_direction(port, slide ? facing_place : own);
  std::optional<Vec3> goal;
  const double facing = c.turn ? 1.0 : facing_fraction(c.end, c.interval, a.at);
  // With the whole facing due: what it leaves and the last limit its primitives meet, for the
  // monitor's report (§5.2.1: a facing the limits cut short is said; docs/contacts.md).
  // A relate block's facing looks for the orientation the limits admit nearest its goal when a
  // limit stops it (nothing moves the point after it); the other kinds' facing alternates with
  // the MOVEs of the point, and passes on what the limits leave (docs/contacts.md, "Facing
  // beyond the limits").
  const bool search = a.addressing;
  auto face = [&](double fraction, bool transmit) {
    const std::size_t before = report.limits.size();
    const double left = face_contact(port, slide ? facing_place : own, fixed_end, *goal, fraction,
                                     transmit, search, report);
    if (fraction < 1.0) return left;
    out.facing_left = left;
    if (report.limits.size() > before) out.facing_limit = report.limits.back();
    return left;
  };
  if (apply && other.direction && my_direction) {
    goal = other.addressing ? -*other.direction
                            : facing_goal(*my_direction, *other.direction, other.last);
    face(facing, false);
    if (slide) {
      slide_now();  // the segment turned: its nearest point again
    } else {
      mine = contact_point(port, own);
    }
  }
  const Difference d = difference_of(mine, other.point);  // step 1
  // The distance aimed at: the lower limit (§5.2.2 step 5), or for a relate block, which
  // holds anywhere within its limits, the nearest distance within them (our choice).
  const double aim =
      a.addressing ? std::clamp(d.distance, a.lower_limit, a.upper_limit) : a.lower_limit;
  out.difference_vector = d.vector;
  out.current_distance = d.distance;
  double influence = 0;
  if (c.end <= a.at) {
    if (c.generated_remaining && *c.generated_remaining > Rational(0)) {
      // §5.2.1: the generated instruction moves the point to the other's lower-limit point.
      influence = std::min(1.0, boost::rational_cast<double>(c.interval / *c.generated_remaining));
      if (!other.last) influence *= 0.5;
    } else {
      const double di = distance_influence(a.initial_distance, d.distance, aim);
      const double ti = time_influence(a.at - c.end, a.duration_interval);
      influence = combined_influence(di, ti);  // steps 2-4
    }
    // §5.2.2: in the last cycle the processor moving last has influence 1; the first, 1/2
    // (our choice: "each delegate joint processor is responsible for achieving half").
    if (c.end == a.at) influence = other.last ? 1.0 : 0.5;
  } else {
    influence = other.last ? 1.0 : 0.5;  // §5.2.3 maintenance
  }
  // A further round: the whole relation, half of it each when the other moves in the same
  // round (two figures' places, docs/contacts.md "Two figures").
  if (c.turn) influence = other.last ? 1.0 : 0.5;
  out.influence = influence;
  out.displacement = contact_displacement(d.vector, d.distance, aim, influence);  // 5
  const Vec3 target = mine + out.displacement;
  if (apply && glm::length(out.displacement) > 0)
    move_contact_point(port, joint, chain, own, target, report);
  // Moving the point turns the segment with the arm: with the whole facing due, face and move
  // again until both hold (at most kFacingRounds times; docs/contacts.md).
  // A relate block within its limits has no displacement: its point is not held (relate keeps
  // its distance), so the facing alone turns the segment (moving the point back turned it away).
  const bool hold = !(search && glm::length(out.displacement) == 0.0);
  for (int k = 0; goal && facing >= 1.0 && k < kFacingRounds; ++k) {
    const double left = face(1.0, true);
    if (hold) move_contact_point(port, joint, chain, own, target, report);
    const double off = hold ? glm::length(contact_point(port, own) - target) : 0.0;
    if (left < kFacingTolerance * 0.1 && off < 1e-5) break;
  }
  // A touch or support a limit still cuts short: the facing and the point at once (not for a
  // place that slides after the contact, this one or the other: its point is found on the
  // surface again each cycle).
  if (apply && goal && facing >= 1.0 && hold && !a.addressing && !slides_on_segment(a.contact) &&
      !a.other_slides && other.last &&
      body::angle_between(*contact_direction(port, own), *goal) > kFacingTolerance)
    face_with_point(port, joint, fixed_end, chain, own, *goal, target, report, out);
  // A sliding point moved with the whole influence: the segment's surface nearest the other
  // place is found again and moved onto it while they are apart (the segment turned with the
  // moves, so another part of it may now be nearest, or inside; docs/contacts.md).
  for (int k = 0; apply && slide && influence >= 1.0 && k < kSlideMoves; ++k) {
    slide_now();
    if (glm::length(other.point - mine) < 1e-7) break;
    move_contact_point(port, joint, chain, own, other.point, report);
  }
  return out;
}

}  // namespace labansim::actors

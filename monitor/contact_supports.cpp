// ContactProcessor, part 2: the support contacts the progression processor generates (§5.2,
// §6.1), and what balance, the priorities and the frames read of the blocks (§6.2, §5.1).
#include <algorithm>
#include <set>

#include "monitor/contact_processor.hpp"
#include "monitor/monitor.hpp"

namespace labansim::monitor {

using body::Vec3;
using messages::Rational;
using messages::VirtualContact;

namespace {

// The segment below a support joint (for an ankle, its foot).
std::optional<body::SegmentName> segment_below(body::JointName j) {
  for (auto candidate : body::segments_at(j)) {
    if (body::anatomical_ends(candidate).proximal == j) return candidate;
  }
  return std::nullopt;
}

}  // namespace

void ContactProcessor::assimilate(const messages::GeneratedContact& g) {
  if (g.action == messages::GeneratedContact::Action::release) {
    for (State& s : states_) {
      if (s.generated_support && !s.finished &&
          std::get<VirtualContact::BodySource>(s.c.block.place_1.source).which ==
              segment_below(g.joint) &&
          s.c.block.until && *s.c.block.until > g.at) {
        s.c.block.until = std::max(g.at, s.c.block.at);
      }
    }
    return;
  }
  State s;
  s.generated_support = true;
  s.owner = true;
  s.part = g.part;
  auto& b = s.c.block;
  b.id = next_id_++;
  b.kind = messages::BlockKind::support;
  b.at = g.at;
  b.until = std::max(horizon_, g.at);  // until a release
  b.weight = 0.0;
  const auto below = segment_below(g.joint);
  if (!below) return;
  const body::SegmentName seg = *below;
  b.place_1.source = VirtualContact::BodySource{figure_, seg, std::nullopt};
  b.place_2.source = VirtualContact::ObjectSource{0};
  b.place_2.location = VirtualContact::Location::sliding;
  b.role = messages::ContactBlock::Role::passive;
  s.c.figure_1 = figure_;
  s.c.name_1 = std::string(body::name(seg));
  s.c.name_2 = "the floor";
  states_.push_back(std::move(s));
}

std::vector<messages::SupportPoint> ContactProcessor::supports() const {
  std::vector<messages::SupportPoint> out;
  for (const State& s : states_) {
    const auto& b = s.c.block;
    if (b.kind != messages::BlockKind::support || !s.judged || s.finished || !s.made) continue;
    const auto& src = std::get<VirtualContact::BodySource>(b.place_1.source);
    const auto joint = body::anatomical_ends(src.which).proximal;
    out.push_back({joint, s.held.value_or(Vec3(0.0))});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.joint < b.joint; });
  return out;
}

std::vector<body::JointName> ContactProcessor::passive_points() const {
  std::set<body::JointName> out;
  for (const State& s : states_) {
    const auto& b = s.c.block;
    if (s.finished || b.role != messages::ContactBlock::Role::passive) continue;
    if (!(s.c.figure_2 && *s.c.figure_2 == figure_)) continue;
    if (now_ < (s.c.sign_1 ? s.c.sign_1->start : b.at - lead_)) continue;
    if (s.passive_joint) out.insert(*s.passive_joint);
  }
  return {out.begin(), out.end()};
}

std::vector<body::JointName> ContactProcessor::delegated_processors() const {
  std::set<body::JointName> out;
  for (const State& s : states_) {
    const auto& b = s.c.block;
    if (s.finished) continue;
    if (now_ < (s.c.sign_1 ? s.c.sign_1->start : b.at - lead_)) continue;
    if (s.mine_1 && b.delegate_1) out.insert(*b.delegate_1);
    if (s.mine_2 && b.delegate_2) out.insert(*b.delegate_2);
  }
  return {out.begin(), out.end()};
}

std::vector<std::string> ContactProcessor::active_contacts() const {
  std::vector<std::string> out;
  for (const State& s : states_) {
    if (in_force(s)) out.push_back(s.c.name_1 + " - " + s.c.name_2);
  }
  return out;
}

std::vector<double> weight_shares(const std::vector<Vec3>& supports, const Vec3& c) {
  std::vector<double> share(supports.size(), 0.0);
  auto flat = [](const Vec3& v) { return Vec3(v.x, v.y, 0.0); };
  if (supports.size() == 1) {
    share[0] = 1.0;
  } else if (supports.size() == 2) {
    // The lever rule along the line of the two supports (the projection of the centre of
    // gravity onto it, clamped to the segment between them).
    const Vec3 d = flat(supports[1] - supports[0]);
    const double len2 = glm::dot(d, d);
    const double t =
        len2 < 1e-12 ? 0.5 : std::clamp(glm::dot(flat(c - supports[0]), d) / len2, 0.0, 1.0);
    share = {1.0 - t, t};
  } else if (supports.size() > 2) {
    // Three or more: in inverse proportion to the horizontal distance from the projection.
    double sum = 0;
    for (std::size_t i = 0; i < supports.size(); ++i) {
      share[i] = 1.0 / std::max(glm::length(flat(supports[i] - c)), 1e-3);
      sum += share[i];
    }
    for (double& x : share) x /= sum;
  }
  return share;
}

void ContactProcessor::weigh(Monitor& m, std::vector<messages::SupportPoint> progression) {
  progression_ = std::move(progression);
  bear_weight(m);
}

void ContactProcessor::bear_weight(Monitor& m) {
  // §5.2 "support contacts indicate the weight they currently bear, since the monitor obtains
  // this information when computing the body center of gravity": the body's weight (newtons)
  // shared among the supports in force (docs/contacts.md: the paper gives no rule): the
  // progression processor's supporting feet and the score's support blocks.
  std::vector<State*> in;
  std::vector<Vec3> at;
  std::set<std::string> named;
  for (State& s : states_) {
    auto& b = s.c.block;
    if (b.kind != messages::BlockKind::support) continue;
    b.weight = 0.0;
    if (!in_force(s) || s.finished) continue;  // a released support bears nothing
    in.push_back(&s);
    at.push_back(points_now(m, s, Room::Moment::settled).first);
    named.insert(s.c.name_1 + " - " + s.c.name_2);
  }
  // The feet of the ledger, one place each at the centre of its support points (the ledger's
  // points are in joint order); a foot a support block in force already names with the floor
  // is that block's (our choice: one place for one foot on the floor).
  std::vector<std::pair<std::string, Vec3>> feet;
  std::vector<int> count;
  std::optional<body::SegmentName> last;  // the ledger's points come foot by foot
  bool skip = false;
  for (const auto& sp : progression_) {
    const auto seg = segment_below(sp.joint);
    if (!seg) continue;
    if (seg != last) {
      last = seg;
      std::string key = m.figure() + " " + std::string(body::name(*seg)) + " - the floor";
      skip = named.contains(key);
      if (!skip) {
        feet.emplace_back(std::move(key), Vec3(0.0));
        count.push_back(0);
      }
    }
    if (skip) continue;
    feet.back().second += sp.point;
    ++count.back();
  }
  std::vector<Vec3> places;
  for (std::size_t i = 0; i < feet.size(); ++i)
    places.push_back(feet[i].second / static_cast<double>(count[i]));
  places.insert(places.end(), at.begin(), at.end());
  feet_weights_.clear();
  if (places.empty()) return;
  const double total = m.data_base().total_mass() * kGravity;
  const std::vector<double> share = weight_shares(places, m.data_base().center_of_gravity());
  for (std::size_t i = 0; i < feet.size(); ++i)
    feet_weights_.emplace_back(feet[i].first, total * share[i]);
  for (std::size_t i = 0; i < in.size(); ++i)
    in[i]->c.block.weight = total * share[feet.size() + i];
}

std::vector<std::pair<std::string, double>> ContactProcessor::weights() const {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& w : feet_weights_) {
    if (w.second > 0.0) out.push_back(w);
  }
  for (const State& s : states_) {
    const auto& b = s.c.block;
    if (b.kind != messages::BlockKind::support || !b.weight || !(*b.weight > 0.0)) continue;
    // Blocks of the same two places (a surround's three, two signs in force) are summed under
    // one name, so that the frames' object has each key once (docs/contacts.md).
    const std::string pair = s.c.name_1 + " - " + s.c.name_2;
    const auto it =
        std::find_if(out.begin(), out.end(), [&](const auto& w) { return w.first == pair; });
    if (it != out.end()) {
      it->second += *b.weight;
    } else {
      out.emplace_back(pair, *b.weight);
    }
  }
  return out;
}

std::vector<messages::ContactBlock> ContactProcessor::blocks() const {
  std::vector<messages::ContactBlock> out;
  for (const State& s : states_) out.push_back(s.c.block);
  return out;
}

}  // namespace labansim::monitor

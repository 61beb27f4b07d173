#include "random_program.hpp"

#include <bit>
#include <cmath>
#include <random>
#include <string>

namespace labansim::notation::testing {
namespace {

namespace m = labansim::messages;

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  m::Program program() {
    m::Program p;
    if (coin()) p.settings.seconds_per_time_unit = rational();
    if (coin()) p.settings.frame_rate = rational();
    if (coin()) p.settings.convention = pick<m::CoordinateConvention>(2);
    const auto n = below(4);
    for (std::uint64_t i = 0; i < n; ++i) p.figures.push_back(figure());
    // Auxiliary objects (a bar or a box each).
    const auto k = below(3);
    for (std::uint64_t i = 0; i < k; ++i) {
      m::ObjectDeclaration o;
      o.name = text();
      auto vec = [&] { return m::Vector{real(), real(), real()}; };
      if (coin()) {
        m::BarObject bar;
        bar.from = vec();
        bar.to = vec();
        bar.radius = real();
        o.shape = bar;
      } else {
        m::BoxObject box;
        box.centre = vec();
        box.size = vec();
        o.shape = box;
      }
      p.objects.push_back(std::move(o));
    }
    return p;
  }

 private:
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }
  bool coin() { return below(2) == 0; }
  template <class E>
  E pick(std::uint64_t n) {
    return static_cast<E>(below(n));
  }

  m::Rational rational() {
    switch (below(4)) {
      case 0:
        return m::Rational(static_cast<std::int64_t>(below(5)));
      case 1:
        return m::Rational(static_cast<std::int64_t>(below(8)),
                           static_cast<std::int64_t>(1 + below(8)));
      case 2:
        return m::Rational(static_cast<std::int64_t>(below(m::kLiteralBound + 1)));
      default:
        return m::Rational(static_cast<std::int64_t>(below(m::kLiteralBound + 1)),
                           static_cast<std::int64_t>(1 + below(m::kLiteralBound)));
    }
  }

  double real() {
    switch (below(4)) {
      case 0:
        return static_cast<double>(static_cast<std::int64_t>(below(21)) - 10);
      case 1:
        return (static_cast<double>(below(2000001)) - 1e6) / 1000.0;
      case 2: {
        const double v = std::bit_cast<double>(rng_());
        return std::isfinite(v) ? v : 0.5;
      }
      default:
        return -0.0;
    }
  }

  std::string name() {
    static const char* names[] = {"walker", "a", "B_2", "left", "figure", "x-y", "_", "dancer"};
    std::string s = names[below(8)];
    if (coin()) s += std::to_string(below(100));
    return s;
  }

  std::string text() {
    static const char chars[] = "abc XYZ 09 \"\\#{}(),.-_/é";
    std::string s;
    const auto n = below(12);
    for (std::uint64_t i = 0; i < n; ++i) s += chars[below(sizeof chars - 1)];
    return s;
  }

  body::JointName joint() { return body::joint_at(static_cast<int>(below(body::kJointCount))); }

  m::CoordinateTriple triple() {
    return {pick<m::Horizontal>(3), pick<m::Level>(3), pick<m::Sagittal>(3)};
  }

  m::Segment segment() { return {joint(), joint()}; }
  m::Surface surface() { return {segment(), rational(), rational()}; }

  m::DirectionDescription direction() {
    if (below(3) != 0) return triple();
    m::ModifiedCoordinateTriple mct;
    if (coin()) mct.head = triple();
    const auto n = below(4);
    for (std::uint64_t i = 0; i < n; ++i) {
      if (coin()) {
        mct.tail.emplace_back(m::AngularModifier{rational(), triple()});
      } else {
        mct.tail.emplace_back(m::BendStretch{{pick<m::BendStretchKind>(4), rational()}, surface()});
      }
    }
    return mct;
  }

  m::OrientationDesc orientation() {
    switch (below(4)) {
      case 0:
        return m::SpaceOrientation{direction(), direction()};
      case 1:
        return m::BodyOrientation{joint(), joint()};
      case 2:
        return m::PerpendicularOrientation{surface()};
      default:
        return m::LineOfDirection{coin()};
    }
  }

  m::PlacementModifier placement() {
    m::PlacementModifier p;
    switch (below(5)) {
      case 0:
        p.origin = m::InternalOrigin{joint()};
        break;
      case 1:
        p.origin = m::InternalOrigin{surface()};
        break;
      case 2:
        p.origin = m::InternalOrigin{m::WholeBody{}};
        break;
      case 3:
        p.origin = m::ExternalOrigin{direction()};
        break;
      default:
        p.origin = m::ExternalOrigin{m::WholeRoom{}};
    }
    if (coin()) p.orientation.right_left = orientation();
    if (coin()) p.orientation.low_high = orientation();
    if (coin()) p.orientation.backward_forward = orientation();
    return p;
  }

  std::optional<m::PlacementModifier> maybe_placement() {
    if (coin()) return std::nullopt;
    return placement();
  }

  std::vector<m::JointOrSurface> parts() {
    std::vector<m::JointOrSurface> out;
    const auto n = below(3);
    for (std::uint64_t i = 0; i < n; ++i) {
      if (coin()) {
        out.emplace_back(joint());
      } else {
        out.emplace_back(surface());
      }
    }
    return out;
  }

  m::IntermediateJoints intermediate() {
    m::IntermediateJoints ij;
    ij.delay = rational();
    auto maybe_triple = [&]() -> std::optional<m::CoordinateTriple> {
      if (coin()) return std::nullopt;
      return triple();
    };
    switch (below(5)) {
      case 0:
        ij.kind = m::Leading{parts()};
        break;
      case 1:
        ij.kind = m::Following{parts()};
        break;
      case 2:
        ij.kind = m::Outward{maybe_triple()};
        break;
      case 3:
        ij.kind = m::Inward{maybe_triple()};
        break;
      default:
        ij.kind = m::Guidance{surface()};
    }
    return ij;
  }

  m::DirectionSign direction_sign() {
    m::DirectionSign d;
    d.duration = rational();
    d.direction = direction();
    d.proximal_joint = joint();
    d.kind = pick<m::DescriptionKind>(2);
    if (coin()) d.modifiers.placement = placement();
    for (auto n = below(3); n > 0; --n) {
      d.modifiers.deviations.push_back({rational(), direction(), pick<m::Degree>(3)});
    }
    for (auto n = below(3); n > 0; --n) {
      m::Inclusion inc{rational(), {}, pick<m::Degree>(3)};
      for (auto k = below(4); k > 0; --k) inc.part_list.push_back(joint());
      d.modifiers.inclusions.push_back(inc);
    }
    for (auto n = below(3); n > 0; --n) d.modifiers.intermediate_joints.push_back(intermediate());
    return d;
  }

  m::Instruction instruction() {
    switch (below(5)) {
      case 0:
        return direction_sign();
      case 1: {
        m::RevolutionSign r;
        r.duration = rational();
        r.proximal_joint = joint();
        if (coin()) {
          r.axis = segment();
        } else {
          r.axis = direction();
        }
        r.amount = {pick<m::RevolutionSense>(2), rational(), pick<m::RevolutionOrigin>(3)};
        r.kind = pick<m::RevolutionKind>(2);
        r.modifier = maybe_placement();
        return r;
      }
      case 2:
        return m::FacingSign{rational(), surface(), direction(), maybe_placement()};
      case 3: {
        m::ShapeDescription s;
        s.duration = rational();
        s.proximal_joint = joint();
        for (auto n = below(4); n > 0; --n) s.path.push_back({real(), real(), real()});
        s.kind = pick<m::DescriptionKind>(2);
        s.modifier = maybe_placement();
        return s;
      }
      default:
        return m::NullInstruction{rational()};
    }
  }

  m::Substream substream() {
    m::Substream s;
    for (auto n = below(4); n > 0; --n) s.instructions.push_back(instruction());
    return s;
  }

  m::Concurrency concurrency() {
    m::Concurrency c;
    for (auto n = below(4); n > 0; --n) c.substreams.push_back(substream());
    return c;
  }

  m::Contact contact() {
    m::Contact c;
    if (coin()) {
      c.object = m::HumanObject{name(), surface()};
    } else {
      c.object = m::AuxiliaryObject{text()};
    }
    c.relation.kind = pick<m::RelationKind>(5);
    for (auto n = below(4); n > 0; --n) c.relation.modifiers.push_back(pick<m::ContactModifier>(4));
    return c;
  }

  m::FigureProgram figure() {
    m::FigureProgram f;
    f.name = name();
    if (coin()) f.height = rational();
    if (coin()) f.mass = rational();
    if (coin()) f.body_file = text();
    if (coin()) f.root = joint();
    if (coin()) {
      f.facing = m::StartingFacing{coin() ? m::RevolutionSense::clockwise
                                          : m::RevolutionSense::counterclockwise,
                                   m::Rational(static_cast<std::int64_t>(below(9)), 8)};
    }
    for (auto n = below(4); n > 0; --n) {
      m::JointStream js;
      js.joint = joint();
      for (auto k = below(5); k > 0; --k) {
        if (coin()) {
          js.stream.elements.emplace_back(substream());
        } else {
          js.stream.elements.emplace_back(concurrency());
        }
      }
      f.streams.push_back(std::move(js));
    }
    for (auto n = below(3); n > 0; --n) {
      m::ProgressionInstruction pi;
      if (coin()) {
        pi.agent = m::WholeBody{};
      } else {
        pi.agent = joint();
      }
      pi.start = rational();
      pi.action = concurrency();
      f.progression.instructions.push_back(std::move(pi));
    }
    for (auto n = below(3); n > 0; --n) {
      m::ContactSign cs;
      cs.time = rational();
      for (auto k = below(4); k > 0; --k) cs.contacts.push_back(contact());
      f.contacts.signs.push_back(std::move(cs));
    }
    return f;
  }

  std::mt19937_64 rng_;
};

}  // namespace

messages::Program random_program(std::uint64_t seed) { return Generator(seed).program(); }

}  // namespace labansim::notation::testing

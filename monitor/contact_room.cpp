#include "monitor/contact_room.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace labansim::monitor {

using body::Vec3;

namespace {

Vec3 unit_or(const Vec3& v, const Vec3& fallback) {
  const double l = glm::length(v);
  return l > 1e-12 ? v / l : fallback;
}

}  // namespace

SurfaceHit closest_point(const AuxiliaryObject& o, const Vec3& p) {
  switch (o.shape) {
    case AuxiliaryObject::Shape::floor:
      return {{p.x, p.y, 0.0}, {0, 0, 1}};
    case AuxiliaryObject::Shape::bar: {
      const Vec3 ab = o.b - o.a;
      const double len2 = glm::dot(ab, ab);
      const double t = len2 > 0 ? std::clamp(glm::dot(p - o.a, ab) / len2, 0.0, 1.0) : 0.0;
      const Vec3 c = o.a + t * ab;
      // Our choice: a point on the axis itself gets the normal straight up (or any
      // perpendicular of a vertical bar).
      Vec3 up =
          Vec3(0, 0, 1) - glm::dot(Vec3(0, 0, 1), unit_or(ab, {1, 0, 0})) * unit_or(ab, {1, 0, 0});
      const Vec3 n = unit_or(p - c, unit_or(up, body::any_perpendicular(unit_or(ab, {1, 0, 0}))));
      return {c + o.radius * n, n};
    }
    case AuxiliaryObject::Shape::box: {
      const Vec3 half = 0.5 * o.b;
      const Vec3 lo = o.a - half, hi = o.a + half;
      const Vec3 q = glm::clamp(p, lo, hi);
      if (q != p) return {q, unit_or(p - q, {0, 0, 1})};
      // Inside: the nearest face (ties: the lowest axis, the lower face).
      SurfaceHit best{q, {0, 0, 1}};
      double gap = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        for (int side = 0; side < 2; ++side) {
          const double d = side == 0 ? p[k] - lo[k] : hi[k] - p[k];
          if (d < gap) {
            gap = d;
            best.point = p;
            best.point[k] = side == 0 ? lo[k] : hi[k];
            best.normal = Vec3(0.0);
            best.normal[k] = side == 0 ? -1.0 : 1.0;
          }
        }
      }
      return best;
    }
  }
  return {p, {0, 0, 1}};
}

std::vector<AuxiliaryObject> objects_of(const messages::Program& program) {
  std::vector<AuxiliaryObject> out;
  out.push_back({AuxiliaryObject::Shape::floor, "the floor", {}, {}, 0});
  for (const auto& o : program.objects) {
    AuxiliaryObject a;
    a.name = o.name;
    if (const auto* box = std::get_if<messages::BoxObject>(&o.shape)) {
      a.shape = AuxiliaryObject::Shape::box;
      a.a = {box->centre.x, box->centre.y, box->centre.z};
      a.b = {box->size.x, box->size.y, box->size.z};
    } else {
      const auto& bar = std::get<messages::BarObject>(o.shape);
      a.shape = AuxiliaryObject::Shape::bar;
      a.a = {bar.from.x, bar.from.y, bar.from.z};
      a.b = {bar.to.x, bar.to.y, bar.to.z};
      a.radius = bar.radius;
    }
    out.push_back(std::move(a));
  }
  return out;
}

std::optional<std::size_t> find_object(const std::vector<AuxiliaryObject>& objects,
                                       const std::string& name) {
  if (messages::is_floor_name(name)) return 0;
  for (std::size_t i = 1; i < objects.size(); ++i) {
    if (objects[i].name == name) return i;
  }
  return std::nullopt;
}

Room::Room(std::vector<AuxiliaryObject> objects, std::size_t figures, bool figures_touch)
    : objects_(std::move(objects)),
      poses_{std::vector<Pose>(figures), std::vector<Pose>(figures)},
      settled_(figures),
      figures_touch_(figures_touch) {
  if (figures_touch_ && figures > 1) barrier_ = std::make_unique<boost::fibers::barrier>(figures);
}

void Room::publish_and_wait(std::size_t f, const Pose& pose, Moment moment, int round) {
  (moment == Moment::executed ? poses_[static_cast<std::size_t>(round % 2)] : settled_)[f] = pose;
  if (barrier_) barrier_->wait();
}

bool Room::due(const messages::Rational& end) const {
  for (const auto& [at, until] : windows_) {
    if (end == at || (until && at < end && end <= *until)) return true;
  }
  return false;
}

}  // namespace labansim::monitor

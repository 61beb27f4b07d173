#include "body/reference.hpp"

#include "support/overloaded.hpp"

namespace labansim::body {
namespace {

std::optional<Vec3> unit(const std::optional<Direction>& d, const BodyDataBase& db) {
  if (!d) return std::nullopt;
  const Vec3 v = room_direction(*d, db);
  if (glm::length(v) < 1e-12) return std::nullopt;
  return glm::normalize(v);
}

std::optional<Vec3> orthogonal_part(const Vec3& v, const Vec3& to) {
  const Vec3 r = v - glm::dot(v, to) * to;
  if (glm::length(r) < 1e-9) return std::nullopt;
  return glm::normalize(r);
}

}  // namespace

Reference room_reference() {
  Reference r;
  r.origin = AbsoluteVector{};
  r.forward = FixedDirection{AbsoluteVector{{1, 0, 0}}};
  r.up = FixedDirection{AbsoluteVector{{0, 0, 1}}};
  return r;
}

Vec3 room_point(const BodyPoint& p, const BodyDataBase& db) {
  return std::visit(
      Overloaded{[&](JointName j) { return db.position(j); },
                 [&](const LocalVector& v) { return db.point_on(v.segment, v.vector); }},
      p);
}

Vec3 room_direction(const Direction& d, const BodyDataBase& db) {
  return std::visit(
      Overloaded{
          [&](const FixedDirection& f) {
            return std::visit(
                Overloaded{[](const AbsoluteVector& a) { return a.vector; },
                           [&](const LocalVector& v) { return db.cross(v.segment) * v.vector; }},
                f.vector);
          },
          [&](const BodyDirection& b) { return room_point(b.to, db) - room_point(b.from, db); },
          [](const TangentDirection& t) { return Vec3(t.x, t.y, 0.0); }},
      d);
}

std::optional<Frame> resolve(const Reference& r, const BodyDataBase& db, std::string* why) {
  Frame f;
  f.origin =
      std::visit(Overloaded{[&](JointName j) { return db.position(j); },
                            [](const AbsoluteVector& a) { return a.vector; },
                            [&](const LocalVector& v) { return db.point_on(v.segment, v.vector); }},
                 r.origin);
  // `left` only when up and forward do not both give an axis (it would not be read).
  const auto fw = unit(r.forward, db), up = unit(r.up, db);
  const auto lf = up && fw ? std::nullopt : unit(r.left, db);
  std::optional<Vec3> x, y, z;
  if (up && fw) {
    z = up;
    x = orthogonal_part(*fw, *z);
    if (x) y = glm::cross(*z, *x);
  } else if (up && lf) {
    z = up;
    y = orthogonal_part(*lf, *z);
    if (y) x = glm::cross(*y, *z);
  } else if (fw && lf) {
    x = fw;
    y = orthogonal_part(*lf, *x);
    if (y) z = glm::cross(*x, *y);
  }
  if (!x || !y || !z) {
    if (why) *why = "the reference needs two independent, non-zero axis directions";
    return std::nullopt;
  }
  f.axes = Mat3(*x, *y, *z);
  return f;
}

Vec3 to_room_point(const Frame& f, const Vec3& p) { return f.origin + f.axes * p; }
Vec3 from_room_point(const Frame& f, const Vec3& p) {
  return glm::transpose(f.axes) * (p - f.origin);
}
Vec3 to_room_direction(const Frame& f, const Vec3& d) { return f.axes * d; }
Vec3 from_room_direction(const Frame& f, const Vec3& d) { return glm::transpose(f.axes) * d; }
Vec3 convert_point(const Frame& from, const Frame& to, const Vec3& p) {
  return from_room_point(to, to_room_point(from, p));
}
Vec3 convert_direction(const Frame& from, const Frame& to, const Vec3& d) {
  return from_room_direction(to, to_room_direction(from, d));
}

}  // namespace labansim::body

#pragma once
// §4.1.1 systems of reference (the types: reference_types.hpp) resolved against the body data
// base, and conversion of points and directions between any two of them.
#include <optional>
#include <string>

#include "body/data_base.hpp"
#include "body/reference_types.hpp"

namespace labansim::body {

/// The room itself.
Reference room_reference();

/// Resolves a reference in the current body; nullopt with `why` set when its axes are
/// degenerate (fewer than two independent directions, or a zero-length body direction).
std::optional<Frame> resolve(const Reference& r, const BodyDataBase& db,
                             std::string* why = nullptr);

/// Room position of a body point.
Vec3 room_point(const BodyPoint& p, const BodyDataBase& db);
/// Room direction (not normalised) of a direction description.
Vec3 room_direction(const Direction& d, const BodyDataBase& db);

Vec3 to_room_point(const Frame& f, const Vec3& p);
Vec3 from_room_point(const Frame& f, const Vec3& p);
Vec3 to_room_direction(const Frame& f, const Vec3& d);
Vec3 from_room_direction(const Frame& f, const Vec3& d);
/// A point given in `from` expressed in `to`.
Vec3 convert_point(const Frame& from, const Frame& to, const Vec3& p);
/// A direction given in `from` expressed in `to`.
Vec3 convert_direction(const Frame& from, const Frame& to, const Vec3& d);

}  // namespace labansim::body

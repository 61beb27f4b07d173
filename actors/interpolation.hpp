#pragma once
// §4.2 the three interpolations of a joint processor and the easing function F:
//   NVRI (New Vector; Radial Interpolation): the fraction of the positive rotation from the
//        current vector to the destination, the length interpolated linearly (Figure 4.1);
//   NVLI (New Vector; Linear Interpolation): the fraction of the distance (Figure 4.2);
//   NPRI (New Position; Radial Interpolation): the current vector rotated about a given axis by
//        the fraction of the total rotation (Figure 4.3).
#include <optional>
#include <vector>

#include "body/geometry.hpp"
#include "messages/rational.hpp"

namespace labansim::actors {

/// §4.2 NVRI. The axis is implicitly perpendicular to the two vectors; when they are opposed
/// (or either is zero, where the rotation is undefined) `fallback_axis` is used if given, else
/// a deterministic perpendicular of `current`. A zero vector has no direction: the result
/// then turns nothing and only interpolates the length along the other vector's direction.
body::Vec3 nvri(const body::Vec3& current, const body::Vec3& destination, double amount,
                const std::optional<body::Vec3>& fallback_axis = std::nullopt);

/// §4.2 NVLI: current + amount (destination - current).
body::Vec3 nvli(const body::Vec3& current, const body::Vec3& destination, double amount);

/// §4.2 NPRI: `current` rotated about the unit `axis` (right-hand rule) by amount * total
/// radians.
body::Vec3 npri(const body::Vec3& current, const body::Vec3& axis, double total, double amount);

/// §4.2: "we can scale the fraction by any function F such that F(0) = 0, F(1) = 1 and
/// 0 <= F(x) <= 1". identity is the paper's (and our) default; smoothstep (3x² - 2x³) and
/// smootherstep (6x⁵ - 15x⁴ + 10x³) start and stop with zero velocity.
enum class Easing { identity, smoothstep, smootherstep };

/// F(x) for x clamped to [0, 1].
double ease(Easing f, double x);

/// §4.2.2 "(Cubic interpolations could be used to "smooth" the path, making the path length that
/// of the interpolated curve.)": how a shape's points are joined.
enum class ShapePaths { linear, cubic };

/// The uniform Catmull-Rom curve through `points` (the end points doubled, so it starts and ends
/// at them), sampled `per_span` times per span: a polyline through every given point whose
/// length approaches the curve's. Fewer than three points are returned as they are.
std::vector<body::Vec3> catmull_rom(const std::vector<body::Vec3>& points, int per_span = 32);

/// The fraction of the way from the current value to the destination that one cycle moves
/// (§4.2: "move (simulation interval / duration remaining) of the way"), generalised to F: with
/// s0 = elapsed / duration and s1 = (elapsed + interval) / duration it is
/// (F(s1) - F(s0)) / (1 - F(s0)), so that undisturbed cycles follow F(t / duration) exactly;
/// with F the identity it is interval / duration remaining. 1 when the interval reaches (or
/// passes) the end: "move all the way".
double step_fraction(const messages::Rational& elapsed, const messages::Rational& interval,
                     const messages::Rational& duration, Easing f = Easing::identity);

}  // namespace labansim::actors

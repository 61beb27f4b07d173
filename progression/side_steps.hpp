#pragma once
// Where a stepping foot lands (§2.4 "moved forward from its present location by a fixed amount
// depending on the step length"), for forward, backward, side, diagonal and cross steps: the
// sagittal part of the step lands the foot half a step ahead of the centre of gravity, the side
// part keeps each foot on its own side of the other (a side step opens the feet, the next one
// closes them), a cross step lands across (docs/progression.md, "Side steps", "Cross steps").
// Plain functions of a foot, a step's displacement and the stance.
#include "progression/stance.hpp"

namespace labansim::progression {

/// Where the foot `f` lands from the centre of gravity's place at the onset, for a step of
/// horizontal displacement `delta` read in `stance` (its forward and left): toward the foot's
/// own side 5/4 of the side part beyond that place, toward the other foot 1/4, half the sagittal
/// part ahead, at the foot's lateral offset; a cross step (`cross`) at the other foot's side of
/// the line of travel, mirrored, half the side part beyond the other foot (chosen).
Vec3 landing_offset(const Foot& f, const Vec3& delta, const Mat3& stance, bool cross = false);

/// Whether a step of `delta` by the foot `f` crosses: toward the other foot's side with a
/// forward or backward part (the score has no pins; chosen: in front when forward, behind when
/// backward); a plain side step toward it closes.
bool crosses(const Foot& f, const Vec3& delta, const Mat3& stance);

/// Whether `delta` has a part along the stance's left (a side or diagonal step).
bool steps_aside(const Vec3& delta, const Mat3& stance);

}  // namespace labansim::progression

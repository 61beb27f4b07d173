#pragma once
// A contact sheet of poses (issue #18, "Pictures"): the kind of picture a notator checks a
// movement with. SVG: a row of stick figures seen from the front and a row seen from the
// side, one column per chosen frame, every figure of the score in its colour; the feet drawn
// heavier, each supporting joint marked on the floor line, the centre of gravity and its
// projection, and under each column its time (seconds and exact time units).
//
// Views (room X forward, Y left, Z up; docs/outputs.md): the front view looks at the figure
// from its front (from +X toward -X), so the room's +Y (the figure's left) is on the picture's
// right; the side view looks from the figure's right (from -Y), so +X (forward) is to the
// right. Each cell is centred on the figures' mean centre of gravity of that frame, so a figure
// that travels stays in view; a tick under the floor line marks where the room's origin is,
// when it is in the cell. Deterministic: fixed decimals (number_format.hpp).
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "exporters/records.hpp"

namespace labansim::exporters {

struct ContactSheetOptions {
  /// Pixels per metre.
  double scale = 110;
  /// A cell's width and height in metres (the figure's height with a margin).
  double cell_width = 1.3, cell_height = 2.3;
  /// The sheet's title (the score's name).
  std::string title;
};

/// The indices of `count` frames of `frame_count` spread evenly from the first to the last
/// (all of them when there are fewer; at least the first).
std::vector<std::size_t> sheet_frames(std::size_t frame_count, std::size_t count);

/// The whole SVG document of `frames` (each a Frame of every figure), in their order.
void write_contact_sheet(std::ostream& out, std::span<const Frame> frames,
                         const ContactSheetOptions& options);

}  // namespace labansim::exporters

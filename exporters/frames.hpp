#pragma once
// The frames file (issue #4): JSON Lines, one object per output frame, every figure's 24 joints
// and center_of_gravity in room metres. Shape and number rules in docs/outputs.md, "Frames".
// One figure (the shape, the figure's members at the top):
//   {"t":0.04,"time":"1/25","figure":"dancer","joints":{"center_hip":[0,0,0.9275],...},
//    "supports":[...],"contacts":[...],"weights":{"dancer right_foot - floor":686.7}}
// Several figures, nested by name in score order:
//   {"t":0.04,"time":"1/25","figures":{"dancer":{"joints":{...},...},"partner":{...}}}
//   (weights only when a support contact bears weight)
#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "exporters/records.hpp"
#include "support/result.hpp"

namespace labansim::exporters {

/// Decimal places of metres in the frames file: 1e-9 m, far below any tolerance of ours.
inline constexpr int kFrameDecimals = 9;
/// Decimal places of newtons in the frames' weights: 1e-6 N (the weight of 0.1 mg).
inline constexpr int kWeightDecimals = 6;

/// One frame as one line of JSON, newline included. Keys in a fixed order: t, time, then for
/// one figure `figure` and its members, for several `figures` in the frame's order; per figure
/// joints (body::JointName order), supports, contacts, then weights when any.
std::string frame_line(const Frame& frame);
/// Writes frame_line(frame) to `out` (for writing frames as the simulation produces them).
void write_frame(std::ostream& out, const Frame& frame);
void write_frames(std::ostream& out, std::span<const Frame> frames);
/// The whole file, atomically (atomic_file.hpp).
Result<void> write_frames_file(const std::filesystem::path& path, std::span<const Frame> frames);

}  // namespace labansim::exporters

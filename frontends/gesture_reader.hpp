#pragma once
// Reading a LabanotationSuite gesture file (JSON) into a Gesture: the format's structure, its
// directions and levels, and its start times, each error with its JSON pointer and line:col
// (docs/frontends.md, "Gestures").
#include <string_view>

#include "frontends/gesture.hpp"
#include "support/result.hpp"

namespace labansim::frontends {

/// The gesture of `text`, or every error found. What is read but changed (a start time the
/// suite could not play as written, `Place Normal`, an unknown field) is added to `warnings`.
Result<Gesture> read_gesture(std::string_view text, std::string_view file, Diagnostics& warnings);

}  // namespace labansim::frontends

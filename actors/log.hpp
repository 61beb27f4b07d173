#pragma once
// The libraries' window on the logs (docs/cli.md "Logs"): a level threshold and a sink that
// the command line installs (app/logging.cpp sends every line to spdlog). A log site asks
// `enabled(level)` (one relaxed atomic load) before it formats anything, so logging off costs
// nothing measurable (docs/performance.md "Logs"). No sink: nothing is written.
#include <atomic>
#include <string_view>

namespace labansim::actors::log {

enum class Level : int { trace = 0, debug = 1, info = 2, warn = 3, error = 4, off = 5 };

/// The sink: called with every line at or above the threshold.
using Sink = void (*)(Level, std::string_view);

namespace detail {
inline std::atomic<int> threshold{static_cast<int>(Level::off)};
inline std::atomic<Sink> sink{nullptr};
}  // namespace detail

/// Lines at `level` and above go to `sink` (nullptr: none).
inline void install(Level level, Sink sink) {
  detail::sink.store(sink, std::memory_order_relaxed);
  detail::threshold.store(static_cast<int>(level), std::memory_order_relaxed);
}
inline bool enabled(Level level) {
  return static_cast<int>(level) >= detail::threshold.load(std::memory_order_relaxed);
}
/// Writes `text` when `level` is enabled and a sink is installed.
inline void write(Level level, std::string_view text) {
  if (!enabled(level)) return;
  if (const Sink s = detail::sink.load(std::memory_order_relaxed)) s(level, text);
}

}  // namespace labansim::actors::log

#include "app/budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "body/skeleton.hpp"

namespace labansim::app {
namespace {

namespace m = messages;

constexpr double kKiB = 1024, kMiB = 1024 * kKiB;

// The cost model (docs/cli.md "Limits"), upper bounds of what was measured on the §2.4 walk
// and on a lone null stream (peak RSS from /usr/bin/time, the outputs' sizes):
// the process itself;
constexpr double kProcessBytes = 64 * kMiB;
// a figure's network: 26 fibers and their stacks, its body data base (1.25 MB measured);
constexpr double kFigureBytes = 2 * kMiB;
// per figure and frame: the frame's line, its BVH line and report tables (the outputs stream:
// no frame is kept);
constexpr double kFrameOutput = 2 * kKiB;
// per figure and cycle, the message record, kept only for a trace (--trace): a base, each
// joint stream, the progression
// processor (it moves the whole leg: 348 KB of trace per cycle in the walk, against 8.5 KB for
// a lone null stream and 22 KB for the two direction streams of examples/direction_signs),
// the contact program; the record takes 1.5 times its trace bytes in memory (measured: 1.35 in
// the walk, 0.47 MB per cycle; 14.5 KB per cycle for the null stream, frames included);
constexpr double kCycleBase = 4 * kKiB, kCycleStream = 12 * kKiB;
constexpr double kCycleProgression = 384 * kKiB, kCycleContacts = 16 * kKiB;
constexpr double kRecordMemory = 1.5;
// the report's lines per figure and cycle, and the trace bytes of one message (a figure's name
// is written in each).
constexpr double kReportCycle = 2 * kKiB, kMessageBytes = 256;
// Instructions of the progression stream have inner boundaries (a step's heel strike, lift,
// strike): counted as this many cycles each.
constexpr double kProgressionBoundaries = 8;

/// A part of the score and an amount that belongs to it.
struct Part {
  std::string what;
  double amount = 0;
};

double instructions_of(const m::StreamElement& e) {
  if (const auto* s = std::get_if<m::Substream>(&e))
    return static_cast<double>(s->instructions.size());
  double n = 0;
  for (const auto& s : std::get<m::Concurrency>(e).substreams)
    n += static_cast<double>(s.instructions.size());
  return n;
}

std::string figure_text(const m::FigureProgram& f) {
  constexpr std::size_t kShown = 24;
  return "figure " + (f.name.size() <= kShown ? f.name : f.name.substr(0, kShown) + "...");
}

/// What one figure adds to every cycle, and to the cycles' count.
struct FigureLoad {
  double boundaries = 0;   // instruction boundaries: at most one cycle each
  double cycle_bytes = 0;  // trace bytes per cycle
  Part busiest;            // the stream with the most instructions
  Part last;               // the part that ends last
};

FigureLoad load_of(const m::FigureProgram& f) {
  FigureLoad l;
  l.cycle_bytes = kCycleBase + kCycleStream * static_cast<double>(f.streams.size());
  for (const auto& s : f.streams) {
    double n = 0;
    for (const auto& e : s.stream.elements) n += instructions_of(e);
    l.boundaries += n;
    std::string joint(body::name(s.joint));
    std::replace(joint.begin(), joint.end(), '_', ' ');  // as the score writes it
    const std::string what = figure_text(f) + ", stream " + joint;
    if (n > l.busiest.amount) l.busiest = {what, n};
    const auto end = m::total_duration(s.stream);
    if (end && m::to_double(*end) > l.last.amount) l.last = {what, m::to_double(*end)};
  }
  if (!f.progression.instructions.empty()) l.cycle_bytes += kCycleProgression;
  for (const auto& p : f.progression.instructions) {
    const auto d = m::total_duration(p.action);
    const double end = m::to_double(p.start) + (d ? m::to_double(*d) : 0);
    if (end > l.last.amount) l.last = {figure_text(f) + ", a progression instruction", end};
  }
  const double steps = static_cast<double>(f.progression.instructions.size());
  l.boundaries += kProgressionBoundaries * steps;
  if (steps > l.busiest.amount) l.busiest = {figure_text(f) + ", progression", steps};
  if (!f.contacts.signs.empty()) l.cycle_bytes += kCycleContacts;
  for (const auto& c : f.contacts.signs) {
    l.boundaries += 1;
    if (m::to_double(c.time) > l.last.amount)
      l.last = {figure_text(f) + ", a contact sign", m::to_double(c.time)};
  }
  return l;
}

std::string number_text(double x) {
  char buf[64];
  if (x < 1e15 && x == std::floor(x)) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", x);
  }
  return buf;
}

std::string rate_source(const messages::Program& program,
                        const std::optional<messages::Rational>& frame_rate) {
  if (frame_rate) return " (--rate)";
  if (program.settings.frame_rate) return " (the score's `frame rate`)";
  return " (the default)";
}

Result<void> over(const std::string& file, std::string message) {
  Diagnostic d;
  d.file = file;
  d.message = std::move(message);
  Diagnostics all;
  all.add(std::move(d));
  return failure(std::move(all));
}

}  // namespace

std::string byte_text(double bytes) {
  static constexpr const char* kUnits[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
  std::size_t u = 0;
  while (bytes >= 1024 && u + 1 < std::size(kUnits)) bytes /= 1024, ++u;
  char buf[64];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, kUnits[u]);
  return buf;
}

BudgetEstimate estimate(const messages::Program& program,
                        const std::optional<messages::Rational>& frame_rate, bool traced) {
  BudgetEstimate e;
  e.end = m::to_double(m::score_end(program));
  e.frame_rate = m::to_double(frame_rate.value_or(program.settings.frame_rate.value_or(25)));
  e.seconds_per_unit = m::to_double(program.settings.seconds_per_time_unit.value_or(1));
  e.frames = std::floor(e.end * e.seconds_per_unit * e.frame_rate) + 1;
  const double figures = static_cast<double>(program.figures.size());
  double boundaries = 0, cycle_bytes = 0, name_bytes = 0;
  for (const auto& f : program.figures) {
    const FigureLoad l = load_of(f);
    boundaries += l.boundaries;
    cycle_bytes += l.cycle_bytes;
    name_bytes += static_cast<double>(f.name.size()) * l.cycle_bytes / kMessageBytes;
  }
  e.cycles = e.frames + boundaries;
  const double record = traced ? 1.0 : 0.0;
  e.memory = kProcessBytes + figures * kFigureBytes + record * e.cycles * cycle_bytes * kRecordMemory;
  e.output = figures * e.frames * kFrameOutput +
             e.cycles * (record * (cycle_bytes + name_bytes) + figures * kReportCycle);
  return e;
}

Result<void> check_budget(const messages::Program& program, const std::string& file,
                          const std::optional<messages::Rational>& frame_rate,
                          const Limits& limits, bool traced) {
  const BudgetEstimate e = estimate(program, frame_rate, traced);
  Part last, busiest, longest_name;
  double name_cost = 0;  // output bytes of the longest name's repetitions
  for (const auto& f : program.figures) {
    const FigureLoad l = load_of(f);
    if (l.last.amount > last.amount) last = l.last;
    if (l.busiest.amount > busiest.amount) busiest = l.busiest;
    if (static_cast<double>(f.name.size()) <= longest_name.amount) continue;
    longest_name = {figure_text(f), static_cast<double>(f.name.size())};
    name_cost = traced ? longest_name.amount * e.cycles * l.cycle_bytes / kMessageBytes : 0;
  }
  const std::string timing =
      last.what + " ends at " + number_text(last.amount) + " time units: at " +
      number_text(e.frame_rate) + " frames per second" + rate_source(program, frame_rate) +
      " and " + number_text(e.seconds_per_unit) + " seconds per time unit" +
      (program.settings.seconds_per_time_unit ? " (the score's `seconds per time unit`)" : "") +
      " that is " + number_text(e.frames) + " frames";
  if (e.frames > static_cast<double>(limits.frames)) {
    return over(file, timing + ", over the limit of " +
                          number_text(static_cast<double>(limits.frames)) +
                          " frames (raise it with --max-frames N, or lower the frame rate)");
  }
  const double figures = static_cast<double>(program.figures.size());
  auto why = [&](bool output) {
    const double per_figure = output ? 0 : figures * kFigureBytes;
    const double by_name = output ? name_cost : 0;
    const double by_frames = e.frames, by_instructions = e.cycles - e.frames;
    if (per_figure >= 0.5 * e.memory)
      return "the score has " + number_text(figures) + " figures (" + byte_text(kFigureBytes) +
             " each)";
    if (by_name >= 0.5 * e.output)
      return longest_name.what + " has a name of " + number_text(longest_name.amount) +
             " bytes, written in every message of its " + number_text(e.cycles) + " cycles";
    if (by_instructions > by_frames)
      return busiest.what + " has " + number_text(busiest.amount) + " instructions (about " +
             number_text(e.cycles) + " cycles in all)";
    return timing + " (about " + number_text(e.cycles) + " cycles)";
  };
  if (e.memory > static_cast<double>(limits.memory)) {
    return over(file, "the run would need about " + byte_text(e.memory) +
                          " of memory, over the limit of " +
                          byte_text(static_cast<double>(limits.memory)) +
                          " (raise it with --max-memory BYTES): " + why(false));
  }
  if (e.output > static_cast<double>(limits.output)) {
    return over(file, "the outputs would be about " + byte_text(e.output) + ", over the limit of " +
                          byte_text(static_cast<double>(limits.output)) +
                          " (raise it with --max-output BYTES): " + why(true));
  }
  return boost::outcome_v2::success();
}

}  // namespace labansim::app

#include "serve/run_job.hpp"

#include <map>
#include <nlohmann/json.hpp>

#include "actors/register_engine.hpp"
#include "exporters/frames.hpp"
#include "exporters/number_format.hpp"
#include "frontends/read_program.hpp"
#include "messages/actor_name.hpp"
#include "monitor/priority.hpp"
#include "network/simulation.hpp"

namespace labansim::serve {
namespace {

using Json = nlohmann::json;
using messages::Rational;

/// JSON text; bytes that are not UTF-8 (a score may hold any) become U+FFFD, never an error.
std::string text_of(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

Json diagnostics_json(const Diagnostics& d) {
  Json out = Json::array();
  for (const auto& item : d.items()) {
    out.push_back({{"file", item.file},
                   {"line", item.position.line},
                   {"column", item.position.column},
                   {"message", item.message},
                   {"expected", item.expected},
                   {"found", item.found}});
  }
  return out;
}

/// Every body segment as [name, proximal joint, distal joint] (for drawing the figure).
Json segments_json() {
  Json out = Json::array();
  for (int i = 0; i < body::kBodySegmentCount; ++i) {
    const auto s = body::segment_at(i);
    const auto ends = body::anatomical_ends(s);
    out.push_back({body::name(s), body::name(ends.proximal), body::name(ends.distal)});
  }
  return out;
}

/// The timeline of a run (see run_job.hpp): lanes and types numbered in order of appearance.
Json timeline_of(const network::SimulationResult& r, std::size_t limit) {
  std::map<std::string, int> lanes, types;
  Json lane_names = Json::array(), type_names = Json::array(), messages = Json::array();
  std::map<std::uint64_t, double> cycle_s;
  auto number = [](std::map<std::string, int>& m, Json& names, const std::string& key) {
    auto [it, fresh] = m.emplace(key, static_cast<int>(m.size()));
    if (fresh) names.push_back(key);
    return it->second;
  };
  for (const auto& fig : r.figures) {
    for (const auto& e : fig.record.entries()) {
      if (messages.size() >= limit) break;
      const int from = number(lanes, lane_names, fig.name + " " + messages::actor_name(e.from));
      const int to = number(lanes, lane_names, fig.name + " " + messages::actor_name(e.to));
      messages.push_back(Json::array({e.cycle, from, to, number(types, type_names, e.type)}));
      cycle_s.emplace(e.cycle, messages::to_double(e.time * r.seconds_per_unit));
    }
  }
  Json cycles = Json::array();
  for (const auto& [c, s] : cycle_s) cycles.push_back(Json::array({c, s}));
  return {{"truncated", messages.size() >= limit},
          {"lanes", lane_names}, {"types", type_names}, {"cycle_s", cycles}, {"messages", messages}};
}

}  // namespace

std::string error_message(const std::string& message, const std::string& diagnostics_json) {
  return text_of(
      Json{{"type", "error"}, {"message", message}, {"diagnostics", Json::parse(diagnostics_json)}});
}

void run_score(const std::string& name, const std::string& text, const std::string& dir,
               const RunLimits& limits, const RunSink& sink) {
  if (text.size() > limits.max_text_bytes) {
    sink.send(error_message(name + ": the score is longer than the server's limit of " +
                            std::to_string(limits.max_text_bytes) + " bytes"));
    return;
  }
  auto reading = frontends::read_program(name, text);
  if (!reading) {
    sink.send(error_message(reading.error().render(text), text_of(diagnostics_json(reading.error()))));
    return;
  }
  const messages::Program& program = reading.value().program;
  const Rational per_unit = program.settings.seconds_per_time_unit.value_or(Rational(1));
  const double end_s = messages::to_double(messages::score_end(program) * per_unit);
  if (end_s > limits.max_score_seconds) {
    sink.send(error_message(name + ": the score lasts " + exporters::number_text(end_s, 3) +
                            " s, longer than the server's limit of " +
                            exporters::number_text(limits.max_score_seconds, 3) + " s"));
    return;
  }
  std::vector<std::string> names;
  for (const auto& fig : program.figures) names.push_back(fig.name);
  actors::InterpretOptions interp;
  interp.convention = program.settings.convention.value_or(messages::CoordinateConvention::cube);
  network::SimulationOptions options;
  options.max_cycles = limits.max_cycles;
  options.keep_poses = static_cast<bool>(sink.report);  // the report needs them
  // Sent before the networks are built, so that the client prepares while they are.
  sink.send(text_of(Json{{"type", "start"}, {"score", name}, {"figures", names},
                         {"segments", segments_json()}, {"end_s", end_s}}));
  std::size_t frames = 0;
  options.frames = [&](std::span<const messages::PoseRecord* const> poses) {
    if (sink.cancelled()) return;
    std::string line = exporters::frame_line(exporters::frame_of(names, poses, per_unit));
    line.pop_back();  // the newline
    sink.send("{\"type\":\"frame\",\"index\":" + std::to_string(frames++) + ",\"frame\":" + line +
              "}");
  };
  auto result = network::simulate(
      program, dir, options,
      [&] { return std::make_shared<actors::RegisterEngine>(interp, actors::ExecutionOptions{}); },
      std::shared_ptr<const monitor::PriorityPolicy>(monitor::make_policy("paper")));
  if (sink.cancelled()) return;
  if (!result) {
    sink.send(error_message(result.error().render(), text_of(diagnostics_json(result.error()))));
    return;
  }
  const auto& r = result.value();
  if (r.cycles >= limits.max_cycles) {
    sink.send(error_message(name + ": the run was stopped after the server's limit of " +
                            std::to_string(limits.max_cycles) + " cycles"));
    return;
  }
  std::uint64_t count = 0;
  for (const auto& fig : r.figures) count += fig.record.size();
  Json end{{"type", "end"}, {"cycles", r.cycles}, {"frames", frames}, {"messages", count},
           {"frame_rate", messages::to_double(r.frame_rate)},
           {"timeline", timeline_of(r, limits.max_timeline_messages)}};
  if (sink.report) end["report"] = sink.report(r);
  sink.send(text_of(end));
}

}  // namespace labansim::serve

#include "app/record_output.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "network/figure_body.hpp"

namespace labansim::app {

std::string_view labansim_version() { return LABANSIM_VERSION; }

Result<actors::RecordHeader> record_header(const RunSettings& s, const messages::Program& program) {
  actors::RecordHeader h;
  h.labansim_version = std::string(labansim_version());
  h.score_path = s.score;
  h.score_text = s.score_text;
  h.score_hash = actors::text_hash(s.score_text);
  h.rate_thousandths = static_cast<std::uint64_t>(std::llround(s.rate * 1000));
  h.bpm_thousandths = static_cast<std::uint64_t>(std::llround(s.bpm * 1000));
  h.policy = s.policy;
  h.seed = s.seed;
  h.easing = s.easing;
  h.shape_paths = s.shape_paths;
  h.threads = static_cast<std::uint32_t>(s.threads);
  h.seconds_per_unit = program.settings.seconds_per_time_unit.value_or(messages::Rational(1));
  h.frame_rate = program.settings.frame_rate.value_or(messages::Rational(25));
  if (s.rate > 0) h.frame_rate = messages::make_rational(std::llround(s.rate * 1000), 1000).value();
  const std::string dir = std::filesystem::path(s.score).parent_path().string();
  for (const auto& fig : program.figures) {
    auto body = network::make_body(fig, dir);
    if (!body) return failure(body.error());
    actors::RecordFigure f{fig.name, actors::body_hash(body.value()), std::nullopt};
    if (fig.body_file) {
      std::filesystem::path p(*fig.body_file);
      if (p.is_relative() && !dir.empty()) p = std::filesystem::path(dir) / p;
      std::ifstream in(p, std::ios::binary);
      std::stringstream text;
      text << in.rdbuf();
      f.body_file = std::move(text).str();
    }
    h.figures.push_back(std::move(f));
  }
  return h;
}

std::unique_ptr<actors::RecordWriter> attach_record(std::ostream& out,
                                                    const actors::RecordHeader& header,
                                                    network::SimulationOptions& options) {
  auto writer = std::make_unique<actors::RecordWriter>(out, header);
  options.keep_record = false;
  options.record = true;
  options.record_sinks.clear();
  for (std::size_t f = 0; f < header.figures.size(); ++f)
    options.record_sinks.push_back(writer->figure(f));
  return writer;
}

}  // namespace labansim::app

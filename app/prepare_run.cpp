// `labansim run`'s preparation (app/run.hpp): the score read and checked, its engines,
// policy and simulation options; shared by run, replay and verify.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "actors/record_file.hpp"
#include "actors/register_engine.hpp"
#include "app/input_file.hpp"
#include "app/run.hpp"
#include "app/run_checks.hpp"
#include "frontends/read_program.hpp"

namespace labansim::app {
namespace {

namespace fs = std::filesystem;
using messages::Rational;

std::optional<Rational> rate_of(const RunOptions& o) {
  if (o.rate <= 0) return std::nullopt;
  return messages::make_rational(static_cast<__int128>(std::llround(o.rate * 1000)), 1000);
}

/// What is refused before anything is opened: a file with no figure, a run over its budget.
Result<void> check_fits(const messages::Program& program, const RunOptions& o) {
  if (program.figures.empty()) {
    Diagnostics d;
    d.add(no_figure(o.score));
    return failure(std::move(d));
  }
  return check_budget(program, o.score, rate_of(o), o.limits, !o.trace.empty());
}

}  // namespace

std::variant<PreparedRun, int> prepare_run(const RunOptions& o) {
  int failed = 0;
  const auto input = o.score_text
                         ? o.score_text
                         : read_input_or_report(o.score, o.limits.input, std::cerr, failed);
  if (!input) return failed;
  const std::string& text = *input;
  frontends::ReadOptions read_options;
  if (o.bpm > 0) read_options.bpm = messages::make_rational(std::llround(o.bpm * 1000), 1000);
  read_options.max_bytes = o.limits.input;
  auto reading = frontends::read_program(o.score, text, read_options);
  if (!reading) {
    std::cerr << reading.error().render(text);
    return 1;
  }
  std::cerr << frontends::render_warnings(reading.value().warnings, text);
  if (auto fits = check_fits(reading.value().program, o); !fits) {
    std::cerr << fits.error().render(text);
    return 1;
  }
  messages::Program program = std::move(reading).value().program;
  actors::ExecutionOptions exec;
  exec.easing = o.easing == "smoothstep"     ? actors::Easing::smoothstep
                : o.easing == "smootherstep" ? actors::Easing::smootherstep
                                             : actors::Easing::identity;
  actors::InterpretOptions interp;
  interp.convention = program.settings.convention.value_or(messages::CoordinateConvention::cube);
  interp.shape_paths =
      o.shape_paths == "cubic" ? actors::ShapePaths::cubic : actors::ShapePaths::linear;
  network::SimulationOptions options;
  options.threads = o.threads;
  options.record = false;
  options.frame_rate = rate_of(o);
  const std::string dir = fs::path(o.score).parent_path().string();
  return PreparedRun{
      text, actors::text_hash(text), std::move(program),
      [interp, exec] { return std::make_shared<actors::RegisterEngine>(interp, exec); },
      std::shared_ptr<const monitor::PriorityPolicy>(monitor::make_policy(o.policy, monitor::PolicyParameters{o.seed})), options,
      dir};
}

Result<network::SimulationResult> simulate(PreparedRun& p, int&) {
  return network::simulate(p.program, p.dir, p.options, p.make_engine, p.policy);
}

}  // namespace labansim::app

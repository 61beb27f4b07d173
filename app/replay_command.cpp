// `labansim replay RUN.lsr --out DIR` and `labansim replay RUN.lsr --actor NAME [--figure F]`
// (docs/record.md "Replay"): the run rebuilt from its record, its outputs written as the run
// wrote them; or one actor run alone from its inbox. Either stops at the first message that
// differs from the record's (exit 1, the message, the field and both values).
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/record_input.hpp"
#include "messages/actor_name.hpp"

namespace labansim::app {
namespace {

struct ReplayOptions {
  std::string record;
  std::string out = "out";
  std::string actor;
  std::string figure;
  std::string progress = "auto";
};

Diagnostics divergence_error(const std::string& file, const network::Divergence& d) {
  return record_error(file, "the replay parts from the record at " + network::describe(d), "", "");
}

// The run the record is of, checked against it.
Result<PreparedRun> prepared(const LoadedRecord& r, const RunOptions& o) {
  auto p = prepare_run(o);
  if (std::holds_alternative<int>(p))
    return failure(record_error(r.path, "the record's score does not read", "a valid score", ""));
  if (auto c = check_run(r, std::get<PreparedRun>(p)); !c) return failure(c.error());
  return std::move(std::get<PreparedRun>(p));
}

int replay_one(const LoadedRecord& r, const ReplayOptions& o) {
  const auto id = messages::actor_named(o.actor);
  if (!id || *id == messages::kMonitor) {
    std::cerr
        << record_error(r.path, "unknown actor", "progression or a joint's name", o.actor).render();
    return 1;
  }
  std::size_t figure = 0;
  if (!o.figure.empty()) {
    for (figure = 0; figure < r.header.figures.size(); ++figure)
      if (r.header.figures[figure].name == o.figure) break;
    if (figure == r.header.figures.size()) {
      std::cerr
          << record_error(r.path, "unknown figure", "a figure of the record", o.figure).render();
      return 1;
    }
  }
  auto p = prepared(r, options_of(r.header, o.out));
  if (!p) return std::cerr << p.error().render(), 1;
  auto networks = network::build_networks(p.value().program, p.value().dir, p.value().options,
                                          p.value().make_engine, p.value().policy);
  if (!networks) return std::cerr << networks.error().render(), 1;
  const auto& script = r.scripts[figure].of(*id);
  if (auto d = network::replay_actor(networks.value(), figure, *id, r.scripts[figure])) {
    std::cerr << divergence_error(r.path, *d).render();
    return 1;
  }
  std::cerr << "labansim: replay " << r.path << " --actor " << o.actor << ": " << script.size()
            << " messages taken and sent as recorded\n";
  return 0;
}

int replay(const ReplayOptions& o) {
  auto loaded = load_record(o.record);
  if (!loaded) return std::cerr << loaded.error().render(), 1;
  const LoadedRecord& r = loaded.value();
  if (!o.actor.empty()) return replay_one(r, o);
  RunOptions ro = options_of(r.header, o.out);
  ro.progress = o.progress;
  Simulate by_record = [&r](PreparedRun& p, int& error_exit) -> Result<network::SimulationResult> {
    error_exit = 1;
    if (auto c = check_run(r, p); !c) return failure(c.error());
    auto networks = network::build_networks(p.program, p.dir, p.options, p.make_engine, p.policy);
    if (!networks) return failure(networks.error());
    auto result = network::replay(networks.value(), r.scripts, p.options);
    if (result.divergence) return failure(divergence_error(r.path, *result.divergence));
    return std::move(result.run);
  };
  return run(ro, by_record);
}

}  // namespace

void register_replay_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Rebuild a run from its record (run --record), or run one actor from its inbox");
  cmd->add_option("record", o->record, "The record file")->required();
  cmd->add_option("--out", o->out, "Output folder (default out/)");
  cmd->add_option("--actor", o->actor,
                  "Run only this actor (progression or a joint processor) from the record");
  cmd->add_option("--figure", o->figure, "With --actor: the figure (default the first)");
  cmd->add_option("--progress", o->progress, "Progress bar: auto, always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd->callback([o, &exit_code] { exit_code = replay(*o); });
}

}  // namespace labansim::app

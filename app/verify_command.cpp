// `labansim verify SCORE [--against RUN.lsr] [--threads N...] [--runs K]` (docs/record.md
// "Verify"): runs the score K times on each thread count and compares every run's record,
// message by message, with the first run's (or with the record given); at the first divergence
// it prints where (cycle, step, sender, receiver, type, the time in the score), the field and
// both values, exit 1.
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/record_input.hpp"

namespace labansim::app {
namespace {

struct VerifyOptions {
  RunOptions run;
  std::string against;
  std::vector<int> threads{1};
  int runs = 1;
};

using Reference = std::vector<std::vector<network::ScriptedMessage>>;

// The first message where `run` differs from `reference`, figure by figure.
std::optional<network::Divergence> first_divergence(const Reference& reference,
                                                    const network::SimulationResult& run) {
  for (std::size_t f = 0; f < run.figures.size(); ++f) {
    const auto& record = run.figures[f].record;
    const auto& ref = reference[f];
    const std::string& figure = run.figures[f].name;
    for (std::size_t k = 0; k < std::min(ref.size(), record.size()); ++k) {
      const actors::RecordedMessage m = record[k];
      if (auto d = network::compare(ref[k].message(), m, figure)) return d;
      if (m.receipt_order != ref[k].message().receipt_order) {
        network::Divergence d{figure,
                              m.conversation,
                              m.position,
                              m.from,
                              m.to,
                              "",
                              "receipt order",
                              std::to_string(ref[k].message().receipt_order),
                              std::to_string(m.receipt_order)};
        return d;
      }
    }
    if (ref.size() != record.size()) {
      const actors::RecordedMessage last =
          ref.size() < record.size() ? record[ref.size()] : ref[record.size()].message();
      return network::Divergence{figure,
                                 last.conversation,
                                 last.position,
                                 last.from,
                                 last.to,
                                 "",
                                 "",
                                 std::to_string(ref.size()) + " messages",
                                 std::to_string(record.size()) + " messages"};
    }
  }
  return std::nullopt;
}

Reference reference_of(const network::SimulationResult& r) {
  Reference out(r.figures.size());
  for (std::size_t f = 0; f < r.figures.size(); ++f) {
    for (std::size_t k = 0; k < r.figures[f].record.size(); ++k) {
      const actors::RecordedMessage m = r.figures[f].record[k];
      out[f].push_back(network::ScriptedMessage{m, std::string(m.fields), false});
    }
  }
  return out;
}

int verify(VerifyOptions o) {
  std::optional<LoadedRecord> record;
  if (!o.against.empty()) {
    auto loaded = load_record(o.against);
    if (!loaded) return std::cerr << loaded.error().render(), 1;
    record = std::move(loaded).value();
    const std::string score = o.run.score;
    o.run = options_of(record->header, o.run.out);
    o.run.score = score;
    o.run.score_text.reset();
  }
  auto prepared = prepare_run(o.run);
  if (const int* code = std::get_if<int>(&prepared)) return *code;
  PreparedRun& p = std::get<PreparedRun>(prepared);
  if (record) {
    if (auto c = check_run(*record, p); !c) return std::cerr << c.error().render(), 1;
  }
  p.options.record = true;
  p.options.keep_poses = false;
  std::optional<Reference> reference;
  if (record) reference = record->messages;
  std::size_t messages = 0;
  for (int threads : o.threads) {
    for (int k = 0; k < o.runs; ++k) {
      p.options.threads = threads;
      auto r = network::simulate(p.program, p.dir, p.options, p.make_engine, p.policy);
      if (!r) return std::cerr << r.error().render(), 2;
      if (!reference) {
        reference = reference_of(r.value());
        continue;
      }
      if (auto d = first_divergence(*reference, r.value())) {
        std::cerr << o.run.score << ": error: the run on " << threads << " thread(s), run " << k + 1
                  << ", parts from " << (record ? o.against : "the first run") << " at "
                  << network::describe(*d) << "\n";
        return 1;
      }
    }
  }
  for (const auto& f : *reference) messages += f.size();
  std::cerr << "labansim: verify " << o.run.score << ": " << messages << " messages, the same on";
  for (int t : o.threads) std::cerr << " " << t;
  std::cerr << " thread(s), " << o.runs << " run(s) each\n";
  return 0;
}

}  // namespace

void register_verify_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Run a score again (several thread counts, several times) and compare the records");
  cmd->add_option("score", o->run.score, "The score file")->required();
  cmd->add_option("--against", o->against, "A record to compare with (run --record)");
  cmd->add_option("--threads", o->threads, "Thread counts to run on (default 1)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--runs", o->runs, "Runs per thread count (default 1)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--rate", o->run.rate, "As for run")->check(CLI::Range(0.001, 10000.0));
  cmd->add_option("--bpm", o->run.bpm, "As for run")->check(CLI::Range(1.0, 10000.0));
  std::vector<std::string> names;
  for (auto n : monitor::policy_names()) names.emplace_back(n);
  cmd->add_option("--policy", o->run.policy, "As for run")->check(CLI::IsMember(names));
  cmd->add_option("--seed", o->run.seed, "As for run");
  cmd->add_option("--easing", o->run.easing, "As for run")
      ->check(CLI::IsMember({"identity", "smoothstep", "smootherstep"}));
  cmd->add_option("--shape-paths", o->run.shape_paths, "As for run")
      ->check(CLI::IsMember({"linear", "cubic"}));
  cmd->callback([o, &exit_code] { exit_code = verify(*o); });
}

}  // namespace labansim::app

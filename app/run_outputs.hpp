#pragma once
// The options of `labansim run` and its output files (docs/cli.md "Output files"): every
// output an AtomicFile, opened before the simulation and committed together.
#include <filesystem>
#include <memory>
#include <string>
#include <iostream>
#include <vector>

#include "app/budget.hpp"
#include "app/run_checks.hpp"
#include "exporters/atomic_file.hpp"
#include "exporters/bvh.hpp"
#include "exporters/spooled_file.hpp"
#include "exporters/temporaries.hpp"
#include "messages/program.hpp"

namespace labansim::app {

struct RunOptions {
  std::string score;
  double rate = 0;  // 0: the score's
  std::string out = "out";
  std::string frames, bvh, report, trace;
  std::string gltf;  // empty: none
  std::string metrics;  // empty: none
  int threads = 1;
  std::string policy = "paper";
  std::uint64_t seed = 1;  // `random`'s
  std::string easing = "identity";
  std::string shape_paths = "linear";
  std::string progress = "auto";
  double bpm = 0;  // 0: LINTEL's (LED scores)
  Limits limits;
};

/// The run's output files, each an AtomicFile: opened before the simulation, committed together.
/// Destroyed uncommitted (any error), the temporaries go, and so does an output folder that this
/// run created and left empty.
class Outputs {
 public:
  explicit Outputs(const RunOptions& o) : o_(o) {}
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  ~Outputs() {
    if (committed_) return;
    frames.reset();
    bvh.clear();
    report.reset();
    trace.reset();
    std::error_code ec;
    for (const auto& dir : created_)
      if (std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
    exporters::forget_created_folder();
  }

  /// Creates the output folder if needed and every temporary; false (with a message on stderr)
  /// when one cannot be made.
  bool open(const messages::Program& program) {
    const std::filesystem::path out(o_.out);
    const std::string stem = std::filesystem::path(o_.score).stem().string();
    auto path = [&](const std::string& given, const std::string& name) {
      return given.empty() ? out / name : std::filesystem::path(given);
    };
    std::vector<std::filesystem::path> targets{path(o_.frames, stem + ".frames.jsonl")};
    std::vector<std::string> options{"--frames"};
    for (const auto& fig : program.figures) {
      targets.push_back(
          exporters::bvh_path_for(path(o_.bvh, stem + ".bvh"), fig.name, program.figures.size()));
      options.push_back("--bvh");
    }
    targets.push_back(path(o_.report, stem + ".report.txt"));
    options.push_back("--report");
    if (!o_.trace.empty()) {
      targets.push_back(std::filesystem::path(o_.trace));
      options.push_back("--trace");
    }
    if (auto checked = check_output_paths(targets, options); !checked) {
      std::cerr << checked.error().render();
      return false;
    }
    if (!make_folders(targets)) return false;
    frames = std::make_unique<exporters::AtomicFile>(targets.front());
    for (std::size_t i = 0; i < program.figures.size(); ++i)
      bvh.push_back(std::make_unique<exporters::SpooledFile>(targets[1 + i]));
    report = std::make_unique<exporters::SpooledFile>(targets[1 + program.figures.size()]);
    if (!o_.trace.empty()) trace = std::make_unique<exporters::AtomicFile>(targets.back());
    bool ok = true;
    for (exporters::AtomicFile* f : all()) {
      if (f->ok()) continue;
      std::cerr << f->commit().error().render();  // the reason it could not be opened
      ok = false;
    }
    for (auto* spooled : spools()) ok = ok && spooled->ok();
    return ok;
  }

  /// Checks every stream, then renames every temporary over its target.
  bool commit() {
    for (exporters::AtomicFile* f : all()) {
      f->stream().flush();
      if (!f->stream()) {
        std::cerr << f->target().string() << ": error: cannot write the output\n";
        return false;
      }
    }
    for (exporters::AtomicFile* f : all()) {
      if (auto c = f->commit(); !c) {
        std::cerr << c.error().render();
        return false;
      }
    }
    committed_ = true;
    exporters::forget_created_folder();
    return true;
  }

  std::unique_ptr<exporters::AtomicFile> frames, trace;
  /// The outputs whose heads are written after the simulation (their bodies spooled meanwhile).
  std::vector<std::unique_ptr<exporters::SpooledFile>> bvh;
  std::unique_ptr<exporters::SpooledFile> report;

 private:
  std::vector<exporters::AtomicFile*> all() {
    std::vector<exporters::AtomicFile*> v{frames.get()};
    for (auto& b : bvh) v.push_back(&b->file());
    v.push_back(&report->file());
    if (trace) v.push_back(trace.get());
    return v;
  }
  std::vector<exporters::SpooledFile*> spools() {
    std::vector<exporters::SpooledFile*> v;
    for (auto& b : bvh) v.push_back(b.get());
    v.push_back(report.get());
    return v;
  }

  /// The output folder, made when missing (each folder made is remembered for removal on
  /// failure), and no stale temporary beside any target.
  bool make_folders(const std::vector<std::filesystem::path>& targets) {
    auto made = make_output_folder(o_.out);
    if (!made) {
      std::cerr << made.error().render();
      return false;
    }
    created_ = std::move(made).value();
    remove_stale_temporaries_beside(targets);
    return true;
  }

  const RunOptions& o_;
  std::vector<std::filesystem::path> created_;  // deepest first
  bool committed_ = false;
};

}  // namespace labansim::app

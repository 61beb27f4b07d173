#include "app/run_outputs.hpp"

#include <iostream>

#include "app/run_checks.hpp"
#include "exporters/bvh.hpp"
#include "exporters/temporaries.hpp"

namespace labansim::app {

namespace fs = std::filesystem;

Outputs::~Outputs() {
  if (committed_) return;
  frames.reset();
  bvh.clear();
  report.reset();
  trace.reset();
  record.reset();
  scratch_record_.reset();
  std::error_code ec;
  for (const auto& dir : created_)
    if (fs::is_empty(dir, ec)) fs::remove(dir, ec);
  exporters::forget_created_folder();
}

bool Outputs::open(const messages::Program& program) {
  const fs::path out(o_.out);
  const std::string stem = fs::path(o_.score).stem().string();
  auto path = [&](const std::string& given, const std::string& name) {
    return given.empty() ? out / name : fs::path(given);
  };
  std::vector<fs::path> targets{path(o_.frames, stem + ".frames.jsonl")};
  std::vector<std::string> options{"--frames"};
  for (const auto& fig : program.figures) {
    targets.push_back(
        exporters::bvh_path_for(path(o_.bvh, stem + ".bvh"), fig.name, program.figures.size()));
    options.push_back("--bvh");
  }
  targets.push_back(path(o_.report, stem + ".report.txt"));
  options.push_back("--report");
  if (!o_.trace.empty()) {
    targets.push_back(fs::path(o_.trace));
    options.push_back("--trace");
  }
  if (!o_.record.empty()) {
    targets.push_back(fs::path(o_.record));
    options.push_back("--record");
  }
  if (auto checked = check_output_paths(targets, options); !checked) {
    std::cerr << checked.error().render();
    return false;
  }
  if (!make_folders(targets)) return false;
  std::size_t next = 0;
  frames = std::make_unique<exporters::AtomicFile>(targets[next++]);
  for (std::size_t i = 0; i < program.figures.size(); ++i)
    bvh.push_back(std::make_unique<exporters::SpooledFile>(targets[next++]));
  report = std::make_unique<exporters::SpooledFile>(targets[next++]);
  if (!o_.trace.empty()) trace = std::make_unique<exporters::AtomicFile>(targets[next++]);
  if (!o_.record.empty()) record = std::make_unique<exporters::AtomicFile>(targets[next++]);
  if (trace && !record)
    scratch_record_ = std::make_unique<exporters::AtomicFile>(fs::path(o_.trace + ".record"));
  bool ok = true;
  std::vector<exporters::AtomicFile*> files = all();
  if (scratch_record_) files.push_back(scratch_record_.get());
  for (exporters::AtomicFile* f : files) {
    if (f->ok()) continue;
    std::cerr << f->commit().error().render();  // the reason it could not be opened
    ok = false;
  }
  for (auto* spooled : spools()) ok = ok && spooled->ok();
  return ok;
}

bool Outputs::commit() {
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

std::vector<exporters::AtomicFile*> Outputs::all() {
  std::vector<exporters::AtomicFile*> v{frames.get()};
  for (auto& b : bvh) v.push_back(&b->file());
  v.push_back(&report->file());
  if (trace) v.push_back(trace.get());
  if (record) v.push_back(record.get());
  return v;
}

std::vector<exporters::SpooledFile*> Outputs::spools() {
  std::vector<exporters::SpooledFile*> v;
  for (auto& b : bvh) v.push_back(b.get());
  v.push_back(report.get());
  return v;
}

bool Outputs::make_folders(const std::vector<fs::path>& targets) {
  auto made = make_output_folder(o_.out);
  if (!made) {
    std::cerr << made.error().render();
    return false;
  }
  created_ = std::move(made).value();
  remove_stale_temporaries_beside(targets);
  return true;
}

}  // namespace labansim::app

#include "app/run_checks.hpp"

#include <cmath>
#include <system_error>

#include "exporters/temporaries.hpp"

namespace labansim::app {
namespace {

namespace fs = std::filesystem;

Diagnostics path_error(const fs::path& path, std::string message) {
  Diagnostic d;
  d.file = path.string();
  d.message = std::move(message);
  Diagnostics all;
  all.add(std::move(d));
  return all;
}

/// The path as the file system will resolve it, as far as it exists.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(p, ec);
  if (ec) r = fs::absolute(p, ec).lexically_normal();
  return r;
}

}  // namespace

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double x = 0;
        try {
          x = std::stod(text);
        } catch (const std::exception&) {
          return "not a number: " + text;
        }
        return std::isfinite(x) ? std::string() : "not a finite number: " + text;
      },
      "FINITE");
}

void add_input_limit(CLI::App& cmd, Limits& limits) {
  cmd.add_option("--max-input", limits.input,
                 "Largest input file, bytes (default 8 MiB; units: k, m, g)")
      ->transform(CLI::AsSizeValue(false));
}

void add_run_limits(CLI::App& cmd, Limits& limits) {
  cmd.add_option("--max-frames", limits.frames,
                 "Most output frames a run may have (default 1000000)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--max-memory", limits.memory,
                 "Most memory a run may be estimated to need, bytes (default 4 GiB; units: k, m, "
                 "g, t)")
      ->transform(CLI::AsSizeValue(false));
  cmd.add_option("--max-output", limits.output,
                 "Most bytes the outputs may be estimated to take together (default 4 GiB)")
      ->transform(CLI::AsSizeValue(false));
  add_input_limit(cmd, limits);
}

Diagnostic no_figure(const std::string& file) {
  Diagnostic d;
  d.file = file;
  d.message = "the file has no figure: nothing to simulate";
  d.expected = "a figure (`figure NAME { ... }`)";
  d.found = "none";
  return d;
}

Result<void> check_output_paths(const std::vector<fs::path>& targets,
                                const std::vector<std::string>& options) {
  std::vector<fs::path> seen;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    std::error_code ec;
    if (fs::is_directory(targets[i], ec))
      return failure(path_error(targets[i], "is a directory, not a file (" + options[i] + ")"));
    const fs::path r = resolved(targets[i]);
    for (std::size_t j = 0; j < seen.size(); ++j) {
      std::error_code same_ec;
      if (seen[j] == r || fs::equivalent(targets[j], targets[i], same_ec))
        return failure(path_error(targets[i], "is the output of both " + options[j] + " and " +
                                                  options[i] +
                                                  " (expected a different file for each)"));
    }
    seen.push_back(r);
  }
  return boost::outcome_v2::success();
}

Result<std::vector<fs::path>> make_output_folder(const fs::path& out) {
  std::vector<fs::path> created;
  std::error_code ec;
  if (fs::exists(out, ec)) return created;
  for (fs::path p = out; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    created.push_back(p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(out, ec);
  if (ec) return failure(path_error(out, "cannot create the output folder: " + ec.message()));
  exporters::register_created_folder(out, static_cast<int>(created.size()));
  return created;
}

void remove_stale_temporaries_beside(const std::vector<fs::path>& targets) {
  for (const auto& t : targets)
    exporters::remove_stale_temporaries(t.parent_path().empty() ? fs::path(".") : t.parent_path());
}

}  // namespace labansim::app

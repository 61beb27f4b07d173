// `labansim convert FILE --to score`: the program a front end makes of a file (a gesture, an
// LED score, a score), printed in the score language's canonical form, exactly what
// `labansim fmt` prints of it (docs/frontends.md).
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/input_file.hpp"
#include "app/run_checks.hpp"
#include "frontends/read_program.hpp"
#include "notation/printer.hpp"

namespace labansim::app {
namespace {

struct ConvertOptions {
  std::string file;
  std::string to = "score";
  double bpm = 0;  // 0: LINTEL's (LED scores)
  Limits limits;
};

int run_convert(const ConvertOptions& o) {
  int failed = 0;
  const auto input = read_input_or_report(o.file, o.limits.input, std::cerr, failed);
  if (!input) return failed;
  const std::string& text = *input;
  frontends::ReadOptions options;
  options.max_bytes = o.limits.input;
  if (o.bpm > 0) options.bpm = messages::make_rational(std::llround(o.bpm * 1000), 1000);
  auto reading = frontends::read_program(o.file, text, options);
  if (!reading) {
    std::cerr << reading.error().render(text);
    return 1;
  }
  std::cerr << frontends::render_warnings(reading.value().warnings, text);
  std::cout << notation::print(reading.value().program);
  std::cout.flush();
  return std::cout ? 0 : 2;
}

}  // namespace

void register_convert_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ConvertOptions>();
  auto* cmd = app.add_subcommand(
      "convert",
      "Print the program a gesture (.json), an LED score (.lbn) or a score compiles into, in "
      "the score language's canonical form (what was not compiled is listed on stderr)");
  cmd->add_option("FILE", o->file, "the file to convert")->required();
  cmd->add_option("--to", o->to, "the output notation")->check(CLI::IsMember({"score"}));
  cmd->add_option("--bpm", o->bpm, "LED scores: beats per minute (default LINTEL's, 124)")
      ->check(finite_number())
      ->check(CLI::Range(1.0, 10000.0));
  add_input_limit(*cmd, o->limits);
  cmd->callback([o, &exit_code] { exit_code = run_convert(*o); });
}

}  // namespace labansim::app

// `labansim check FILE...` and `labansim fmt FILE [--in-place]`: the score language on the
// command line (docs/language.md "Commands").
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/input_file.hpp"
#include "app/run_checks.hpp"
#include "frontends/read_program.hpp"
#include "notation/parser.hpp"
#include "notation/printer.hpp"
#include "notation/score.hpp"

namespace labansim::app {
namespace {

/// Writes `text` to a temporary file next to `path`, then renames it over `path`, so that a
/// reader sees either the old or the new file, never half of one.
bool replace_file(const std::string& path, const std::string& text, std::string& why) {
  std::string tmp = path + ".fmt-XXXXXX";
  std::vector<char> name(tmp.begin(), tmp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    why = std::strerror(errno);
    return false;
  }
  tmp.assign(name.data());
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) ::fchmod(fd, st.st_mode & 07777);
  std::size_t done = 0;
  bool ok = true;
  while (done < text.size()) {
    const auto n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (ok && ::fsync(fd) != 0) ok = false;
  if (::close(fd) != 0) ok = false;
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) ok = false;
  if (!ok) {
    why = std::strerror(errno);
    ::unlink(tmp.c_str());
  }
  return ok;
}

struct CheckOptions {
  std::vector<std::string> files;
  double bpm = 0;  // 0: LINTEL's (LED scores)
  bool strict = false;
  Limits limits;
};

struct FmtOptions {
  std::string file;
  bool in_place = false;
  Limits limits;
};


int run_check(const CheckOptions& o) {
  int rc = 0;
  for (const auto& file : o.files) {
    int failed = 0;
    const auto input = read_input_or_report(file, o.limits.input, std::cerr, failed);
    if (!input) return failed;
    const std::string& text = *input;
    frontends::ReadOptions read_options;
    if (o.bpm > 0) read_options.bpm = messages::make_rational(std::llround(o.bpm * 1000), 1000);
    read_options.max_bytes = o.limits.input;
    auto program = frontends::read_program(file, text, read_options);
    if (!program) {
      std::cerr << program.error().render(text);
      rc = 1;
      continue;
    }
    auto& warnings = program.value().warnings;
    if (program.value().program.figures.empty()) warnings.add(no_figure(file));  // a warning here (docs/cli.md)
    std::cerr << frontends::render_warnings(warnings, text);
    if (o.strict && !warnings.empty()) rc = 1;
  }
  return rc;
}

int run_fmt(const FmtOptions& o) {
  int failed = 0;
  const auto input = read_input_or_report(o.file, o.limits.input, std::cerr, failed);
  if (!input) return failed;
  const std::string& text = *input;
  auto program = notation::read_score(text, o.file);
  if (!program) {
    std::cerr << program.error().render(text);
    return 1;
  }
  const std::string canonical = notation::print(program.value());
  if (!o.in_place) {
    std::cout << canonical;
    std::cout.flush();
    return std::cout ? 0 : 2;
  }
  if (canonical == text) return 0;
  std::size_t comments = 0;
  notation::ParseOptions po;
  po.comment_count = &comments;
  (void)notation::parse(text, o.file, po);
  if (comments > 0) {
    // The canonical printer does not keep comments (docs/language.md): refuse to lose them.
    std::cerr << o.file << ": error: the file has " << comments
              << " comment(s), which fmt does not keep; not rewritten (run fmt without "
                 "--in-place to see the canonical text)\n";
    return 2;
  }
  std::string why;
  if (!replace_file(o.file, canonical, why)) {
    std::cerr << o.file << ": error: cannot rewrite the file (" << why << ")\n";
    return 2;
  }
  return 0;
}

}  // namespace

void register_notation_commands(CLI::App& app, int& exit_code) {
  auto check_options = std::make_shared<CheckOptions>();
  auto* check = app.add_subcommand(
      "check",
      "Parse and validate scores; silent with exit 0 when all are valid, else the "
      "errors on stderr and exit 1");
  check->add_option("FILE", check_options->files,
                    "score files (scores, gesture .json, LED .lbn)")->required();
  check->add_option("--bpm", check_options->bpm,
                    "LED scores: beats per minute (default LINTEL's, 124)")
      ->check(finite_number())
      ->check(CLI::Range(1.0, 10000.0));
  check->add_flag("--strict", check_options->strict,
                  "exit 1 when a file has a warning (a file with no figure, what a front end "
                  "did not compile)");
  add_input_limit(*check, check_options->limits);
  check->callback([check_options, &exit_code] { exit_code = run_check(*check_options); });

  auto fmt_options = std::make_shared<FmtOptions>();
  auto* fmt = app.add_subcommand("fmt", "Print a score in canonical form on stdout");
  fmt->add_option("FILE", fmt_options->file, "score file")->required();
  fmt->add_flag("--in-place", fmt_options->in_place,
                "rewrite FILE atomically instead of printing (refused if it has comments)");
  add_input_limit(*fmt, fmt_options->limits);
  fmt->callback([fmt_options, &exit_code] { exit_code = run_fmt(*fmt_options); });
}

}  // namespace labansim::app

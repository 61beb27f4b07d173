#include "study/plan.hpp"

#include <charconv>
#include <map>
#include <sstream>

#include "monitor/priority.hpp"

namespace labansim::study {
namespace {

Diagnostic problem(const std::string& file, int line, int column, std::string message,
                   std::string expected, std::string found) {
  Diagnostic d;
  d.file = file;
  d.position.line = line;
  d.position.column = column;
  d.message = std::move(message);
  d.expected = std::move(expected);
  d.found = std::move(found);
  return d;
}

std::optional<std::uint64_t> decimal(std::string_view s) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::string stem_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

}  // namespace

Result<SeedRange> parse_seed_range(const std::string& text) {
  const auto dots = text.find("..");
  const auto first = decimal(std::string_view(text).substr(0, dots));
  const auto last = dots == std::string::npos ? first : decimal(std::string_view(text).substr(dots + 2));
  if (first && last && *first <= *last && *last - *first < 100000) return SeedRange{*first, *last};
  Diagnostics d;
  d.add(problem("--seeds", 0, 0, "not a range of seeds", "N or A..B, decimal, A <= B, at most 100000 seeds",
                "\"" + text + "\""));
  return failure(std::move(d));
}

bool takes_seed(const std::string& policy) {
  const auto p = monitor::make_policy(policy);
  return p && !p->parameters().empty();
}

std::vector<StudyRun> plan_runs(const std::vector<std::string>& scores,
                                const std::vector<std::string>& policies, const SeedRange& seeds) {
  std::vector<StudyRun> runs;
  std::map<std::string, int> stems;
  for (const auto& score : scores) {
    const std::string stem = stem_of(score);
    const int n = ++stems[stem];
    const std::string base = "runs/" + stem + (n == 1 ? "" : "-" + std::to_string(n)) + "/";
    for (const auto& policy : policies) {
      if (!takes_seed(policy)) {
        runs.push_back({score, policy, std::nullopt, base + policy});
        continue;
      }
      for (std::uint64_t s = seeds.first; s <= seeds.last; ++s)
        runs.push_back({score, policy, s, base + policy + "-" + std::to_string(s)});
    }
  }
  return runs;
}

std::vector<std::string> run_arguments(const std::string& binary, const std::string& study_dir,
                                       const StudyRun& run) {
  const std::string out = study_dir + "/" + run.folder;
  std::vector<std::string> a{binary, "run", run.score, "--policy", run.policy};
  if (run.seed) a.insert(a.end(), {"--seed", std::to_string(*run.seed)});
  a.insert(a.end(), {"--out", out, "--metrics", out + "/metrics.json", "--progress", "never"});
  return a;
}

std::string shell_line(const std::vector<std::string>& arguments, const std::string& log) {
  const auto quote = [](const std::string& s) {
    const bool plain = !s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMN"
                                                         "OPQRSTUVWXYZ0123456789_-./=:,+") ==
                                         std::string::npos;
    if (plain) return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string line;
  for (const auto& a : arguments) line += (line.empty() ? "" : " ") + quote(a);
  return line + " 2> " + quote(log);
}

std::string plan_text(const std::vector<StudyRun>& runs) {
  std::string text;
  for (const auto& r : runs) {
    text += r.score + "\t" + r.policy + "\t" + (r.seed ? std::to_string(*r.seed) : "-") + "\t" +
            r.folder + "\n";
  }
  return text;
}

Result<std::vector<StudyRun>> read_plan(const std::string& path, const std::string& text) {
  std::vector<StudyRun> runs;
  Diagnostics d;
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::vector<std::string> f;
    std::size_t at = 0;
    for (auto tab = line.find('\t'); tab != std::string::npos; tab = line.find('\t', at)) {
      f.push_back(line.substr(at, tab - at));
      at = tab + 1;
    }
    f.push_back(line.substr(at));
    const auto seed = f.size() == 4 && f[2] != "-" ? decimal(f[2]) : std::nullopt;
    if (f.size() != 4 || !monitor::make_policy(f[1]) || (f[2] != "-" && !seed) || f[3].empty()) {
      d.add(problem(path, number, 1, "not a run of a study plan",
                    "score, a known policy, a seed or -, a folder, separated by tabs", line));
      continue;
    }
    runs.push_back({f[0], f[1], f[2] == "-" ? std::nullopt : seed, f[3]});
  }
  if (!d.empty()) return failure(std::move(d));
  return runs;
}

}  // namespace labansim::study

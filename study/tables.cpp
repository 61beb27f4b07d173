#include "study/tables.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "exporters/number_format.hpp"

namespace labansim::study {
namespace {

// Which way a metric is better (docs/metrics.md); 0: neither (a count of work, a difference).
int better(const std::string& metric) {
  static const std::set<std::string> higher{"instructions_finished_count", "contacts_made_count",
                                            "contacts_maintained_count"};
  static const std::set<std::string> neither{"cycles_count", "messages_count", "frames_count",
                                             "pose_difference_from_paper_m"};
  if (higher.count(metric)) return 1;
  return neither.count(metric) ? 0 : -1;
}

// A column of a score's table: one policy, its runs' metrics averaged over their seeds.
struct Column {
  std::string label;
  std::vector<std::string> names;
  std::vector<double> sums;
  int runs = 0;
};

std::vector<Column> columns_of(const std::vector<RunResult>& results, const std::string& score) {
  std::vector<Column> columns;
  for (const auto& r : results) {
    if (r.run.score != score) continue;
    auto it = std::find_if(columns.begin(), columns.end(),
                           [&](const Column& c) { return c.label == r.run.policy; });
    if (it == columns.end()) {
      it = columns.insert(columns.end(), Column{r.run.policy, {}, {}, 0});
      for (const auto& m : r.metrics) it->names.push_back(m.name);
      it->sums.assign(it->names.size(), 0.0);
    }
    ++it->runs;
    for (std::size_t i = 0; i < r.metrics.size() && i < it->sums.size(); ++i)
      it->sums[i] += r.metrics[i].value;
  }
  for (auto& c : columns)
    if (c.runs > 1) c.label += " (mean of " + std::to_string(c.runs) + " seeds)";
  return columns;
}

std::string score_table(const std::vector<RunResult>& results, const std::string& score) {
  const auto columns = columns_of(results, score);
  std::string md = "| metric |";
  for (const auto& c : columns) md += " " + c.label + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md += "---:|";
  md += "\n";
  std::size_t rows = 0;
  for (const auto& c : columns) rows = std::max(rows, c.names.size());
  for (std::size_t m = 0; m < rows; ++m) {
    const std::string name = columns.front().names.size() > m ? columns.front().names[m] : "";
    std::vector<double> v;
    for (const auto& c : columns) v.push_back(m < c.sums.size() ? c.sums[m] / c.runs : 0.0);
    const double best = better(name) > 0 ? *std::max_element(v.begin(), v.end())
                                         : *std::min_element(v.begin(), v.end());
    const bool differ = *std::max_element(v.begin(), v.end()) != *std::min_element(v.begin(), v.end());
    md += "| " + name + " |";
    for (double x : v) {
      const std::string text = exporters::number_text(x, 6);
      md += better(name) != 0 && differ && x == best ? " **" + text + "** |" : " " + text + " |";
    }
    md += "\n";
  }
  return md;
}

}  // namespace

std::string label_of(const StudyRun& run) {
  return run.policy + (run.seed ? " seed=" + std::to_string(*run.seed) : "");
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_table(const std::vector<RunResult>& results) {
  std::string csv = "score,policy,seed,metric,value,where,when\n";
  for (const auto& r : results) {
    const std::string head = csv_field(r.run.score) + "," + csv_field(r.run.policy) + "," +
                             (r.run.seed ? std::to_string(*r.run.seed) : "") + ",";
    for (const auto& m : r.metrics) {
      csv += head + csv_field(m.name) + "," + exporters::number_text(m.value, 9) + "," +
             csv_field(m.where) + "," + csv_field(m.when) + "\n";
    }
  }
  return csv;
}

std::string markdown_tables(const std::vector<RunResult>& results,
                            const std::vector<ScoreDifference>& largest,
                            const std::vector<StudyRun>& failed) {
  std::string md = "# Study\n\nBest value of a metric in bold (docs/metrics.md says which way is "
                   "better); policies with seeds show the mean over their seeds.\n";
  std::vector<std::string> scores;
  for (const auto& r : results)
    if (std::find(scores.begin(), scores.end(), r.run.score) == scores.end())
      scores.push_back(r.run.score);
  for (const auto& score : scores) {
    md += "\n## " + score + "\n\n" + score_table(results, score);
    const auto d = std::find_if(largest.begin(), largest.end(),
                                [&](const ScoreDifference& s) { return s.score == score; });
    if (d == largest.end() || d->difference.metres == 0) {
      md += "\nEvery run gives the same poses.\n";
      continue;
    }
    md += "\nLargest pose difference: " + exporters::number_text(d->difference.metres, 6) +
          " m between " + d->first + " and " + d->second + ", at " + d->difference.where +
          ", time " + d->difference.when + ".\n";
  }
  if (!failed.empty()) {
    md += "\n## Failed runs\n\n";
    for (const auto& f : failed) md += "- " + f.score + " under " + label_of(f) + "\n";
  }
  return md;
}

}  // namespace labansim::study

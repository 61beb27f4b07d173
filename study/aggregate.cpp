#include "study/aggregate.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "exporters/number_format.hpp"
#include "study/tables.hpp"

namespace labansim::study {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::optional<std::string> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One frame of a run: its exact time and every figure's joints, "figure joint" -> position.
struct PoseFrame {
  std::string time;
  std::vector<std::pair<std::string, glm::dvec3>> joints;
};

void add_joints(const Json& joints, const std::string& figure, PoseFrame& f) {
  for (const auto& [name, xyz] : joints.items())
    f.joints.emplace_back(figure + " " + name, glm::dvec3(xyz[0], xyz[1], xyz[2]));
}

// The frames file of a run folder (the one *.frames.jsonl in it), empty when none is readable.
std::vector<PoseFrame> read_frames(const fs::path& folder) {
  std::vector<PoseFrame> frames;
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().string().ends_with(".frames.jsonl")) files.push_back(e.path());
  if (files.size() != 1) return frames;
  std::ifstream in(files.front());
  for (std::string line; std::getline(in, line);) {
    const Json j = Json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("time")) return {};
    PoseFrame f{j["time"].get<std::string>(), {}};
    if (j.contains("figure")) add_joints(j["joints"], j["figure"].get<std::string>(), f);
    if (j.contains("figures"))
      for (const auto& [name, fig] : j["figures"].items()) add_joints(fig["joints"], name, f);
    frames.push_back(std::move(f));
  }
  return frames;
}

// The largest joint distance of each frame the two runs share, in frame order.
std::vector<PoseDifference> curve(const std::vector<PoseFrame>& a, const std::vector<PoseFrame>& b) {
  std::vector<PoseDifference> out;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    PoseDifference d{0, "", a[i].time};
    for (std::size_t k = 0; k < a[i].joints.size() && k < b[i].joints.size(); ++k) {
      const double dist = glm::length(a[i].joints[k].second - b[i].joints[k].second);
      if (dist > d.metres) d = {dist, a[i].joints[k].first, a[i].time};
    }
    out.push_back(d);
  }
  return out;
}

PoseDifference difference(const std::vector<PoseFrame>& a, const std::vector<PoseFrame>& b) {
  PoseDifference d;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    for (std::size_t k = 0; k < a[i].joints.size() && k < b[i].joints.size(); ++k) {
      const double dist = glm::length(a[i].joints[k].second - b[i].joints[k].second);
      if (dist > d.metres) d = {dist, a[i].joints[k].first, a[i].time};
    }
  }
  return d;
}

}  // namespace

StudyTables gather(const std::string& study_dir, const std::vector<StudyRun>& runs) {
  StudyTables out;
  out.first_actors = "score,policy,seed,time,figure,processor\n";
  std::vector<RunResult> results;
  std::map<std::string, std::vector<PoseFrame>> poses;  // by folder
  for (const auto& run : runs) {
    const fs::path folder = fs::path(study_dir) / run.folder;
    const auto text = slurp(folder / "metrics.json");
    const Json j = text ? Json::parse(*text, nullptr, false) : Json();
    if (!text || j.is_discarded() || !j.contains("metrics")) {
      out.failed.push_back(run);
      continue;
    }
    RunResult r{run, {}};
    for (const auto& m : j["metrics"]) {
      r.metrics.push_back({m["name"].get<std::string>(), std::stod(m["value"].get<std::string>()),
                           m["where"].get<std::string>(), m["when"].get<std::string>()});
    }
    poses[run.folder] = read_frames(folder);
    if (j.contains("first_actors") && j["first_actors"].is_array()) {
      const std::string head = csv_field(run.score) + "," + csv_field(run.policy) + "," +
                               (run.seed ? std::to_string(*run.seed) : "") + ",";
      for (const auto& a : j["first_actors"]) {
        if (!a.is_object() || !a.contains("time") || !a.contains("figure") || !a.contains("processor"))
          continue;
        out.first_actors += head + csv_field(a["time"].get<std::string>()) + "," +
                            csv_field(a["figure"].get<std::string>()) + "," +
                            csv_field(a["processor"].get<std::string>()) + "\n";
      }
    }
    results.push_back(std::move(r));
  }
  // Each run against its score's `paper` run, and the largest difference of any two runs.
  std::map<std::string, const RunResult*> paper;
  for (const auto& r : results)
    if (r.run.policy == "paper") paper.emplace(r.run.score, &r);
  out.curves = "score,policy,seed,time,metres\n";
  for (auto& r : results) {
    const auto p = paper.find(r.run.score);
    if (p == paper.end()) continue;
    const PoseDifference d = difference(poses[p->second->run.folder], poses[r.run.folder]);
    r.metrics.push_back({"pose_difference_from_paper_m", d.metres, d.where, d.when});
    if (r.run.policy == "paper") continue;
    const std::string head = csv_field(r.run.score) + "," + csv_field(r.run.policy) + "," +
                             (r.run.seed ? std::to_string(*r.run.seed) : "") + ",";
    for (const auto& c : curve(poses[p->second->run.folder], poses[r.run.folder]))
      out.curves += head + csv_field(c.when) + "," + exporters::number_text(c.metres, 9) + "\n";
  }
  std::vector<ScoreDifference> largest;
  for (std::size_t i = 0; i < results.size(); ++i) {
    for (std::size_t k = i + 1; k < results.size(); ++k) {
      if (results[i].run.score != results[k].run.score) continue;
      const PoseDifference d = difference(poses[results[i].run.folder], poses[results[k].run.folder]);
      auto it = std::find_if(largest.begin(), largest.end(),
                             [&](const ScoreDifference& s) { return s.score == results[i].run.score; });
      if (it == largest.end()) it = largest.insert(largest.end(), {results[i].run.score, {}, "", ""});
      if (d.metres > it->difference.metres) *it = {it->score, d, label_of(results[i].run), label_of(results[k].run)};
    }
  }
  out.csv = csv_table(results);
  out.markdown = markdown_tables(results, largest, out.failed);
  return out;
}

}  // namespace labansim::study

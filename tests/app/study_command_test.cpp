// `labansim study` and `labansim run --metrics` as a user runs them (docs/study.md): the same
// tables for --jobs 1 and 2 and through --emit-jobs, GNU parallel and --merge; bad input; the
// plots made from the CSV.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/app/cli_support.hpp"

namespace labansim::test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = LABANSIM_SOURCE_DIR;
const std::string kScores = kSource + "/examples/conflicts/case2_elbow_then_wrist.score " +
                            kSource + "/examples/conflicts/case5_elbow_and_forearm.score";
const std::string kPolicies = " --policy paper,distal-first,round-robin,random --seeds 1..2";

std::string study(const fs::path& out, const std::string& extra) {
  return "study " + kScores + kPolicies + " --out " + out.string() + " --progress never " + extra;
}

TEST(StudyCommand, JobsOneAndTwoGiveTheSameTables) {
  const auto one = fresh_dir("study_jobs1"), two = fresh_dir("study_jobs2");
  ASSERT_EQ(run_labansim(study(one, "--jobs 1")), 0);
  ASSERT_EQ(run_labansim(study(two, "--jobs 2")), 0);
  const std::string csv = slurp(one / "study.csv");
  EXPECT_EQ(csv, slurp(two / "study.csv"));
  EXPECT_EQ(slurp(one / "study.md"), slurp(two / "study.md"));
  EXPECT_EQ(slurp(one / "pose_curves.csv"), slurp(two / "pose_curves.csv"));
  EXPECT_EQ(slurp(one / "first_actors.csv"), slurp(two / "first_actors.csv"));
  // 2 scores x (3 policies + 2 seeds of random) runs, 16 metrics and the pose difference each.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 5 * 17);
  EXPECT_EQ(csv.rfind("score,policy,seed,metric,value,where,when\n", 0), 0u);
  EXPECT_NE(csv.find(",random,2,pose_difference_from_paper_m,"), std::string::npos);
  const std::string md = slurp(one / "study.md");
  EXPECT_NE(md.find("| metric | paper | distal-first | round-robin | random (mean of 2 seeds) |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("Largest pose difference: "), std::string::npos) << md;
}

TEST(StudyCommand, EmittedJobsRunByGnuParallelThenMergedGiveTheSameTables) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel is not installed (scripts/setup.sh --test installs it)";
  const auto local = fresh_dir("study_local"), spread = fresh_dir("study_spread");
  ASSERT_EQ(run_labansim(study(local, "")), 0);
  const fs::path jobs = spread / "jobs.txt";
  fs::create_directories(spread);
  ASSERT_EQ(run_labansim(study(spread, "--emit-jobs " + jobs.string())), 0);
  EXPECT_FALSE(fs::exists(spread / "study.csv"));
  const std::string lines = slurp(jobs);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 10);
  ASSERT_EQ(std::system(("parallel --will-cite -j 2 < " + jobs.string() + " >/dev/null 2>&1").c_str()), 0);
  ASSERT_EQ(run_labansim("study --merge " + spread.string()), 0);
  EXPECT_EQ(slurp(local / "study.csv"), slurp(spread / "study.csv"));
  EXPECT_EQ(slurp(local / "study.md"), slurp(spread / "study.md"));
  EXPECT_EQ(slurp(local / "pose_curves.csv"), slurp(spread / "pose_curves.csv"));
  EXPECT_EQ(slurp(local / "first_actors.csv"), slurp(spread / "first_actors.csv"));
}

TEST(StudyCommand, BadInputIsRefusedWithoutATable) {
  const auto out = fresh_dir("study_bad");
  const std::string base = "study " + kScores + " --out " + out.string() + " --progress never";
  const std::string err = (out.parent_path() / (out.filename().string() + ".err")).string();
  EXPECT_EQ(run_labansim(base + " --policy paper,fastest"), 2);
  EXPECT_EQ(std::system((std::string(LABANSIM_BINARY) + " " + base + " --policy fastest 2> " + err).c_str()) != 0, true);
  const std::string message = slurp(err);
  EXPECT_NE(message.find("unknown policy \"fastest\""), std::string::npos) << message;
  EXPECT_NE(message.find("paper, proximal-first, distal-first, narrowest-scope-first"), std::string::npos);
  EXPECT_EQ(run_labansim(base + " --seeds 3..1"), 2);
  EXPECT_EQ(run_labansim(base + " --seeds x"), 2);
  EXPECT_FALSE(fs::exists(out / "study.csv"));
  EXPECT_EQ(run_labansim("study " + kScores + " --out /proc/labansim_study --progress never"), 2);
  fs::remove(err);
}

TEST(StudyCommand, AScoreThatFailsIsNamedAndTheOthersAreGathered) {
  const auto out = fresh_dir("study_failing");
  fs::create_directories(out);
  const fs::path broken = out / "broken.score";
  { std::ofstream(broken) << "figure mover {\n  stream right wrist {\n    direction two\n"; }
  const std::string cmd = std::string(LABANSIM_BINARY) + " study " + broken.string() + " " +
                          kSource + "/examples/conflicts/case5_elbow_and_forearm.score" +
                          " --policy paper,distal-first --out " + (out / "s").string() +
                          " --progress never 2> " + (out / "err").string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(out / "err");
  EXPECT_NE(err.find("broken.score under paper failed"), std::string::npos) << err;
  EXPECT_NE(slurp(out / "s" / "runs" / "broken" / "paper.log").find("broken.score:3:"), std::string::npos);
  const std::string csv = slurp(out / "s" / "study.csv");
  EXPECT_NE(csv.find("case5_elbow_and_forearm.score,distal-first"), std::string::npos);
  EXPECT_EQ(csv.find("broken.score"), std::string::npos);
  EXPECT_NE(slurp(out / "s" / "study.md").find("## Failed runs"), std::string::npos);
}

TEST(RunMetrics, TheWalksMetricsNameTheRunAndCountItsFrames) {
  const auto out = fresh_dir("run_metrics");
  ASSERT_EQ(run_labansim("run " + kSource + "/examples/walk.score --out " + out.string() +
                         " --metrics " + (out / "m.json").string() + " --progress never"),
            0);
  const auto j = nlohmann::json::parse(slurp(out / "m.json"));
  EXPECT_EQ(j["policy"], "paper");
  EXPECT_EQ(j["parameters"], "");
  std::map<std::string, double> m;
  for (const auto& x : j["metrics"]) m[x["name"]] = std::stod(x["value"].get<std::string>());
  EXPECT_EQ(m.size(), 16u);
  EXPECT_EQ(m["frames_count"], 51);  // 2 s at 25 frames per second, both ends
  // The report's count: the wrists' four and the six the steps dispatch to ankles and feet.
  EXPECT_EQ(m["instructions_finished_count"], 10);
  EXPECT_NE(slurp(out / "walk.report.txt").find("summary: started 12, finished 10, limit 21"),
            std::string::npos);
  EXPECT_EQ(m["limits_hit_count"], 21);
  EXPECT_EQ(m["contacts_failed_count"], 0);
  EXPECT_GT(m["cycles_count"], 50);
  // Every cycle's conversations: at least the BeginCycle and CycleReport of the live
  // processors and the progression processor's, and its queries.
  EXPECT_GT(m["messages_count"], 20 * m["cycles_count"]);
  // The same count as the run's record: `record print` gives a header line, then a message a line.
  ASSERT_EQ(run_labansim("run " + kSource + "/examples/walk.score --out " + out.string() +
                         " --record " + (out / "r.lsr").string() + " --progress never"),
            0);
  ASSERT_EQ(std::system((std::string(LABANSIM_BINARY) + " record print " + (out / "r.lsr").string() +
                         " > " + (out / "r.jsonl").string()).c_str()),
            0);
  const std::string lines = slurp(out / "r.jsonl");
  EXPECT_EQ(static_cast<double>(std::count(lines.begin(), lines.end(), '\n') - 1), m["messages_count"]);
  EXPECT_GT(m["peak_angular_acceleration_rad_s2"], 0);
  // Who acted first: one entry per cycle with pairs, in time order.
  ASSERT_TRUE(j["first_actors"].is_array());
  EXPECT_GT(j["first_actors"].size(), 10u);
  EXPECT_LE(j["first_actors"].size(), static_cast<std::size_t>(m["cycles_count"]));
  EXPECT_EQ(j["first_actors"][0]["time"], "0");
  EXPECT_EQ(j["first_actors"][0]["figure"], "walker");
  EXPECT_NE(slurp(out / "walk.report.txt").find("labansim report\npolicy: paper\n"), std::string::npos);
}

TEST(StudyPlots, MadeAsPngAndSvgFromTheCsv) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed (scripts/setup.sh installs it)";
  const auto out = fresh_dir("study_plots");
  ASSERT_EQ(run_labansim(study(out, "--jobs 2")), 0);
  // A table of our own making: the plots must show what it says, not what the runs did.
  std::string csv = slurp(out / "study.csv");
  for (std::size_t at; (at = csv.find("case5_elbow_and_forearm")) != std::string::npos;)
    csv.replace(at, 23, "renamed_in_the_csv_only");
  std::ofstream(out / "study.csv", std::ios::binary) << csv;
  std::string curves = slurp(out / "pose_curves.csv");
  ASSERT_EQ(curves.rfind("score,policy,seed,time,metres\n", 0), 0u);
  for (std::size_t at; (at = curves.find("case5_elbow_and_forearm")) != std::string::npos;)
    curves.replace(at, 23, "renamed_in_the_csv_only");
  std::ofstream(out / "pose_curves.csv", std::ios::binary) << curves;
  std::string firsts = slurp(out / "first_actors.csv");
  ASSERT_EQ(firsts.rfind("score,policy,seed,time,figure,processor\n", 0), 0u);
  for (std::size_t at; (at = firsts.find("case5_elbow_and_forearm")) != std::string::npos;)
    firsts.replace(at, 23, "renamed_in_the_csv_only");
  std::ofstream(out / "first_actors.csv", std::ios::binary) << firsts;
  ASSERT_EQ(std::system((kSource + "/tools/study_plots.py " + out.string()).c_str()), 0);
  for (const char* name : {"pose_difference", "metrics_renamed_in_the_csv_only", "metrics_case2_elbow_then_wrist",
                           "pose_curve_renamed_in_the_csv_only", "pose_curve_case2_elbow_then_wrist",
                           "first_actor_renamed_in_the_csv_only", "first_actor_case2_elbow_then_wrist"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path p = out / "plots" / (std::string(name) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 1000u) << p;
    }
  }
  EXPECT_NE(slurp(out / "plots" / "pose_difference.svg").find("renamed_in_the_csv_only"), std::string::npos);
  EXPECT_EQ(slurp(out / "plots" / "pose_difference.png").substr(1, 3), "PNG");
  EXPECT_NE(slurp(out / "plots" / "pose_curve_renamed_in_the_csv_only.svg").find("renamed_in_the_csv_only"),
            std::string::npos);
  // --against: the two chosen policies; an unknown one is refused.
  ASSERT_EQ(std::system((kSource + "/tools/study_plots.py " + out.string() + " --against distal-first").c_str()), 0);
  EXPECT_NE(slurp(out / "plots" / "pose_curve_case2_elbow_then_wrist.svg").find("distal-first against paper"),
            std::string::npos);
  EXPECT_NE(std::system((kSource + "/tools/study_plots.py " + out.string() + " --against fastest 2>/dev/null").c_str()), 0);
}

TEST(StudyCommand, TheFirstActorsAreWhatEachPolicyServesFirst) {
  // case2: the right elbow's pair and the right wrist's, both from the shoulder (§5.1 case 2):
  // the paper's order serves the elbow first every cycle, distal-first the wrist, round-robin
  // alternates.
  const auto out = fresh_dir("study_firsts");
  ASSERT_EQ(run_labansim(study(out, "--jobs 1")), 0);
  std::map<std::string, std::map<std::string, int>> firsts;  // policy -> processor -> cycles
  std::istringstream in(slurp(out / "first_actors.csv"));
  std::string line;
  std::getline(in, line);
  const std::string score = kSource + "/examples/conflicts/case2_elbow_then_wrist.score,";
  while (std::getline(in, line)) {
    if (line.rfind(score, 0) != 0) continue;
    const std::string rest = line.substr(score.size());
    const std::string policy = rest.substr(0, rest.find(','));
    ++firsts[policy][line.substr(line.rfind(',') + 1)];
  }
  EXPECT_GT(firsts["paper"]["right_elbow"], 40);
  EXPECT_EQ(firsts["paper"].size(), 1u);
  EXPECT_GT(firsts["distal-first"]["right_wrist"], 40);
  EXPECT_EQ(firsts["distal-first"].size(), 1u);
  EXPECT_GT(firsts["round-robin"]["right_elbow"], 15);
  EXPECT_GT(firsts["round-robin"]["right_wrist"], 15);
}

TEST(StudyCommand, PoseCurvesHaveAFrameRowPerRunOtherThanPaperPeakingAtItsPoseDifference) {
  const auto out = fresh_dir("study_curves");
  ASSERT_EQ(run_labansim(study(out, "--jobs 1")), 0);
  // "score,policy,seed" -> the run's frames and largest distance in pose_curves.csv, and its
  // pose_difference_from_paper_m in study.csv.
  std::map<std::string, std::pair<int, double>> curve;
  std::map<std::string, double> metric;
  std::istringstream curves(slurp(out / "pose_curves.csv")), table(slurp(out / "study.csv"));
  std::string line;
  std::getline(curves, line);
  EXPECT_EQ(line, "score,policy,seed,time,metres");
  while (std::getline(curves, line)) {
    const auto c3 = line.find(',', line.find(',', line.find(',') + 1) + 1);
    auto& [frames, largest] = curve[line.substr(0, c3)];
    ++frames;
    largest = std::max(largest, std::stod(line.substr(line.rfind(',') + 1)));
  }
  const std::string name = ",pose_difference_from_paper_m,";
  while (std::getline(table, line)) {
    const auto at = line.find(name);
    if (at == std::string::npos || line.find(",paper,") != std::string::npos) continue;
    const std::string rest = line.substr(at + name.size());
    metric[line.substr(0, at)] = std::stod(rest.substr(0, rest.find(',')));
  }
  // distal-first, round-robin and random with two seeds, on each of the two scores.
  EXPECT_EQ(curve.size(), 8u);
  ASSERT_EQ(metric.size(), curve.size());
  for (const auto& [run, c] : curve) {
    EXPECT_GT(c.first, 10) << run;
    ASSERT_TRUE(metric.count(run)) << run;
    EXPECT_NEAR(c.second, metric[run], 1e-8) << run;
  }
}

}  // namespace
}  // namespace labansim::test

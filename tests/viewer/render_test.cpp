// Issue #18, "Pictures": `labansim render SCORE --svg FILE` draws the contact sheet
// (exporters/contact_sheet.hpp). Checked on the walk: the columns and their time labels, a
// stick figure per view and column, the supports marked as the frames file says, the floor
// and the scale (the head's height in the picture), the same bytes on a second run, the PNG
// at the SVG's size; a bad score writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "exporters/contact_sheet.hpp"
#include "exporters/number_format.hpp"
#include "viewer_support.hpp"

namespace labansim::test {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ContactSheet, FramesSpreadEvenly) {
  EXPECT_EQ(exporters::sheet_frames(51, 8), (std::vector<std::size_t>{0, 7, 14, 21, 28, 35, 42, 50}));
  EXPECT_EQ(exporters::sheet_frames(3, 8), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(exporters::sheet_frames(10, 1), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(exporters::sheet_frames(0, 4).empty());
}

TEST(ContactSheet, TheWalk) {
  const fs::path dir = fs::path(::testing::TempDir()) / "labansim_render";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path walk = fs::path(LABANSIM_SOURCE_DIR) / "examples" / "walk.score";
  const std::string render = std::string(LABANSIM_BINARY) + " render " + quoted(walk) + " --svg ";
  ASSERT_EQ(run_command(render + quoted(dir / "a.svg") + " 2>&1").status, 0);
  ASSERT_EQ(run_command(render + quoted(dir / "b.svg") + " 2>&1").status, 0);
  const std::string svg = read(dir / "a.svg");
  EXPECT_EQ(svg, read(dir / "b.svg"));
  ASSERT_EQ(run_command(std::string(LABANSIM_BINARY) + " run " + quoted(walk) + " --out " +
                        quoted(dir) + " --progress never 2>&1")
                .status,
            0);
  std::vector<nlohmann::json> frames;
  std::ifstream in(dir / "walk.frames.jsonl");
  for (std::string line; std::getline(in, line);) frames.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(frames.size(), 51u);
  // Eight columns at frames 0, 7, ..., 50, each labelled in both rows.
  std::size_t supports = 0;
  for (std::size_t k : exporters::sheet_frames(frames.size(), 8)) {
    const auto& f = frames[k];
    const std::string label = "t = " + exporters::number_text(f.at("t").get<double>(), 3) + " s (" +
                              f.at("time").get<std::string>() + ")";
    EXPECT_EQ(count(svg, ">" + label + "<"), 2u) << label;
    supports += f.at("supports").size();
  }
  // Per view and column: 23 segments, the floor, the centre of gravity's plumb line, and the
  // origin's tick where it is in the cell.
  const std::size_t lines = count(svg, "<line ");
  EXPECT_GE(lines, 2u * 8u * 25u);
  EXPECT_LE(lines, 2u * 8u * 26u);
  EXPECT_EQ(count(svg, "<path "), 2 * supports);  // each support, in both views
  // 24 joints and the centre of gravity per figure, view and column.
  EXPECT_EQ(count(svg, "<circle "), 2u * 8u * 25u);
  // The first column's front view: the head at its height above the floor, 110 px a metre.
  std::smatch m;
  const std::regex floor("<line x1=\"4\" y1=\"([0-9.]+)\"");
  ASSERT_TRUE(std::regex_search(svg, m, floor));
  const double floor_y = std::stod(m[1]);
  const double head_z = frames[0].at("joints").at("head").at(2).get<double>();
  const std::string head_y = exporters::number_text(floor_y - head_z * 110, 2);
  EXPECT_NE(svg.find("cy=\"" + head_y + "\""), std::string::npos) << head_y;
  // --png: the same picture rasterised, at the SVG's size (1144 x 632.5 px, rounded up).
  ASSERT_EQ(run_command(render + quoted(dir / "c.svg") + " --png 2>&1").status, 0);
  const std::string png = read(dir / "c.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(16), 1144u);
  EXPECT_EQ(be32(20), 633u);
  EXPECT_EQ(read(dir / "c.svg"), svg);
  // A bad score: exit 1, no file.
  const fs::path bad = dir / "bad.score";
  std::ofstream(bad) << "figure {\n";
  EXPECT_EQ(run_command(std::string(LABANSIM_BINARY) + " render " + quoted(bad) + " --svg " +
                        quoted(dir / "bad.svg") + " 2>&1")
                .status,
            1);
  EXPECT_FALSE(fs::exists(dir / "bad.svg"));
  EXPECT_EQ(run_command(std::string(LABANSIM_BINARY) + " render " + quoted(bad) + " --svg " +
                        quoted(dir / "bad.svg") + " --png 2>&1")
                .status,
            1);
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
}

}  // namespace
}  // namespace labansim::test

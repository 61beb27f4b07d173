// Reading speed of the front ends in bytes of input per second: read_program (parse, compile,
// validate) of a 4 MB gesture and a 4 MB LED score, and the JSON tree alone. The gesture is
// keyframes in the suite's own layout (its files' indentation) cycling through every
// direction and level; the LED score is the scores of examples/led/ stacked up the page.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "frontends/json_tree.hpp"
#include "frontends/led_reader.hpp"
#include "frontends/read_program.hpp"

namespace {

constexpr std::size_t kSize = 4'000'000;

const std::string& gesture_text() {
  static const std::string text = [] {
    const char* dirs[] = {"Forward", "Right Forward", "Right", "Right Backward", "Backward",
                          "Left Backward", "Left", "Left Forward", "Place"};
    const char* levels[] = {"High", "Normal", "Low"};
    std::string out = "{\n    \"bench\": {\n";
    const auto sign = [&](const char* limb, int k, bool last) {
      return std::string("            \"") + limb + "\": [\n                \"" + dirs[k % 9] +
             "\", \n                \"" + levels[(k / 9) % 3] + "\"\n            ]" +
             (last ? "\n" : ", \n");
    };
    for (int k = 0; out.size() < kSize; ++k) {
      if (k > 0) out += ", \n";
      out += "        \"Position" + std::to_string(k) + "\": {\n";
      out += "            \"start time\": [\n                \"" + std::to_string(1 + 250 * k) +
             "\"\n            ], \n            \"duration\": [\n                \"0\"\n"
             "            ], \n";
      out += sign("head", k * 7, false) + sign("right elbow", k * 5, false) +
             sign("right wrist", k * 11, false) + sign("left elbow", k * 13, false) +
             sign("left wrist", k * 17, false);
      out += "            \"rotation\": [\n                \"ToRight\", \n                \"" +
             std::to_string((k % 5) * 15) + "\"\n            ]\n        }";
    }
    return out + "\n    }\n}\n";
  }();
  return text;
}

std::string make_led_text(std::size_t size) {
  {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(fs::path(LABANSIM_SOURCE_DIR) / "examples" / "led")) {
      if (e.path().extension() == ".lbn" && e.path().filename() != "two_figures.lbn")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    // One staff.
    std::string out =
        "Stav   0  96   12   1   1  999999 B\nStav   1 133   48   1   1  999999 L\n"
        "Stav   2 170   12   1   1  999999 B\nBars   0  30   48   1 170    3 B\n"
        "Bars   1  30   96   1 170    3 L\n";
    // Each score in a block of its own up the page, one after the other, the blocks repeated.
    std::vector<std::vector<std::string>> scores;
    std::vector<int> heights;
    for (const auto& f : files) {
      std::ifstream in(f);
      std::string line;
      std::vector<std::string> lines;
      int top = 0;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("Stav", 0) == 0 || line.rfind("Bars", 0) == 0)
          continue;
        std::istringstream is(line);
        std::string menu;
        int item, x, y, step, w, h;
        is >> menu >> item >> x >> y >> step >> w >> h;
        top = std::max(top, y + h);
        lines.push_back(line);
      }
      scores.push_back(lines);
      heights.push_back(top - 96 + 46);
    }
    int base = 0;
    for (std::size_t k = 0; out.size() < size && base < 900'000; k = (k + 1) % scores.size()) {
      for (const auto& l : scores[k]) {
        std::istringstream is(l);
        std::string menu, rest;
        int item, x, y;
        is >> menu >> item >> x >> y;
        std::getline(is, rest);
        out += menu + " " + std::to_string(item) + " " + std::to_string(x) + " " +
               std::to_string(y + base) + rest + "\n";
      }
      base += heights[k];
    }
    return out;
  }
}

/// A score of the length of a long real one (LINTEL's luci.lbn-sized scores are a few thousand
/// lines), and one of 4 MB.
const std::string& led_text(std::size_t size) {
  static const std::string small = make_led_text(256'000);
  static const std::string large = make_led_text(kSize);
  return size == kSize ? large : small;
}

void BM_ReadGesture(benchmark::State& state) {
  const auto& text = gesture_text();
  for (auto _ : state) {
    auto r = labansim::frontends::read_program("bench.json", text);
    if (!r) state.SkipWithError(r.error().render().substr(0, 200).c_str());
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_JsonTree(benchmark::State& state) {
  const auto& text = gesture_text();
  for (auto _ : state) {
    auto r = labansim::frontends::parse_json(text, "bench.json");
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_ReadLed(benchmark::State& state) {
  const auto& text = led_text(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto r = labansim::frontends::read_program("bench.lbn", text);
    if (!r) state.SkipWithError(r.error().render().substr(0, 200).c_str());
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

/// The LED reader alone: parse and compile, without the validator that read_program runs on
/// every compiled program.
void BM_LedReaderOnly(benchmark::State& state) {
  const auto& text = led_text(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    labansim::Diagnostics warnings{100'000};
    auto r = labansim::frontends::read_led(text, "bench.lbn", {}, warnings);
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

}  // namespace

BENCHMARK(BM_ReadGesture)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JsonTree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadLed)->Arg(256'000)->Arg(kSize)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LedReaderOnly)->Arg(256'000)->Arg(kSize)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

// `labansim render SCORE --svg FILE.svg [--poses N]`: the score simulated with `run`'s
// defaults and drawn as a contact sheet (exporters/contact_sheet.hpp, docs/outputs.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "actors/register_engine.hpp"
#include "app/commands.hpp"
#include "app/svg_png.hpp"
#include "exporters/atomic_file.hpp"
#include "exporters/contact_sheet.hpp"
#include "frontends/read_program.hpp"
#include "monitor/priority.hpp"
#include "network/simulation.hpp"

namespace labansim::app {
namespace {

struct RenderOptions {
  std::string score;
  std::string svg;
  bool png = false;  // also FILE.png beside the SVG
  std::size_t poses = 8;
};

int render(const RenderOptions& o) {
  std::ifstream in(o.score, std::ios::binary);
  if (!in) {
    std::cerr << o.score << ": error: cannot read the score\n";
    return 2;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  auto reading = frontends::read_program(o.score, text);
  if (!reading) {
    std::cerr << reading.error().render(text);
    return 1;
  }
  const messages::Program& program = reading.value().program;
  actors::InterpretOptions interp;
  interp.convention = program.settings.convention.value_or(messages::CoordinateConvention::cube);
  network::SimulationOptions options;
  options.record = false;  // the sheet needs the poses only
  auto result = network::simulate(
      program, std::filesystem::path(o.score).parent_path().string(), options,
      [&] { return std::make_shared<actors::RegisterEngine>(interp, actors::ExecutionOptions{}); },
      std::shared_ptr<const monitor::PriorityPolicy>(monitor::make_policy("paper")));
  if (!result) {
    std::cerr << result.error().render();
    return 2;
  }
  const auto& r = result.value();
  const auto all = exporters::frames_of(r.figures, r.seconds_per_unit);
  std::vector<exporters::Frame> chosen;
  for (std::size_t k : exporters::sheet_frames(all.size(), o.poses)) chosen.push_back(all[k]);
  exporters::ContactSheetOptions sheet;
  sheet.title = std::filesystem::path(o.score).filename().string();
  // Both files are written, then committed together: an error leaves neither.
  std::ostringstream drawing;
  exporters::write_contact_sheet(drawing, chosen, sheet);
  exporters::AtomicFile svg(o.svg);
  std::optional<exporters::AtomicFile> png;
  if (o.png) png.emplace(std::filesystem::path(o.svg).replace_extension(".png"));
  for (auto* f : {&svg, png ? &*png : nullptr}) {
    if (f != nullptr && !f->ok()) return std::cerr << f->commit().error().render(), 2;
  }
  svg.stream() << drawing.str();
  if (png) {
    if (auto drawn = write_png_of_svg(png->stream(), drawing.str(), png->target().string()); !drawn)
      return std::cerr << drawn.error().render(), 2;
  }
  for (auto* f : {&svg, png ? &*png : nullptr}) {
    if (f == nullptr) continue;
    if (auto c = f->commit(); !c) return std::cerr << c.error().render(), 2;
  }
  std::cerr << "labansim: " << o.score << ": " << chosen.size() << " poses of " << all.size()
            << " frames drawn in " << o.svg << "\n";
  return 0;
}

}  // namespace

void register_render_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Draw a contact sheet of a score's poses (SVG)");
  cmd->add_option("score", o->score, "The score file")->required();
  cmd->add_option("--svg", o->svg, "The SVG file to write")->required();
  cmd->add_flag("--png", o->png, "Also FILE.png beside the SVG (rasterised by librsvg)");
  cmd->add_option("--poses", o->poses, "Poses on the sheet, spread evenly over the run (default 8)")
      ->check(CLI::Range(1, 200));
  cmd->callback([o, &exit_code] { exit_code = render(*o); });
}

}  // namespace labansim::app

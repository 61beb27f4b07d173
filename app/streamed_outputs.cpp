#include "app/streamed_outputs.hpp"

#include <iostream>

#include "exporters/frames.hpp"
#include "network/figure_body.hpp"

namespace labansim::app {
namespace {

using messages::Rational;

/// The report's options: the defaults, and the policy for its head.
exporters::ReportOptions report_options(const std::string& policy) {
  exporters::ReportOptions options;
  options.policy = policy;
  return options;
}

}  // namespace

using messages::Rational;

StreamedOutputs::StreamedOutputs(Outputs& outputs, const messages::Program& program,
                                 const std::optional<Rational>& frame_rate,
                                 const std::string& policy)
    : outputs_(outputs),
      program_(program),
      per_unit_(program.settings.seconds_per_time_unit.value_or(Rational(1))),
      rate_(frame_rate.value_or(program.settings.frame_rate.value_or(Rational(25)))),
      report_(report_options(policy)) {
  for (const auto& fig : program.figures) names_.push_back(fig.name);
  report_events_.emplace(names_);
}

bool StreamedOutputs::open(const std::string& score_dir) {
  for (const auto& fig : program_.figures) {
    auto standard = network::make_body(fig, score_dir);
    if (!standard) {
      std::cerr << standard.error().render();
      return false;
    }
    bvh_.emplace_back(messages::pose_of(standard.value(), Rational(0)),
                      messages::to_double(rate_));
  }
  return true;
}

void StreamedOutputs::attach(network::SimulationOptions& options) {
  options.events = [this](std::span<network::FigureEvents> figures) {
    for (std::size_t f = 0; f < figures.size(); ++f) {
      add_events(report_events_->reported(f, figures[f]));
      add_first_actors(f, figures[f].first_actors);
    }
  };
  options.frames = [this](std::span<const messages::PoseRecord* const> poses) {
    const exporters::Frame frame = exporters::frame_of(names_, poses, per_unit_);
    exporters::write_frame(outputs_.frames->stream(), frame);
    if (metrics_) metrics_->add_frame(frame);
    for (std::size_t f = 0; f < poses.size(); ++f) {
      bvh_[f].add(*poses[f], outputs_.bvh[f]->spool());
      add_events(report_events_->collisions(f, *poses[f]));
    }
    report_.add_frame(frame, outputs_.report->spool());
  };
}

bool StreamedOutputs::finish(const network::SimulationResult& r, const std::string& out) {
  for (std::size_t f = 0; f < r.figures.size(); ++f) {
    const auto& fig = r.figures[f];
    add_events(report_events_->reported(
        f, network::FigureEvents{fig.events, fig.contacts, fig.contact_notes, {}}));
    add_first_actors(f, fig.first_actors);
  }
  if (metrics_) {
    metrics_->set_cycles(r.cycles);
    std::uint64_t messages = 0;
    for (const auto& fig : r.figures) messages += fig.messages;
    metrics_->set_messages(messages);
  }
  report_.close(outputs_.report->spool());
  if (report_.late_events() > 0) {
    std::cerr << "labansim: internal error: " << report_.late_events()
              << " event(s) reported after their frame was written\n";
    return false;
  }
  bool read_back = true;
  for (std::size_t i = 0; i < bvh_.size(); ++i) {
    read_back = read_back && outputs_.bvh[i]->finish([&](std::ostream& o) {
      bvh_[i].write_head(o, bvh_[i].frame_count());
    });
  }
  read_back =
      read_back && outputs_.report->finish([&](std::ostream& o) { report_.write_head(o); });
  if (!read_back) std::cerr << out << ": error: cannot read back a spooled output\n";
  return read_back;
}

void StreamedOutputs::add_events(std::vector<exporters::OrderedEvent> events) {
  if (metrics_) metrics_->add_events(events);
  report_.add_events(std::move(events));
}

void StreamedOutputs::add_first_actors(std::size_t figure,
                                       std::span<const monitor::FirstActor> actors) {
  if (!metrics_) return;
  for (const auto& a : actors)
    metrics_->add_first_actor(messages::to_string(a.time), names_[figure],
                              std::string(body::name(a.processor)));
}

}  // namespace labansim::app

#include "study/metrics.hpp"

#include <algorithm>
#include <cmath>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "exporters/number_format.hpp"

namespace labansim::study {
namespace {

namespace bg = boost::geometry;
using Point2 = bg::model::d2::point_xy<double>;

// The horizontal distance (metres) of the centre of gravity's ground projection outside the
// convex hull of the support points (0 inside it); Boost.Geometry's convex hull and distance,
// rather than our own: degenerate hulls (one point, a line) are measured to their points.
double outside_support(const body::Vec3& cog, std::span<const messages::SupportPoint> points) {
  bg::model::multi_point<Point2> ground;
  for (const auto& p : points) bg::append(ground, Point2(p.point.x, p.point.y));
  bg::model::polygon<Point2> hull;
  bg::convex_hull(ground, hull);
  const Point2 c(cog.x, cog.y);
  if (bg::area(hull) > 1e-12) return bg::within(c, hull) ? 0.0 : bg::distance(c, hull);
  bg::model::linestring<Point2> line(ground.begin(), ground.end());
  return ground.size() == 1 ? bg::distance(c, ground.front()) : bg::distance(c, line);
}

// The rotation vector (axis times angle, radians) taking `from` to `to`, in room axes.
body::Vec3 rotation_vector(const body::Mat3& from, const body::Mat3& to) {
  const glm::dquat q = glm::normalize(glm::quat_cast(to * glm::transpose(from)));
  const double angle = glm::angle(q);
  if (angle < 1e-12) return body::Vec3(0.0);
  return glm::axis(q) * (angle > glm::pi<double>() ? angle - 2 * glm::pi<double>() : angle);
}

}  // namespace

void MetricsCollector::Extreme::offer(double v, const std::string& w, const std::string& t) {
  if (v <= value) return;  // the first of equal extremes is kept
  value = v;
  where = w;
  when = t;
}

void MetricsCollector::add_frame(const exporters::Frame& frame) {
  ++frames_;
  for (const auto& figure : frame.figures) add_figure(frame, figure);
}

void MetricsCollector::add_figure(const exporters::Frame& frame,
                                  const exporters::Frame::Figure& figure) {
  const messages::PoseRecord& pose = *figure.pose;
  const std::string name(figure.name);
  const std::string when = messages::to_string(frame.time);
  FigureState& s = figures_[name];
  std::vector<body::Vec3> joints(pose.joints.begin(), pose.joints.end());
  std::vector<body::Mat3> crosses(pose.crosses.begin(), pose.crosses.end());
  const double dt = frame.seconds - s.previous_seconds;
  const double off = pose.support_points.empty()
                         ? 0.0
                         : outside_support(pose.joints[body::kBodyJointCount], pose.support_points);
  if (s.has_previous && dt > 0) {
    if (off > 0) unbalanced_seconds_ += dt;
    std::vector<body::Vec3> omega;
    for (std::size_t i = 0; i < crosses.size(); ++i) {
      omega.push_back(rotation_vector(s.previous_crosses[i], crosses[i]) / dt);
      if (s.previous_omega.empty()) continue;
      peak_angular_acceleration_.offer(
          glm::length(omega[i] - s.previous_omega[i]) / dt,
          name + " " + std::string(body::name(body::segment_at(static_cast<int>(i)))), when);
    }
    s.previous_omega = std::move(omega);
    // Foot slip: a joint supporting in both frames that moved over the floor.
    for (const auto& p : pose.support_points) {
      const std::string joint(body::name(p.joint));
      if (std::find(s.previous_supports.begin(), s.previous_supports.end(), joint) ==
          s.previous_supports.end())
        continue;
      const body::Vec3 d = joints[body::index(p.joint)] - s.previous_joints[body::index(p.joint)];
      slip_m_ += std::hypot(d.x, d.y);
    }
  }
  balance_distance_.offer(off, name + " center_of_gravity", when);
  s.previous_supports.clear();
  for (const auto& p : pose.support_points) s.previous_supports.emplace_back(body::name(p.joint));
  s.previous_joints = std::move(joints);
  s.previous_crosses = std::move(crosses);
  s.previous_seconds = frame.seconds;
  s.has_previous = true;
}

void MetricsCollector::add_events(std::span<const exporters::OrderedEvent> events) {
  for (const auto& ordered : events) {
    const exporters::ReportEvent& e = ordered.event;
    const std::string when = messages::to_string(e.time);
    if (const auto* f = std::get_if<exporters::InstructionFinished>(&e.what)) {
      ++(f->completed ? finished_ : cut_short_);
    } else if (std::get_if<exporters::LimitEvent>(&e.what)) {
      ++limits_;
    } else if (const auto* c = std::get_if<exporters::CollisionEvent>(&e.what)) {
      ++collisions_;
      deepest_collision_.offer(c->collision.depth,
                               e.figure + " " + std::string(body::name(c->collision.a)) + " - " +
                                   std::string(body::name(c->collision.b)),
                               when);
    } else if (const auto* k = std::get_if<exporters::ContactEvent>(&e.what)) {
      if (k->status == "made") ++contacts_made_;
      if (k->status == "failed") ++contacts_failed_;
      if (k->status == "maintained") ++contacts_maintained_;
      if (k->status == "made" || k->status == "failed" || k->status == "maintained")
        worst_contact_.offer(k->distance, k->point + " - " + k->with, when);  // places named with their figure
    }
  }
}

std::vector<Metric> MetricsCollector::metrics() const {
  const auto count = [](const char* name, std::uint64_t n) {
    return Metric{name, static_cast<double>(n), "", ""};
  };
  const auto extreme = [](const char* name, const Extreme& x) {
    return Metric{name, x.value, x.where, x.when};
  };
  return {count("cycles_count", cycles_),
          count("messages_count", messages_),
          count("frames_count", frames_),
          count("instructions_finished_count", finished_),
          count("instructions_cut_short_count", cut_short_),
          count("limits_hit_count", limits_),
          count("collisions_count", collisions_),
          extreme("deepest_penetration_m", deepest_collision_),
          count("contacts_made_count", contacts_made_),
          count("contacts_failed_count", contacts_failed_),
          count("contacts_maintained_count", contacts_maintained_),
          extreme("worst_contact_distance_m", worst_contact_),
          Metric{"unbalanced_s", unbalanced_seconds_, "", ""},
          extreme("max_outside_support_m", balance_distance_),
          Metric{"foot_slip_m", slip_m_, "", ""},
          extreme("peak_angular_acceleration_rad_s2", peak_angular_acceleration_)};
}

std::string metrics_json(const std::map<std::string, std::string>& header,
                         std::span<const Metric> metrics,
                         std::span<const MetricsCollector::FirstActor> first_actors) {
  // Numbers as text with 9 decimals (the frames' resolution), so that the file is the same on
  // every machine; ordered_json keeps the fields in the order written.
  nlohmann::ordered_json j;
  for (const auto& [key, value] : header) j[key] = value;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Metric& m : metrics) {
    list.push_back({{"name", m.name},
                    {"value", exporters::number_text(m.value, 9)},
                    {"where", m.where},
                    {"when", m.when}});
  }
  j["metrics"] = std::move(list);
  // The timeline of who acted first (docs/metrics.md): one entry per cycle with pairs.
  nlohmann::ordered_json firsts = nlohmann::ordered_json::array();
  for (const auto& a : first_actors)
    firsts.push_back({{"time", a.time}, {"figure", a.figure}, {"processor", a.processor}});
  j["first_actors"] = std::move(firsts);
  return j.dump(1) + "\n";
}

}  // namespace labansim::study

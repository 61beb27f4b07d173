#pragma once
// §5.2: the room the contacts happen in: the auxiliary objects (the floor, and the boxes and
// bars a score places) with their closest points, and what the monitors of several figures
// share about each other for contacts between figures (docs/contacts.md, "Two figures").
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/fiber/barrier.hpp>

#include "body/geometry.hpp"
#include "body/segment.hpp"
#include "body/skeleton.hpp"
#include "body/surface_geometry.hpp"
#include "messages/program.hpp"

namespace labansim::monitor {

/// An auxiliary object of §2.2.4 made concrete: index 0 of a room is always the floor.
struct AuxiliaryObject {
  enum class Shape : std::uint8_t { floor, box, bar } shape = Shape::floor;
  std::string name;
  /// Box: centre; bar: first end.
  body::Vec3 a{0.0};
  /// Box: edge lengths along X, Y, Z; bar: second end.
  body::Vec3 b{0.0};
  /// Bar: radius.
  double radius = 0;
};

/// The closest point of an object's surface to `p`, and the outward normal there.
using body::SurfaceHit;
SurfaceHit closest_point(const AuxiliaryObject& object, const body::Vec3& p);

/// §5.2 a sliding body place: body/surface_geometry.hpp (the delegate of a sliding active
/// place finds its point too).
using body::closest_point_on_spheres;

/// The objects of a score: the floor first, then the score's objects in written order.
std::vector<AuxiliaryObject> objects_of(const messages::Program& program);

/// The index of the object a contact sign names (the floor: "floor" or "the floor").
std::optional<std::size_t> find_object(const std::vector<AuxiliaryObject>& objects,
                                       const std::string& name);

/// What every figure's monitor can see of the others: joint positions and segment crosses
/// published after step 4 of each cycle, behind a fiber barrier (so that the same cycle's
/// values are read whichever monitor runs first: deterministic for any thread count).
class Room {
 public:
  Room(std::vector<AuxiliaryObject> objects, std::size_t figures, bool figures_touch);

  const std::vector<AuxiliaryObject>& objects() const { return objects_; }
  std::size_t figures() const { return settled_.size(); }
  /// True when some contact block joins two figures: then every monitor meets the others at
  /// the barrier once per cycle.
  bool figures_touch() const { return figures_touch_; }

  struct Pose {
    std::array<body::Vec3, body::kJointCount> joints{};
    std::array<body::Mat3, body::kBodySegmentCount> crosses{};
  };
  /// Moments of a cycle: after step 4 and after each round of the contacts between figures
  /// (`executed`, two buffers used in turn: `round` % 2), and after those contacts (`settled`,
  /// read by the contact evaluation).
  enum class Moment : std::uint8_t { executed, settled };
  /// The times at which a contact between figures is due (its contact time, or within its
  /// maintenance), the same for every monitor: then they all take the same further turns.
  void add_window(const messages::Rational& at, std::optional<messages::Rational> until) {
    windows_.push_back({at, until});
  }
  bool due(const messages::Rational& end) const;
  /// Publishes figure `f`'s pose and waits until every figure has published its own.
  void publish_and_wait(std::size_t f, const Pose& pose, Moment moment, int round = 0);
  /// Figure `f`'s pose as last published at `moment`.
  /// `executed` is the buffer published in `round` (round 0: after step 4).
  const Pose& pose(std::size_t f, Moment moment, int round = 0) const {
    return moment == Moment::executed ? poses_[static_cast<std::size_t>(round % 2)][f]
                                      : settled_[f];
  }
  /// Sets figure `f`'s pose without waiting (the standard positions, before the first cycle).
  void set_pose(std::size_t f, const Pose& pose) {
    poses_[0][f] = poses_[1][f] = settled_[f] = pose;
  }

 private:
  std::vector<AuxiliaryObject> objects_;
  std::array<std::vector<Pose>, 2> poses_;
  std::vector<Pose> settled_;
  std::vector<std::pair<messages::Rational, std::optional<messages::Rational>>> windows_;
  bool figures_touch_ = false;
  std::unique_ptr<boost::fibers::barrier> barrier_;
};

}  // namespace labansim::monitor

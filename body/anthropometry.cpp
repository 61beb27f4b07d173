#include "body/anthropometry.hpp"

#include <cassert>

namespace labansim::body {
namespace {

using D = RoomDirection;
using S = SegmentName;

// Heights from Drillis & Contini via Winter Fig. 4.1: head top 1.000H, chin 0.870H,
// shoulder (acromion) 0.818H, elbow 0.630H, wrist 0.485H, finger tip 0.377H,
// hip (greater trochanter) 0.530H, knee 0.285H, ankle 0.039H; shoulder width 0.259H,
// hip width 0.191H, foot length 0.152H.
constexpr double kShoulderY = 0.259 / 2;  // half the shoulder width
constexpr double kHipY = 0.191 / 4;       // chosen: hip joint centres at half the half-width
constexpr double kClavicleY = 0.020;      // chosen: sternoclavicular joint
constexpr double kToeX = 0.152 * 0.75;    // chosen: ankle above the back quarter of the foot

const std::array<Vec3, kBodyJointCount> kLeftAndCentre = {{
    {0, 0, 0.530},           // center_hip
    {0, 0, 0.600},           // upper_rim_of_pelvis (chosen: iliac crest, L4-L5)
    {0, 0, 0.680},           // lower_rim_of_rib_cage (chosen: T12-L1)
    {0, 0, 0.818},           // center_shoulder (acromion height, C7-T1)
    {0, 0, 0.870},           // neck (chin height, head-neck pivot)
    {0, 0, 1.000},           // head (top of the head)
    {0, kClavicleY, 0.818},  // left_clavicle
    {0, kShoulderY, 0.818},  // left_shoulder
    {0, kShoulderY, 0.630},  // left_elbow
    {0, kShoulderY, 0.485},  // left_wrist
    {0, kShoulderY, 0.377},  // left_end_of_hand
    {},
    {},
    {},
    {},
    {},                   // right arm: mirrored below
    {0, kHipY, 0.530},    // left_hip
    {0, kHipY, 0.285},    // left_knee
    {0, kHipY, 0.039},    // left_ankle
    {kToeX, kHipY, 0.0},  // left_end_of_foot (tip of the toes, on the floor)
    {},
    {},
    {},
    {},  // right leg: mirrored below
}};

std::vector<SphereSpec> column(double x, double y,
                               std::initializer_list<std::pair<double, double>> z_and_radius) {
  std::vector<SphereSpec> out;
  for (auto [z, r] : z_and_radius) out.push_back({{x, y, z}, r, {}});
  return out;
}

SegmentSpec with_features(SegmentSpec s, std::size_t sphere, std::vector<FeatureSpec> f) {
  for (auto& x : f) s.surface[sphere].features.push_back(x);
  return s;
}

using SpecTable = std::array<SegmentSpec, kBodySegmentCount>;

// The trunk: pelvis, abdomen, thorax.
void add_trunk(SpecTable& t) {
  auto at = [&](S s) -> SegmentSpec& { return t[static_cast<std::size_t>(index(s))]; };
  // Trunk. Masses/centroids: Dempster via Winter (pelvis 0.142 @0.105 from L4-L5, abdomen
  // 0.139 @0.44 from T12-L1, thorax 0.216 @0.82 from C7-T1), converted to our direction
  // (proximal = nearer center_hip). Spine range: AAOS thoracolumbar flexion 80, extension 25,
  // lateral bend 35, rotation 45, split over two joints (chosen).
  at(S::pelvis) = {0.142, 1 - 0.105, {StopKind::free, {}, 0, 0}, column(0, 0, {{0.565, 0.050}})};
  for (double side : {1.0, -1.0}) {
    at(S::pelvis).surface.push_back({{0, side * 0.045, 0.565}, 0.050, {}});
  }
  at(S::pelvis) =
      with_features(at(S::pelvis), 0, {{"front_of_pelvis", {1, 0, 0}}, {"buttocks", {-1, 0, 0}}});
  at(S::abdomen) = {0.139,
                    1 - 0.44,
                    {StopKind::ball,
                     {{D::forward, 50}, {D::backward, 15}, {D::left, 20}, {D::right, 20}},
                     10,
                     10},
                    column(0, 0, {{0.640, 0.050}})};
  for (double side : {1.0, -1.0}) {
    at(S::abdomen).surface.push_back({{0, side * 0.040, 0.640}, 0.045, {}});
  }
  at(S::abdomen) =
      with_features(at(S::abdomen), 0, {{"belly", {1, 0, 0}}, {"lower_back", {-1, 0, 0}}});
  at(S::thorax) = {0.216,
                   1 - 0.82,
                   {StopKind::ball,
                    {{D::forward, 30}, {D::backward, 10}, {D::left, 15}, {D::right, 15}},
                    35,
                    35},
                   column(0, 0, {{0.745, 0.055}})};
  for (double z : {0.700, 0.745, 0.790}) {
    for (double side : {1.0, -1.0})
      at(S::thorax).surface.push_back({{0, side * 0.045, z}, 0.055, {}});
  }
  at(S::thorax) = with_features(at(S::thorax), 0, {{"chest", {1, 0, 0}}, {"back", {-1, 0, 0}}});
}

// The cervical spine and the skull.
void add_head_and_neck(SpecTable& t) {
  auto at = [&](S s) -> SegmentSpec& { return t[static_cast<std::size_t>(index(s))]; };
  // Head and neck: Dempster's 0.081 split (chosen) 0.011 neck, 0.070 skull. Cervical range
  // AAOS flexion 45, extension 45, lateral 45, rotation 60, split over two joints (chosen).
  at(S::cervical) = {0.011,
                     0.5,
                     {StopKind::ball,
                      {{D::forward, 30}, {D::backward, 30}, {D::left, 35}, {D::right, 35}},
                      20,
                      20},
                     column(0, 0, {{0.845, 0.030}})};
  at(S::cervical) =
      with_features(at(S::cervical), 0, {{"throat", {1, 0, 0}}, {"nape", {-1, 0, 0}}});
  at(S::skull) = {0.070,
                  0.35,
                  {StopKind::ball,
                   {{D::forward, 15}, {D::backward, 15}, {D::left, 10}, {D::right, 10}},
                   40,
                   40},
                  column(0.01, 0, {{0.935, 0.065}})};
  at(S::skull) = with_features(at(S::skull), 0,
                               {{"face", {1, 0, 0}},
                                {"top_of_head", {0, 0, 1}},
                                {"back_of_head", {-1, 0, 0}},
                                {"left_ear", {0, 1, 0}},
                                {"right_ear", {0, -1, 0}}});
}

// The left shoulder girdle: sternal link and collarbone.
void add_shoulder_girdle(SpecTable& t) {
  auto at = [&](S s) -> SegmentSpec& { return t[static_cast<std::size_t>(index(s))]; };
  // Shoulder girdle: part of the thorax's mass in Dempster's table (mass 0 here).
  at(S::left_sternal_link) = {
      0, 0.5, {StopKind::rigid, {}, 0, 0}, column(0, kClavicleY / 2, {{0.818, 0.010}})};
  at(S::left_collarbone) = {
      0,
      0.5,
      {StopKind::ball, {{D::up, 45}, {D::down, 10}, {D::forward, 15}, {D::backward, 15}}, 30, 30},
      column(0, 0, {})};
  for (double yy : {0.050, 0.090, 0.120}) {
    at(S::left_collarbone).surface.push_back({{0, yy, 0.818}, 0.012, {}});
  }
  at(S::left_collarbone) =
      with_features(at(S::left_collarbone), 2, {{"top_of_shoulder", {0, 0, 1}}});
}

// The left arm: upper arm, forearm, hand.
void add_arm(SpecTable& t) {
  auto at = [&](S s) -> SegmentSpec& { return t[static_cast<std::size_t>(index(s))]; };
  const double y = kShoulderY;

  // Arm: Dempster upper arm 0.028 @0.436, forearm 0.016 @0.430, hand 0.006 @0.506 of the
  // wrist-knuckle length (knuckles at 0.79 of the hand: 0.40 of wrist->finger tip, chosen).
  // AAOS: shoulder flexion 180, extension 60, abduction 180, adduction 45 (chosen), internal
  // rotation 70, external 90; elbow flexion 150; pronation 80, supination 80; wrist flexion 80,
  // extension 70, radial deviation 20, ulnar 30.
  at(S::left_upper_arm) = {
      0.028,
      0.436,
      {StopKind::ball,
       {{D::forward, 180}, {D::backward, 60}, {D::lateral, 180}, {D::medial, 45}},
       70,
       90},
      column(0, y, {{0.790, 0.024}, {0.740, 0.022}, {0.690, 0.020}, {0.645, 0.018}})};
  at(S::left_upper_arm) = with_features(at(S::left_upper_arm), 1,
                                        {{"front_of_upper_arm", {1, 0, 0}},
                                         {"back_of_upper_arm", {-1, 0, 0}},
                                         {"outer_upper_arm", {0, 1, 0}}});
  at(S::left_forearm) = {0.016,
                         0.430,
                         {StopKind::hinge, {{D::forward, 150}}, 80, 80},
                         column(0, y, {{0.610, 0.018}, {0.560, 0.017}, {0.510, 0.015}})};
  at(S::left_forearm) = with_features(
      at(S::left_forearm), 1, {{"inner_forearm", {0, -1, 0}}, {"outer_forearm", {0, 1, 0}}});
  // Palm toward the thigh in the standard position: medial.
  at(S::left_hand) = {0.006,
                      0.40,
                      {StopKind::ball,
                       {{D::medial, 80}, {D::lateral, 70}, {D::forward, 20}, {D::backward, 30}},
                       0,
                       0},
                      column(0, y, {{0.465, 0.015}, {0.430, 0.014}, {0.395, 0.011}})};
  at(S::left_hand) =
      with_features(at(S::left_hand), 1, {{"palm", {0, -1, 0}}, {"back_of_hand", {0, 1, 0}}});
  at(S::left_hand) = with_features(at(S::left_hand), 0, {{"thumb", {1, 0, 0}}});
  at(S::left_hand) = with_features(at(S::left_hand), 2, {{"fingertips", {0, 0, -1}}});
}

// The left leg: pelvic link, thigh, shank, foot.
void add_leg(SpecTable& t) {
  auto at = [&](S s) -> SegmentSpec& { return t[static_cast<std::size_t>(index(s))]; };
  const double h = kHipY;

  // Leg: Dempster thigh 0.100 @0.433, leg 0.0465 @0.433, foot 0.0145 @0.50 of
  // malleolus-metatarsal head (0.40 of ankle->toe tip, chosen). AAOS: hip flexion 120,
  // extension 30, abduction 45, adduction 30, rotation 45/45; knee flexion 135; ankle
  // dorsiflexion 20, plantarflexion 50; inversion 35, eversion 15.
  at(S::left_pelvic_link) = {0, 0.5, {StopKind::rigid, {}, 0, 0}, column(0, h, {{0.530, 0.030}})};
  at(S::left_thigh) = {
      0.100,
      0.433,
      {StopKind::ball,
       {{D::forward, 120}, {D::backward, 30}, {D::lateral, 45}, {D::medial, 30}},
       45,
       45},
      column(0, h, {{0.500, 0.034}, {0.440, 0.032}, {0.380, 0.029}, {0.320, 0.026}})};
  at(S::left_thigh) = with_features(at(S::left_thigh), 1,
                                    {{"front_of_thigh", {1, 0, 0}},
                                     {"back_of_thigh", {-1, 0, 0}},
                                     {"outer_thigh", {0, 1, 0}},
                                     {"inner_thigh", {0, -1, 0}}});
  at(S::left_shank) = {
      0.0465,
      0.433,
      {StopKind::hinge, {{D::backward, 135}}, 10, 10},
      column(0, h, {{0.260, 0.026}, {0.200, 0.025}, {0.140, 0.020}, {0.080, 0.016}})};
  at(S::left_shank) = with_features(at(S::left_shank), 0, {{"knee_cap", {1, 0, 0}}});
  at(S::left_shank) =
      with_features(at(S::left_shank), 1, {{"shin", {1, 0, 0}}, {"calf", {-1, 0, 0}}});
  // Twist of the foot about its long axis: medial = eversion 15, lateral = inversion 35.
  at(S::left_foot) = {
      0.0145,
      0.40,
      {StopKind::ball, {{D::up, 20}, {D::down, 50}, {D::medial, 10}, {D::lateral, 10}}, 15, 35},
      {}};
  at(S::left_foot).surface = {
      {{-0.022, h, 0.018}, 0.018, {{"heel", {-1, 0, -1}}}},
      {{0.045, h, 0.016}, 0.016, {{"sole", {0, 0, -1}}, {"instep", {0, 0, 1}}}},
      {{0.095, h, 0.011}, 0.011, {{"ball_of_foot", {0, 0, -1}}}},
      {{kToeX - 0.009, h, 0.009}, 0.009, {{"toes", {1, 0, 0}}}},
  };
}

// The table of the left and centre segments (the right ones are mirrored from it).
SpecTable make_left_and_centre() {
  SpecTable t{};
  add_trunk(t);
  add_head_and_neck(t);
  add_shoulder_girdle(t);
  add_arm(t);
  add_leg(t);
  return t;
}

SphereSpec mirrored(SphereSpec s) {
  s.centre.y = -s.centre.y;
  for (auto& f : s.features) {
    f.direction.y = -f.direction.y;
    if (f.name == "left_ear")
      f.name = "right_ear";
    else if (f.name == "right_ear")
      f.name = "left_ear";
  }
  return s;
}

RangeOfMotion mirrored(RangeOfMotion r) {
  for (auto& [d, v] : r.limits) {
    if (d == D::left)
      d = D::right;
    else if (d == D::right)
      d = D::left;
  }
  return r;
}

}  // namespace

const std::array<Vec3, kBodyJointCount>& standard_joint_fractions() {
  static const auto table = [] {
    auto t = kLeftAndCentre;
    for (int i = 0; i < kBodyJointCount; ++i) {
      const JointName j = joint_at(i);
      if (side_of(j) == Side::right) {
        Vec3 v = kLeftAndCentre[static_cast<std::size_t>(index(mirror(j)))];
        v.y = -v.y;
        t[static_cast<std::size_t>(i)] = v;
      }
    }
    return t;
  }();
  return table;
}

const SegmentSpec& segment_spec(SegmentName s) {
  static const auto table = [] {
    auto t = make_left_and_centre();
    for (int i = 0; i < kBodySegmentCount; ++i) {
      const SegmentName seg = segment_at(i);
      const auto ends = anatomical_ends(seg);
      if (side_of(ends.distal) != Side::right) continue;
      SegmentSpec m = t[static_cast<std::size_t>(index(mirror(seg)))];
      for (auto& sphere : m.surface) sphere = mirrored(sphere);
      m.range = mirrored(m.range);
      t[static_cast<std::size_t>(i)] = m;
    }
    return t;
  }();
  assert(index(s) < kBodySegmentCount);
  return table[static_cast<std::size_t>(index(s))];
}

}  // namespace labansim::body

#include "cmotion/puppet/puppet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cmotion/core/check.h"

namespace cmotion::puppet {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

// Direction at absolute angle phi: 0 points down (+y), positive turns
// toward +x.
Vec2 Dir(double phi) { return {std::sin(phi), std::cos(phi)}; }

struct AxisFrame {
  double t;       // clamped projection parameter
  Vec2 axis_pt;   // a + t (b - a)
  Vec2 along;     // unit axis direction
  Vec2 perp;      // unit normal, along rotated +90 degrees
  double length;  // |b - a|
  double radius;  // r(t)
};

AxisFrame Frame(const Capsule& c, const Vec2& p) {
  AxisFrame f;
  const Vec2 ab = c.b - c.a;
  f.length = ab.norm();
  f.along = f.length > 1e-12 ? Vec2(ab / f.length) : Vec2(1, 0);
  f.perp = Vec2(-f.along.y(), f.along.x());
  const double s = f.length > 1e-12 ? (p - c.a).dot(f.along) / f.length : 0.0;
  f.t = std::clamp(s, 0.0, 1.0);
  f.axis_pt = c.a + f.t * ab;
  f.radius = (1 - f.t) * c.ra + f.t * c.rb;
  return f;
}

Material MaterialFor(int part, const Capsule& c, const Vec2& p) {
  const AxisFrame f = Frame(c, p);
  const Vec2 d = (p - f.axis_pt) / f.radius;
  return {part, f.t, d.dot(f.along), d.dot(f.perp)};
}

// Stable hash noise in [0, 1) for the textured background.
double Hash(int x, int y) {
  std::uint32_t h =
      static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return (h & 0xffffff) / static_cast<double>(0x1000000);
}

// Base colours (BGR) of each part.
cv::Vec3d PartColour(int part) {
  switch (static_cast<Part>(part)) {
    case Part::kHead:
    case Part::kNeck:
      return {120, 160, 215};  // skin
    case Part::kHand0:
    case Part::kHand1:
      return {105, 145, 205};
    case Part::kTorso:
      return {60, 70, 190};  // red shirt
    case Part::kPelvis:
      return {120, 70, 40};  // blue trousers
    case Part::kUpperArm0:
      return {40, 150, 230};  // orange sleeves
    case Part::kUpperArm1:
      return {30, 120, 190};
    case Part::kLowerArm0:
      return {80, 180, 90};  // green cuffs
    case Part::kLowerArm1:
      return {60, 140, 70};
    case Part::kUpperLeg0:
      return {150, 90, 50};
    case Part::kUpperLeg1:
      return {115, 70, 40};
    case Part::kLowerLeg0:
      return {170, 130, 70};
    case Part::kLowerLeg1:
      return {130, 100, 55};
    case Part::kFoot0:
      return {40, 40, 45};
    case Part::kFoot1:
      return {30, 30, 35};
  }
  return {128, 128, 128};
}

cv::Vec3b Shade(const Pose& pose, const Material& m, bool pattern) {
  const Capsule& c = pose.parts[m.part];
  cv::Vec3d colour = PartColour(m.part);
  const double length = (c.b - c.a).norm();
  const double radius = (1 - m.t) * c.ra + m.t * c.rb;
  const double along_px = m.t * length + m.e_along * radius;
  const double across_px = m.e_perp * radius;
  const double cell = std::max(3.0, pose.stature_px * 0.03);
  double k = 1.0;
  const Part part = static_cast<Part>(m.part);
  if (pattern) {
    if (part == Part::kTorso || part == Part::kPelvis) {
      const int ca = static_cast<int>(std::floor(along_px / cell));
      const int cp = static_cast<int>(std::floor(across_px / cell));
      k = ((ca + cp) & 1) ? 1.0 : 0.72;  // checks
    } else if (part != Part::kHead && part != Part::kNeck && part != Part::kHand0 &&
               part != Part::kHand1) {
      const int band = static_cast<int>(std::floor(along_px / (0.8 * cell)));
      k = (band & 1) ? 1.0 : 0.65;  // stripes across the limb
    }
  }
  if (part == Part::kHead) {
    // An eye on the forward side and hair on the back of the head.
    if (pose.view == View::kSide) {
      const double ex = m.e_perp + 0.45, ey = m.e_along - 0.05;
      if (ex * ex + ey * ey < 0.03) k = 0.25;
      if (m.e_perp > 0.3 || m.e_along > 0.55) colour = {30, 50, 80};
    } else {
      for (double side : {-0.35, 0.35}) {
        const double ex = m.e_perp - side, ey = m.e_along - 0.05;
        if (ex * ex + ey * ey < 0.02) k = 0.25;
      }
      if (m.e_along > 0.55) colour = {30, 50, 80};
    }
  }
  // Soft shading toward the outline so the figure reads as round.
  const double e2 = std::min(1.0, m.e_along * m.e_along + m.e_perp * m.e_perp);
  k *= 0.8 + 0.2 * std::sqrt(1.0 - e2);
  return {cv::saturate_cast<uchar>(colour[0] * k), cv::saturate_cast<uchar>(colour[1] * k),
          cv::saturate_cast<uchar>(colour[2] * k)};
}

// What the limbs of one pose share: the body at stature S pixels, the
// angles, the view, and the trunk's frame (up along the torso, torso_perp
// to image -x when upright, the neck's base).
struct PoseFrame {
  const Body& body;
  const JointAngles& q;
  double S;
  bool front;
  Vec2 root, up, neck_base, torso_perp, side_x{1, 0};
  Pose* pose;
  void Set(Part part, Vec2 a, Vec2 b, double ra, double rb) const {
    pose->parts[static_cast<int>(part)] = Capsule{a, b, ra, rb};
  }
};

// Torso from the hip centre up to the neck base, pelvis, neck and head;
// their joints.
void BuildTrunk(PoseFrame* f) {
  const Body& body = f->body;
  const double S = f->S;
  f->up = Dir(kPi - f->q.lean);
  f->neck_base = f->root + body.torso * S * f->up;
  f->torso_perp = Vec2(-f->up.y(), f->up.x());
  // Seen from the side, the trunk shows its depth, thinner than its width.
  const double depth = f->front ? 1.0 : 0.72;
  f->Set(Part::kTorso, f->root, f->neck_base, depth * body.waist_radius * S,
         depth * body.chest_radius * S);
  const double pelvis_half = f->front ? body.hip_half_width * S : 0.015 * S;
  f->Set(Part::kPelvis, f->root - pelvis_half * f->side_x, f->root + pelvis_half * f->side_x,
         depth * body.pelvis_radius * S, depth * body.pelvis_radius * S);
  const Vec2 neck_dir = Dir(kPi - f->q.lean - f->q.neck);
  const Vec2 neck_top = f->neck_base + body.neck * S * neck_dir;
  f->Set(Part::kNeck, f->neck_base - 0.02 * S * f->up, neck_top, body.neck_radius * S,
         body.neck_radius * S * 0.95);
  const double head_r = 0.5 * body.head * S;
  const Vec2 head_centre = neck_top + head_r * neck_dir;
  f->Set(Part::kHead, head_centre - 0.12 * head_r * neck_dir,
         head_centre + 0.12 * head_r * neck_dir, 0.88 * head_r, 0.88 * head_r);
  f->pose->joints = {{"pelvis", f->root}, {"neck_base", f->neck_base}, {"head", head_centre}};
}

// Side s's arm (sigma: its mirror sign): shoulder, elbow, wrist.
std::array<Vec2, 3> BuildArm(const PoseFrame& f, int s, double sigma) {
  const Body& body = f.body;
  const double S = f.S, down_phi = -f.q.lean;
  const Vec2 shoulder = f.neck_base - 0.035 * S * f.up +
                        (f.front ? -sigma * body.shoulder_half_width * S : 0.0) * f.torso_perp;
  const double phi_ua = down_phi + sigma * f.q.shoulder[s];
  const Vec2 elbow = shoulder + body.upper_arm * S * Dir(phi_ua);
  const double phi_la = phi_ua + sigma * f.q.elbow[s];
  const Vec2 wrist = elbow + body.lower_arm * S * Dir(phi_la);
  const Vec2 hand_end = wrist + 0.9 * body.hand_radius * S * Dir(phi_la);
  f.Set(s == 0 ? Part::kUpperArm0 : Part::kUpperArm1, shoulder, elbow, body.upper_arm_radius * S,
        body.upper_arm_radius * S * 0.88);
  f.Set(s == 0 ? Part::kLowerArm0 : Part::kLowerArm1, elbow, wrist, body.lower_arm_radius * S,
        body.lower_arm_radius * S * 0.8);
  f.Set(s == 0 ? Part::kHand0 : Part::kHand1, wrist, hand_end, body.hand_radius * S * 0.85,
        body.hand_radius * S);
  return {shoulder, elbow, wrist};
}

// Side s's leg: hip, knee, ankle, toe.
std::array<Vec2, 4> BuildLeg(const PoseFrame& f, int s, double sigma) {
  const Body& body = f.body;
  const double S = f.S;
  const Vec2 hip = f.root + (f.front ? sigma * body.hip_half_width * S : 0.0) * f.side_x;
  const double phi_ul = sigma * f.q.hip[s];
  const Vec2 knee = hip + body.upper_leg * S * Dir(phi_ul);
  const double phi_ll = phi_ul - sigma * f.q.knee[s];
  const Vec2 ankle = knee + body.lower_leg * S * Dir(phi_ll);
  const double phi_foot = phi_ll + sigma * (kPi / 2 + f.q.ankle[s]);
  const double foot_len = (f.front ? 0.55 : 1.0) * body.foot_length * S;
  const Vec2 sole_drop = (body.ankle_height - body.foot_radius) * S * Dir(phi_ll);
  const Vec2 heel = ankle + sole_drop - 0.2 * foot_len * Dir(phi_foot);
  const Vec2 toe = ankle + sole_drop + 0.8 * foot_len * Dir(phi_foot);
  f.Set(s == 0 ? Part::kUpperLeg0 : Part::kUpperLeg1, hip, knee, body.upper_leg_radius * S,
        body.upper_leg_radius * S * 0.8);
  f.Set(s == 0 ? Part::kLowerLeg0 : Part::kLowerLeg1, knee, ankle + 0.5 * sole_drop,
        body.lower_leg_radius * S, body.lower_leg_radius * S * 0.72);
  f.Set(s == 0 ? Part::kFoot0 : Part::kFoot1, heel, toe, body.foot_radius * S,
        body.foot_radius * S * 0.85);
  return {hip, knee, ankle, toe};
}

// The parts from back to front: seen from the side, limb 1 (far) behind
// the trunk and limb 0 (near) in front; from the front, the legs, the arms,
// then the trunk.
void SetDrawingOrder(bool front, Pose* pose) {
  using enum Part;
  const std::array<Part, kPartCount> side_order = {
      kUpperArm1, kLowerArm1, kHand1,     kUpperLeg1, kLowerLeg1, kFoot1,     kPelvis,    kTorso,
      kNeck,      kHead,      kUpperLeg0, kLowerLeg0, kFoot0,     kUpperArm0, kLowerArm0, kHand0};
  const std::array<Part, kPartCount> front_order = {
      kUpperLeg1, kLowerLeg1, kFoot1,     kUpperLeg0, kLowerLeg0, kFoot0, kUpperArm1, kLowerArm1,
      kHand1,     kUpperArm0, kLowerArm0, kHand0,     kPelvis,    kTorso, kNeck,      kHead};
  const auto& order = front ? front_order : side_order;
  for (int k = 0; k < kPartCount; ++k) pose->back_to_front[k] = static_cast<int>(order[k]);
}

}  // namespace

const char* PartName(int part) {
  static const char* kNames[kPartCount] = {
      "pelvis", "torso",       "neck",        "head",   "upper_arm_0", "lower_arm_0",
      "hand_0", "upper_arm_1", "lower_arm_1", "hand_1", "upper_leg_0", "lower_leg_0",
      "foot_0", "upper_leg_1", "lower_leg_1", "foot_1"};
  CMOTION_CHECK(part >= 0 && part < kPartCount) << "part " << part;
  return kNames[part];
}

PartGroup GroupOfPart(int part) {
  CMOTION_CHECK(part >= 0 && part < kPartCount) << "part " << part;
  switch (static_cast<Part>(part)) {
    case Part::kPelvis:
    case Part::kTorso:
    case Part::kNeck:
    case Part::kHead:
      return PartGroup::kBody;
    case Part::kUpperArm0:
    case Part::kLowerArm0:
    case Part::kHand0:
    case Part::kUpperArm1:
    case Part::kLowerArm1:
    case Part::kHand1:
      return PartGroup::kArms;
    default:
      return PartGroup::kLegs;
  }
}

const char* PartGroupName(int group) {
  static const char* kNames[kPartGroupCount] = {"legs", "arms", "body"};
  CMOTION_CHECK(group >= 0 && group < kPartGroupCount) << "part group " << group;
  return kNames[group];
}

cv::Mat PartGroupLabels(const cv::Mat& parts) {
  CMOTION_CHECK(parts.type() == CV_8UC1) << "PartGroupLabels: CV_8UC1 part labels";
  cv::Mat table(1, 256, CV_8UC1, cv::Scalar(0));
  for (int part = 0; part < kPartCount; ++part) {
    table.at<uchar>(part + 1) = static_cast<uchar>(1 + static_cast<int>(GroupOfPart(part)));
  }
  cv::Mat groups;
  cv::LUT(parts, table, groups);
  return groups;
}

double Capsule::Distance(const Vec2& p) const {
  const AxisFrame f = Frame(*this, p);
  return (p - f.axis_pt).norm() - f.radius;
}

Vec2 Pose::PointOf(const Material& m) const {
  CMOTION_CHECK(m.part >= 0 && m.part < kPartCount);
  const Capsule& c = parts[m.part];
  const Vec2 ab = c.b - c.a;
  const double length = ab.norm();
  const Vec2 along = length > 1e-12 ? Vec2(ab / length) : Vec2(1, 0);
  const Vec2 perp(-along.y(), along.x());
  const double radius = (1 - m.t) * c.ra + m.t * c.rb;
  return c.a + m.t * ab + radius * (m.e_along * along + m.e_perp * perp);
}

int Pose::PartAt(const Vec2& p) const {
  for (int k = kPartCount - 1; k >= 0; --k) {
    const int part = back_to_front[k];
    if (parts[part].Distance(p) <= 0) return part;
  }
  return -1;
}

std::optional<Material> Pose::MaterialInside(const Vec2& p) const {
  const int part = PartAt(p);
  if (part < 0) return std::nullopt;
  return MaterialFor(part, parts[part], p);
}

Material Pose::MaterialOnBoundary(const Vec2& p) const {
  int best = 0;
  double best_abs = std::numeric_limits<double>::infinity();
  for (int part = 0; part < kPartCount; ++part) {
    const double d = std::abs(parts[part].Distance(p));
    if (d < best_abs) best_abs = d, best = part;
  }
  return SurfaceMaterial(best, p);
}

Material Pose::SurfaceMaterial(int part, const Vec2& p) const {
  CMOTION_CHECK(part >= 0 && part < kPartCount);
  Material m = MaterialFor(part, parts[part], p);
  const double norm = std::hypot(m.e_along, m.e_perp);
  if (norm > 1e-12) {
    m.e_along /= norm;
    m.e_perp /= norm;
  } else {
    m.e_perp = 1;
  }
  return m;
}

double Pose::LowestY() const {
  double lowest = -std::numeric_limits<double>::infinity();
  for (Part part : {Part::kFoot0, Part::kFoot1, Part::kLowerLeg0, Part::kLowerLeg1}) {
    const Capsule& c = parts[static_cast<int>(part)];
    lowest = std::max({lowest, c.a.y() + c.ra, c.b.y() + c.rb});
  }
  return lowest;
}

Pose BuildPose(const Body& body, View view, const JointAngles& q, const Vec2& root,
               double stature_px) {
  body.Check();
  CMOTION_CHECK(stature_px > 0);
  Pose pose;
  pose.view = view;
  pose.stature_px = stature_px;
  pose.root = root;
  PoseFrame f{body, q, stature_px, view == View::kFront, root, {}, {}, {}, {1, 0}, &pose};
  BuildTrunk(&f);
  for (int s = 0; s < 2; ++s) {
    const double sigma = (f.front && s == 1) ? -1.0 : 1.0;
    const std::string tag = "_" + std::to_string(s);
    const std::array<Vec2, 3> arm = BuildArm(f, s, sigma);
    const std::array<Vec2, 4> leg = BuildLeg(f, s, sigma);
    pose.joints.insert(pose.joints.end(), {{"shoulder" + tag, arm[0]},
                                           {"elbow" + tag, arm[1]},
                                           {"wrist" + tag, arm[2]},
                                           {"hip" + tag, leg[0]},
                                           {"knee" + tag, leg[1]},
                                           {"ankle" + tag, leg[2]},
                                           {"toe" + tag, leg[3]}});
  }
  SetDrawingOrder(f.front, &pose);
  return pose;
}

void RenderOptions::Check() const {
  CMOTION_CHECK(size.width >= 16 && size.height >= 16)
      << "RenderOptions.size " << size.width << "x" << size.height;
  CMOTION_CHECK(size.width <= 8192 && size.height <= 8192) << "RenderOptions.size";
}

cv::Mat RenderBackground(const RenderOptions& options) {
  options.Check();
  if (options.background == Background::kTransparent) {
    return cv::Mat(options.size, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  }
  cv::Mat bg(options.size, CV_8UC3);
  const int h = options.size.height;
  for (int y = 0; y < h; ++y) {
    cv::Vec3b* row = bg.ptr<cv::Vec3b>(y);
    for (int x = 0; x < options.size.width; ++x) {
      if (options.background == Background::kPlain) {
        row[x] = {200, 200, 200};
        continue;
      }
      // Sky gradient above a tiled floor, with a little fixed noise.
      const double n = Hash(x, y) * 16 - 8;
      if (y < 0.78 * h) {
        const double g = static_cast<double>(y) / h;
        row[x] = {cv::saturate_cast<uchar>(225 - 40 * g + n),
                  cv::saturate_cast<uchar>(205 - 25 * g + n),
                  cv::saturate_cast<uchar>(185 - 10 * g + n)};
      } else {
        const int tile = ((x / 24) + (y / 12)) & 1;
        const double base = tile ? 150 : 128;
        row[x] = {cv::saturate_cast<uchar>(base - 20 + n), cv::saturate_cast<uchar>(base + n),
                  cv::saturate_cast<uchar>(base + 12 + n)};
      }
    }
  }
  return bg;
}

void RenderPose(const Pose& pose, const RenderOptions& options, cv::Mat* image, cv::Mat* mask,
                cv::Mat* parts) {
  options.Check();
  const cv::Size size = options.size;
  cv::Mat owner(size, CV_8SC1, cv::Scalar(-1));
  // Painter's order: each part overwrites what is behind it.
  for (int k = 0; k < kPartCount; ++k) {
    const int part = pose.back_to_front[k];
    const Capsule& c = pose.parts[part];
    const double r = std::max(c.ra, c.rb);
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min(c.a.x(), c.b.x()) - r)));
    const int x1 =
        std::min(size.width - 1, static_cast<int>(std::ceil(std::max(c.a.x(), c.b.x()) + r)));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min(c.a.y(), c.b.y()) - r)));
    const int y1 =
        std::min(size.height - 1, static_cast<int>(std::ceil(std::max(c.a.y(), c.b.y()) + r)));
    for (int y = y0; y <= y1; ++y) {
      signed char* row = owner.ptr<signed char>(y);
      for (int x = x0; x <= x1; ++x) {
        if (c.Distance(Vec2(x + 0.5, y + 0.5)) <= 0) row[x] = static_cast<signed char>(part);
      }
    }
  }
  cv::Mat background = RenderBackground(options);
  const bool alpha = options.background == Background::kTransparent;
  if (mask != nullptr) mask->create(size, CV_8UC1);
  if (parts != nullptr) owner.convertTo(*parts, CV_8UC1, 1, 1);  // -1 (none) -> 0
  if (image != nullptr) *image = background;
  for (int y = 0; y < size.height; ++y) {
    const signed char* own = owner.ptr<signed char>(y);
    for (int x = 0; x < size.width; ++x) {
      const int part = own[x];
      if (mask != nullptr) mask->at<uchar>(y, x) = part >= 0 ? 255 : 0;
      if (part < 0 || image == nullptr) continue;
      const Vec2 p(x + 0.5, y + 0.5);
      const cv::Vec3b colour = Shade(pose, MaterialFor(part, pose.parts[part], p), options.pattern);
      if (alpha) {
        image->at<cv::Vec4b>(y, x) = {colour[0], colour[1], colour[2], 255};
      } else {
        image->at<cv::Vec3b>(y, x) = colour;
      }
    }
  }
}

}  // namespace cmotion::puppet

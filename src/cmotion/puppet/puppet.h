// The procedural articulated figure: a pose built from a body and joint
// angles, rendered as smooth filled capsules, with the ground truth every
// evaluation needs (material coordinates of any point, the same material
// point in any other pose or body).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "cmotion/puppet/body.h"
#include "cmotion/puppet/motion.h"

namespace cmotion::puppet {

/// Body parts; "0" and "1" are the two sides (see View).
enum class Part : int {
  kPelvis,
  kTorso,
  kNeck,
  kHead,
  kUpperArm0,
  kLowerArm0,
  kHand0,
  kUpperArm1,
  kLowerArm1,
  kHand1,
  kUpperLeg0,
  kLowerLeg0,
  kFoot0,
  kUpperLeg1,
  kLowerLeg1,
  kFoot1,
};
inline constexpr int kPartCount = 16;
const char* PartName(int part);

/// The parts grouped as the per-part scores count them (eval/part_scores.h):
/// legs = upper and lower legs and feet; arms = upper and lower arms and
/// hands; body = pelvis, torso, neck and head.
enum class PartGroup : int { kLegs, kArms, kBody };
inline constexpr int kPartGroupCount = 3;
/// The group of part `part` (0 … kPartCount − 1).
PartGroup GroupOfPart(int part);
/// "legs", "arms" or "body".
const char* PartGroupName(int group);

/// A tapered capsule: the points within radius r(t) = (1-t) ra + t rb of the
/// axis point a + t (b - a), t clamped to [0, 1]. Pixels, image frame.
struct Capsule {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double ra = 1;
  double rb = 1;

  /// Signed distance-like value: |p - axis(t*)| - r(t*), t* the clamped
  /// projection of p. Negative inside, 0 on the surface.
  double Distance(const Eigen::Vector2d& p) const;
};

/// A material point: part, axis parameter t in [0, 1], and the offset from
/// the axis point in units of the local radius, along (e_along, beyond the
/// caps) and across (e_perp) the axis. |e| = 1 on the part's surface. The
/// same material point exists in every pose and every body.
struct Material {
  int part = -1;
  double t = 0;
  double e_along = 0;
  double e_perp = 0;
};

/// A posed figure in image coordinates (pixels, y down).
struct Pose {
  View view = View::kSide;
  double stature_px = 0;
  Eigen::Vector2d root = Eigen::Vector2d::Zero();  // the hip joint centre
  std::array<Capsule, kPartCount> parts;
  /// Part indices from back to front (painter's order).
  std::array<int, kPartCount> back_to_front{};
  /// Named joints: pelvis, neck_base, head, shoulder_0, elbow_0, wrist_0,
  /// hip_0, knee_0, ankle_0, toe_0 and the same for side 1.
  std::vector<std::pair<std::string, Eigen::Vector2d>> joints;

  /// Image position of a material point.
  Eigen::Vector2d PointOf(const Material& m) const;
  /// Material of the front-most part covering `p`, if any.
  std::optional<Material> MaterialInside(const Eigen::Vector2d& p) const;
  /// Material of the part whose surface passes closest to `p` (for points on
  /// the silhouette's outline), projected onto that surface (|e| = 1).
  Material MaterialOnBoundary(const Eigen::Vector2d& p) const;
  /// Material of `p` relative to part `part`, projected onto its surface.
  Material SurfaceMaterial(int part, const Eigen::Vector2d& p) const;
  /// The part covering `p` front-most, or -1.
  int PartAt(const Eigen::Vector2d& p) const;
  /// Largest y of any foot or shin point (the sole).
  double LowestY() const;
};

/// Builds the pose of `body` at `angles`, hip centre at `root`.
Pose BuildPose(const Body& body, View view, const JointAngles& angles, const Eigen::Vector2d& root,
               double stature_px);

enum class Background { kPlain, kTextured, kTransparent };

/// How frames are drawn.
struct RenderOptions {
  cv::Size size{360, 300};
  Background background = Background::kTextured;
  bool pattern = true;  // stripes and checks on the clothes
  void Check() const;
};

/// Draws `pose`: `image` is CV_8UC3 (or CV_8UC4 with alpha = mask for a
/// transparent background), `mask` CV_8UC1 0/255 (pixel centres inside),
/// `parts` CV_8UC1 the part labels: 0 background, 1 + the Part drawn
/// front-most at the pixel (the mask's pixels exactly). Any may be null.
void RenderPose(const Pose& pose, const RenderOptions& options, cv::Mat* image, cv::Mat* mask,
                cv::Mat* parts = nullptr);

/// Part labels (RenderPose's `parts`: 0 background, 1 + Part) turned into
/// group labels: 0 background, 1 + PartGroup.
cv::Mat PartGroupLabels(const cv::Mat& parts);

/// The background alone (what is behind the figure).
cv::Mat RenderBackground(const RenderOptions& options);

}  // namespace cmotion::puppet

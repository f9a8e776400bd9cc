// Motions of the procedural figure: joint-angle curves over a phase, and
// how the root travels.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace cmotion::puppet {

/// Side view: the figure faces +x, limb 0 is the near side (drawn in front of
/// the torso), limb 1 the far side (behind). Front view: the figure faces the
/// camera, limb 0 is on the image's +x side, limb 1 on the -x side, and
/// positive angles move a limb away from the body's midline.
enum class View { kSide, kFront };

/// Joint angles in radians. Arms are relative to the torso's down direction,
/// legs to the world's down direction; positive is forward (side view) or
/// outward (front view). Elbow flexion swings the forearm forward, knee
/// flexion swings the shin backward.
struct JointAngles {
  double lean = 0;  // torso about the hips, forward positive
  double neck = 0;  // head about the neck base, forward positive
  std::array<double, 2> shoulder{0, 0};
  std::array<double, 2> elbow{0, 0};
  std::array<double, 2> hip{0, 0};
  std::array<double, 2> knee{0, 0};
  std::array<double, 2> ankle{0, 0};  // foot pitch, toe up positive
};

/// Timing of a motion in frames.
struct MotionTiming {
  double period_frames = 24;  // one cycle at speed 1
  double speed = 1;           // cycles run `speed` times faster
  double phase = 0;           // cycle offset at frame 0, in cycles
  double travel = 1;          // scale of the forward root travel (0: in place)

  void Check() const;
  /// The motion's phase in radians at frame `t` (fractional frames allowed).
  double PhaseAt(double t) const;
};

/// One motion's definition.
struct MotionSpec {
  std::string name;
  View view = View::kSide;
  /// Root advance per cycle, in units of the body's leg length.
  double travel_per_cycle = 0;
};

const std::vector<std::string>& MotionNames();
/// Throws InputError for an unknown name.
MotionSpec MotionByName(const std::string& name);
/// The joint angles of `motion` at phase `phase` (radians).
JointAngles EvaluateMotion(const MotionSpec& motion, double phase);
/// Upward lift of the root above ground contact (jumps, run flight), in
/// units of stature.
double MotionLift(const MotionSpec& motion, double phase);

}  // namespace cmotion::puppet

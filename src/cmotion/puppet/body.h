// Body proportions of the procedural figure ("puppet"): the ground-truth
// generator behind tests, the demo and benchmarks.
#pragma once

#include <string>
#include <vector>

namespace cmotion::puppet {

/// Proportions of an articulated 2D figure. Lengths and radii are fractions
/// of the figure's standing height (stature); `stature` is the height
/// relative to the adult preset. The vertical chain ankle + lower leg + upper
/// leg + torso + neck + head diameter sums to 1.
struct Body {
  std::string name = "adult";
  double stature = 1.0;

  double ankle_height = 0.04;  // sole to ankle joint
  double lower_leg = 0.24;
  double upper_leg = 0.24;
  double torso = 0.30;  // hip joint to neck base
  double neck = 0.05;
  double head = 0.13;  // head height (diameter)

  double upper_arm = 0.17;
  double lower_arm = 0.15;

  double shoulder_half_width = 0.10;  // front view: shoulder joint offset
  double hip_half_width = 0.05;       // front view: hip joint offset
  double chest_radius = 0.10;         // torso half-width at the shoulders
  double waist_radius = 0.075;        // torso half-width at the hips
  double pelvis_radius = 0.085;
  double neck_radius = 0.028;
  double upper_arm_radius = 0.034;
  double lower_arm_radius = 0.027;
  double hand_radius = 0.030;
  double upper_leg_radius = 0.052;
  double lower_leg_radius = 0.038;
  double foot_length = 0.12;
  double foot_radius = 0.024;

  /// Throws CheckError naming the first field out of range.
  void Check() const;
  /// Sum of the vertical chain; 1 for a consistent body.
  double VerticalSum() const;
};

/// Names of the built-in presets: adult, tall-slim, stocky, child,
/// long-legged.
const std::vector<std::string>& BodyPresetNames();

/// The preset called `name`; throws InputError for an unknown name.
Body BodyPreset(const std::string& name);

}  // namespace cmotion::puppet

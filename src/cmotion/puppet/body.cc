#include "cmotion/puppet/body.h"

#include <cmath>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion::puppet {

void Body::Check() const {
  const std::pair<const char*, double> positive[] = {
      {"stature", stature},
      {"ankle_height", ankle_height},
      {"lower_leg", lower_leg},
      {"upper_leg", upper_leg},
      {"torso", torso},
      {"neck", neck},
      {"head", head},
      {"upper_arm", upper_arm},
      {"lower_arm", lower_arm},
      {"chest_radius", chest_radius},
      {"waist_radius", waist_radius},
      {"pelvis_radius", pelvis_radius},
      {"neck_radius", neck_radius},
      {"upper_arm_radius", upper_arm_radius},
      {"lower_arm_radius", lower_arm_radius},
      {"hand_radius", hand_radius},
      {"upper_leg_radius", upper_leg_radius},
      {"lower_leg_radius", lower_leg_radius},
      {"foot_length", foot_length},
      {"foot_radius", foot_radius},
  };
  for (const auto& [field, value] : positive) {
    CMOTION_CHECK(value > 0 && value < 2) << "Body." << field << " = " << value;
  }
  CMOTION_CHECK(shoulder_half_width >= 0) << "Body.shoulder_half_width";
  CMOTION_CHECK(hip_half_width >= 0) << "Body.hip_half_width";
  CMOTION_CHECK(std::abs(VerticalSum() - 1.0) < 0.02)
      << "Body vertical chain sums to " << VerticalSum() << ", expected 1";
}

double Body::VerticalSum() const {
  return ankle_height + lower_leg + upper_leg + torso + neck + head;
}

const std::vector<std::string>& BodyPresetNames() {
  static const std::vector<std::string> kNames = {"adult", "tall-slim", "stocky", "child",
                                                  "long-legged"};
  return kNames;
}

Body BodyPreset(const std::string& name) {
  Body b;  // adult defaults
  b.name = name;
  if (name == "adult") {
    return b;
  }
  if (name == "tall-slim") {
    b.stature = 1.12;
    b.upper_leg = 0.25, b.lower_leg = 0.25, b.torso = 0.29, b.head = 0.12;
    b.neck = 0.05, b.ankle_height = 0.04;
    const double k = 0.74;
    for (double* r :
         {&b.chest_radius, &b.waist_radius, &b.pelvis_radius, &b.upper_arm_radius,
          &b.lower_arm_radius, &b.upper_leg_radius, &b.lower_leg_radius, &b.neck_radius}) {
      *r *= k;
    }
    b.shoulder_half_width *= 0.85, b.hip_half_width *= 0.8;
    b.upper_arm = 0.18, b.lower_arm = 0.16;
    return b;
  }
  if (name == "stocky") {
    b.stature = 0.92;
    b.upper_leg = 0.22, b.lower_leg = 0.22, b.torso = 0.34, b.head = 0.14;
    b.neck = 0.04, b.ankle_height = 0.04;
    const double k = 1.42;
    for (double* r : {&b.chest_radius, &b.waist_radius, &b.pelvis_radius, &b.upper_arm_radius,
                      &b.lower_arm_radius, &b.upper_leg_radius, &b.lower_leg_radius, &b.neck_radius,
                      &b.hand_radius}) {
      *r *= k;
    }
    b.waist_radius *= 1.1;
    b.shoulder_half_width *= 1.3, b.hip_half_width *= 1.4;
    b.upper_arm = 0.16, b.lower_arm = 0.14;
    return b;
  }
  if (name == "child") {
    b.stature = 0.62;
    b.upper_leg = 0.20, b.lower_leg = 0.20, b.torso = 0.32, b.head = 0.18;
    b.neck = 0.04, b.ankle_height = 0.06;
    b.upper_arm = 0.15, b.lower_arm = 0.13;
    b.chest_radius = 0.095, b.waist_radius = 0.085, b.pelvis_radius = 0.085;
    b.upper_arm_radius = 0.036, b.lower_arm_radius = 0.030;
    b.upper_leg_radius = 0.055, b.lower_leg_radius = 0.042;
    b.hand_radius = 0.034, b.foot_length = 0.12, b.foot_radius = 0.03;
    return b;
  }
  if (name == "long-legged") {
    b.stature = 1.05;
    b.upper_leg = 0.28, b.lower_leg = 0.27, b.torso = 0.25, b.head = 0.12;
    b.neck = 0.045, b.ankle_height = 0.035;
    b.upper_arm = 0.16, b.lower_arm = 0.145;
    b.chest_radius = 0.085, b.waist_radius = 0.065, b.pelvis_radius = 0.075;
    b.upper_leg_radius = 0.045, b.lower_leg_radius = 0.032;
    return b;
  }
  std::string known;
  for (const std::string& n : BodyPresetNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--body", "unknown body '" + name + "' (known: " + known + ")");
}

}  // namespace cmotion::puppet

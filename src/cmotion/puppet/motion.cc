#include "cmotion/puppet/motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion::puppet {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double Deg(double degrees) { return degrees * kPi / 180.0; }
// 0 at phase 0, 1 at phase pi, smooth: a cycle out and back.
double Ease(double p) { return 0.5 - 0.5 * std::cos(p); }

JointAngles Walk(double p) {
  JointAngles a;
  a.lean = Deg(4);
  for (int s = 0; s < 2; ++s) {
    const double q = p + s * kPi;
    a.hip[s] = Deg(24) * std::sin(q);
    // The knee flexes most in early swing, right after toe-off.
    a.knee[s] = Deg(6) + Deg(44) * std::pow(std::max(0.0, std::sin(q + 0.9)), 2.0);
    a.ankle[s] = Deg(8) * std::sin(q + 0.4);
    a.shoulder[s] = -Deg(22) * std::sin(q);
    a.elbow[s] = Deg(14) + Deg(12) * Ease(q + kPi / 2);
  }
  return a;
}

JointAngles Run(double p) {
  JointAngles a;
  a.lean = Deg(12);
  a.neck = -Deg(6);
  for (int s = 0; s < 2; ++s) {
    const double q = p + s * kPi;
    a.hip[s] = Deg(8) + Deg(38) * std::sin(q);
    a.knee[s] = Deg(20) + Deg(80) * std::pow(std::max(0.0, std::sin(q + 1.1)), 1.5);
    a.ankle[s] = Deg(12) * std::sin(q + 0.5);
    a.shoulder[s] = -Deg(40) * std::sin(q);
    a.elbow[s] = Deg(85);
  }
  return a;
}

JointAngles Wave(double p) {
  JointAngles a;
  a.shoulder[0] = Deg(150) + Deg(8) * std::sin(p);
  a.elbow[0] = Deg(25) + Deg(35) * std::sin(p);
  a.shoulder[1] = Deg(8);
  a.elbow[1] = Deg(6);
  a.hip[0] = a.hip[1] = Deg(5);
  a.neck = Deg(3) * std::sin(p);
  return a;
}

JointAngles JumpingJack(double p) {
  JointAngles a;
  const double s = Ease(p);
  for (int side = 0; side < 2; ++side) {
    a.shoulder[side] = Deg(10) + Deg(150) * s;
    a.elbow[side] = Deg(8) * (1 - s);
    a.hip[side] = Deg(3) + Deg(20) * s;
    a.knee[side] = Deg(10) * std::abs(std::sin(p));
  }
  return a;
}

JointAngles Squat(double p) {
  JointAngles a;
  const double s = Ease(p);
  a.lean = Deg(38) * s;
  for (int side = 0; side < 2; ++side) {
    a.hip[side] = Deg(75) * s;
    a.knee[side] = Deg(115) * s;
    a.ankle[side] = 0;
    a.shoulder[side] = Deg(8) + Deg(75) * s;
    a.elbow[side] = Deg(10) * s;
  }
  // The feet stay flat: the shin leans forward by knee - hip, the foot
  // pitches back by the same amount relative to the shin.
  for (int side = 0; side < 2; ++side) a.ankle[side] = a.knee[side] - a.hip[side];
  return a;
}

JointAngles Kick(double p) {
  JointAngles a;
  const double s = Ease(p);
  // Near leg kicks forward; the knee chambers on the way and extends at top.
  a.hip[0] = Deg(85) * s;
  a.knee[0] = Deg(75) * std::sin(kPi * s) * (1 - 0.5 * s);
  a.ankle[0] = -Deg(20) * s;
  a.hip[1] = -Deg(6) * s;
  a.knee[1] = Deg(8) * s;
  a.lean = -Deg(12) * s;
  a.shoulder[0] = -Deg(25) * s;
  a.shoulder[1] = Deg(35) * s;
  a.elbow[0] = a.elbow[1] = Deg(20) + Deg(20) * s;
  return a;
}

JointAngles Bend(double p) {
  JointAngles a;
  const double s = Ease(p);
  a.lean = Deg(82) * s;
  a.neck = -Deg(15) * s;
  for (int side = 0; side < 2; ++side) {
    // Arms hang toward the ground: relative to the torso they swing forward
    // by the lean, plus a little reach.
    a.shoulder[side] = a.lean + Deg(6) + Deg(10) * s;
    a.elbow[side] = Deg(6);
    a.hip[side] = -Deg(8) * s;
    a.knee[side] = Deg(6) * s;
    a.ankle[side] = Deg(8) * s;
  }
  return a;
}

}  // namespace

void MotionTiming::Check() const {
  CMOTION_CHECK(period_frames > 0) << "MotionTiming.period_frames";
  CMOTION_CHECK(std::isfinite(speed)) << "MotionTiming.speed";
  CMOTION_CHECK(std::isfinite(phase)) << "MotionTiming.phase";
  CMOTION_CHECK(std::isfinite(travel)) << "MotionTiming.travel";
}

double MotionTiming::PhaseAt(double t) const {
  return 2 * kPi * (speed * t / period_frames + phase);
}

const std::vector<std::string>& MotionNames() {
  static const std::vector<std::string> kNames = {"walk",  "run",  "wave", "jumpingjack",
                                                  "squat", "kick", "bend"};
  return kNames;
}

MotionSpec MotionByName(const std::string& name) {
  if (name == "walk") return {name, View::kSide, 1.3};
  if (name == "run") return {name, View::kSide, 2.4};
  if (name == "wave") return {name, View::kFront, 0};
  if (name == "jumpingjack") return {name, View::kFront, 0};
  if (name == "squat") return {name, View::kSide, 0};
  if (name == "kick") return {name, View::kSide, 0};
  if (name == "bend") return {name, View::kSide, 0};
  std::string known;
  for (const std::string& n : MotionNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--motion", "unknown motion '" + name + "' (known: " + known + ")");
}

JointAngles EvaluateMotion(const MotionSpec& motion, double phase) {
  const std::string& n = motion.name;
  if (n == "walk") return Walk(phase);
  if (n == "run") return Run(phase);
  if (n == "wave") return Wave(phase);
  if (n == "jumpingjack") return JumpingJack(phase);
  if (n == "squat") return Squat(phase);
  if (n == "kick") return Kick(phase);
  if (n == "bend") return Bend(phase);
  CMOTION_CHECK(false) << "unknown motion " << n;
  return {};
}

double MotionLift(const MotionSpec& motion, double phase) {
  if (motion.name == "jumpingjack") return 0.07 * std::abs(std::sin(phase));
  if (motion.name == "run") return 0.025 * std::pow(std::sin(2 * phase), 2.0);
  return 0;
}

}  // namespace cmotion::puppet

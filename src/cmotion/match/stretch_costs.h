// The step and gap costs of the final stage's order-preserving alignment
// (AlignCycles in match/cycle_alignment.h, match/crossed_limbs.cc).
#pragma once

#include <vector>

namespace cmotion {

/// Steps of 0 to 2u dense positions at stretch_penalty ((step − u) / u)²,
/// longer ones (gaps: material of one contour the other does not show) at
/// gap_open + gap_extend per skipped sample; `band`: how far, in dense
/// positions, an alignment is searched from a given one.
struct StretchCosts {
  double stretch_penalty = 0.2, gap_open = 1, gap_extend = 0.05;
  int band = 20;
};

/// The cost of each step of 0..2u dense positions (u per sample).
inline std::vector<double> StepCosts(int u, double stretch_penalty) {
  std::vector<double> cost(2 * u + 1);
  for (int st = 0; st <= 2 * u; ++st) {
    const double x = static_cast<double>(st - u) / u;
    cost[st] = stretch_penalty * x * x;
  }
  return cost;
}

}  // namespace cmotion

#include "cmotion/core/fast_log.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace cmotion {
namespace {

// Against std::log over the whole normal range, log-uniformly, and densely
// around 1 and the mantissa's split at √2, where cancellation or the
// exponent's switch would show.
TEST(FastLog, MatchesStdLog) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-1000, 1000), near(-1e-3, 1e-3);
  double worst = 0;
  auto check = [&](double x) {
    const double want = std::log(x), got = FastLog(x);
    // Relative to the value, or absolute where log x is near 0.
    const double err = std::abs(got - want) / std::max(1.0, std::abs(want));
    worst = std::max(worst, err);
    ASSERT_LT(err, 8 * std::numeric_limits<double>::epsilon()) << x;
  };
  for (int k = 0; k < 100000; ++k) check(std::exp2(exponent(rng)));
  for (int k = 0; k < 100000; ++k) check(1 + near(rng));
  for (int k = 0; k < 100000; ++k) check(std::sqrt(2.0) * (1 + near(rng)));
  for (double x : {1.0, 2.0, 0.5, std::sqrt(2.0), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), 1e-300, 3.0, 10.0}) {
    check(x);
  }
  EXPECT_EQ(FastLog(1.0), 0.0);
  EXPECT_GT(worst, 0.0);  // the comparison saw differences: it is not std::log itself
}

}  // namespace
}  // namespace cmotion

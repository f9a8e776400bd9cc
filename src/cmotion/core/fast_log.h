// A branch-free natural logarithm, for loops the compiler should vectorize
// (std::log is a library call that stops them).
#pragma once

#include <bit>
#include <cstdint>
#include <numbers>

namespace cmotion {

/// log x for a positive, normal, finite x (anything else gives a
/// meaningless value, not a trap): x = 2^e m with m in [√½, √2), and
/// log m = 2 atanh s = 2 (s + s³/3 + … + s¹⁹/19), s = (m − 1) / (m + 1),
/// |s| <= 0.172, truncated where the next term is below 3e-17 of the sum.
/// Within a few units in the last place of std::log (fast_log_test.cc).
[[gnu::always_inline]] inline double FastLog(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  // The exponent field as a double, exactly: 2^52 + field, less 2^52.
  const double field =
      std::bit_cast<double>((bits >> 52) | 0x4330000000000000ULL) - 4503599627370496.0;
  double m = std::bit_cast<double>((bits & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL);
  const bool high = m > std::numbers::sqrt2;
  m = high ? 0.5 * m : m;
  const double e = field - (high ? 1022.0 : 1023.0);
  const double s = (m - 1) / (m + 1), s2 = s * s;
  const double series =
      1 + s2 * (1.0 / 3 +
                s2 * (1.0 / 5 +
                      s2 * (1.0 / 7 +
                            s2 * (1.0 / 9 +
                                  s2 * (1.0 / 11 +
                                        s2 * (1.0 / 13 +
                                              s2 * (1.0 / 15 + s2 * (1.0 / 17 + s2 / 19))))))));
  return e * std::numbers::ln2 + 2 * s * series;
}

}  // namespace cmotion

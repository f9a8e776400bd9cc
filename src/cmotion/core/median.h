// The median of a few values.
#pragma once

#include <algorithm>
#include <vector>

namespace cmotion {

/// The element at size / 2 in sorted order (the upper median); 0 when empty.
inline double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace cmotion

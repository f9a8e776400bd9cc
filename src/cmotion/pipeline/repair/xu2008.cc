#include "cmotion/pipeline/repair/xu2008.h"

#include "cmotion/core/check.h"

namespace cmotion::repair {

std::vector<int> XuSequence(const RepairReference& reference, bool mirrored,
                            const std::vector<double>& near, const std::vector<double>& far,
                            int count, int threads) {
  const RepairReference::Templates& templates = reference.templates(mirrored, threads);
  const std::vector<int>& pick = templates.frames;
  const std::vector<std::vector<double>>& d = templates.distances;
  const int m = static_cast<int>(pick.size());
  auto nearest = [&](const std::vector<double>& to) {
    int best = 0;
    for (int i = 1; i < m; ++i) {
      if (to[pick[i]] < to[pick[best]]) best = i;
    }
    return best;
  };
  const int s0 = nearest(near), e0 = nearest(far);
  const double kInf = 1e300;
  // cost[k][p * m + c]: the best sum over gap frames 1..k with p at k-1, c at k.
  std::vector<std::vector<double>> cost(count + 1, std::vector<double>(m * m, kInf));
  std::vector<std::vector<int>> from(count + 1, std::vector<int>(m * m, -1));
  for (int c = 0; c < m; ++c) {
    if (c != s0) cost[1][s0 * m + c] = d[s0][c];
  }
  for (int k = 2; k <= count; ++k) {
    for (int p = 0; p < m; ++p) {
      for (int q = 0; q < m; ++q) {
        const double base = cost[k - 1][q * m + p];
        if (base >= kInf) continue;
        for (int c = 0; c < m; ++c) {
          if (c == p || c == q) continue;
          const double v = base + d[p][c];
          if (v < cost[k][p * m + c]) {
            cost[k][p * m + c] = v;
            from[k][p * m + c] = q;
          }
        }
      }
    }
  }
  int bp = -1, bc = -1;
  double best = kInf;
  for (int p = 0; p < m; ++p) {
    for (int c = 0; c < m; ++c) {
      const double v = cost[count][p * m + c];
      if (v >= kInf) continue;
      const double total = v + (c == e0 ? 0.0 : d[c][e0]);
      if (total < best) best = total, bp = p, bc = c;
    }
  }
  CMOTION_CHECK(bc >= 0) << "XuSequence: no sequence";
  std::vector<int> seq(count + 1);
  seq[count] = bc;
  int p = bp, c = bc;
  for (int k = count; k >= 1; --k) {
    seq[k] = c;
    const int q = k >= 2 ? from[k][p * m + c] : s0;
    c = p;
    p = q;
  }
  seq[0] = s0;
  for (int& i : seq) i = pick[i];
  return seq;
}

}  // namespace cmotion::repair

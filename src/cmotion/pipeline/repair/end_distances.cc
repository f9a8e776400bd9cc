#include "cmotion/pipeline/repair/end_distances.h"

#include <algorithm>

#include "cmotion/core/parallel.h"
#include "cmotion/match/shape_distance.h"
#include "cmotion/pipeline/repair/layers.h"

namespace cmotion::repair {

std::vector<double> DistancesToReference(const Eigen::MatrixXd& h, const RepairReference& reference,
                                         bool mirrored) {
  std::vector<double> d(reference.frames());
  for (int t = 0; t < reference.frames(); ++t) {
    d[t] = ShapeDistanceFromHistograms(h, reference.histograms(t, mirrored));
  }
  return d;
}

EndDistances DistancesOfEnds(const GapContext& context, const RepairReference& reference,
                             const RepairOptions& options) {
  std::vector<double> near[2], far[2];
  const ClipFrame* ends[2] = {context.before.empty() ? nullptr : &context.before[0],
                              context.after.empty() ? nullptr : &context.after[0]};
  double score[2] = {0, 0};
  Eigen::MatrixXd end_histograms[2];
  for (int side = 0; side < 2; ++side) {
    if (ends[side] != nullptr) end_histograms[side] = HistogramsOf(*ends[side], options.points);
  }
  ParallelFor(
      options.allow_mirror ? 4 : 2,
      [&](int job) {
        const int flip = job / 2, side = job % 2;
        if (ends[side] == nullptr) return;
        (side == 0 ? near : far)[flip] =
            DistancesToReference(end_histograms[side], reference, flip == 1);
      },
      options.threads);
  for (int flip = 0; flip < (options.allow_mirror ? 2 : 1); ++flip) {
    for (const std::vector<double>* d : {&near[flip], &far[flip]}) {
      if (!d->empty()) score[flip] += *std::min_element(d->begin(), d->end());
    }
  }
  EndDistances out;
  out.mirrored = options.allow_mirror && score[1] < score[0];
  const int o = out.mirrored ? 1 : 0;
  out.near = std::move(near[o]);
  out.far = std::move(far[o]);
  return out;
}

}  // namespace cmotion::repair

#include "cmotion/pipeline/animate/start.h"

#include <algorithm>
#include <string>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/match/shape_distance.h"

namespace cmotion {

StartChoice ChooseStart(const DescribedContour& photo,
                        const std::vector<DescribedContour>& reference,
                        const AnimateOptions& options, int threads) {
  StartChoice choice;
  choice.start = options.start;
  const int frames = static_cast<int>(reference.size());
  if (choice.start < 0 || options.pose_check) {
    choice.distances.resize(frames - 1);
    ParallelFor(
        frames - 1,
        [&](int t) {
          choice.distances[t] =
              ShapeDistanceFromHistograms(photo.histograms, reference[t].histograms);
        },
        threads);
    choice.nearest =
        static_cast<int>(std::min_element(choice.distances.begin(), choice.distances.end()) -
                         choice.distances.begin());
    if (choice.start < 0) choice.start = choice.nearest;
  }
  if (choice.start + 2 > frames) {
    throw InputError("--start", "frame " + std::to_string(choice.start) +
                                    " leaves fewer than two of the " + std::to_string(frames) +
                                    " reference frames");
  }
  return choice;
}

}  // namespace cmotion

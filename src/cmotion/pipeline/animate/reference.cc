#include "cmotion/pipeline/animate/reference.h"

#include <chrono>
#include <string>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/parallel.h"
#include "cmotion/pipeline/animate/result.h"

namespace cmotion {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

ReferenceImages HeldImages(const std::vector<cv::Mat>& images) {
  return {static_cast<int>(images.size()), [&images](int i) { return images[i]; }};
}

DescribedReference DescribeReference(const CroppedMasks& reference, const ReferenceImages& images,
                                     const AnimateOptions& options, int threads,
                                     AnimateTimings* timings) {
  DescribedReference out;
  ContourOptions co;
  co.points = options.points;
  const int count = reference.size();
  auto t0 = Clock::now();
  out.contours.resize(count);
  ParallelFor(
      count,
      [&](int t) {
        out.contours[t] =
            ExtractContour(reference.Full(t), co, "reference frame " + std::to_string(t));
      },
      threads);
  timings->contours = Since(t0);
  t0 = Clock::now();
  const CorrespondenceOptions correspondence;
  const bool colours = options.reference_colour_weight > 0 && images.count > 0;
  out.described.resize(count);
  ParallelFor(
      count,
      [&](int t) {
        out.described[t] = Describe(out.contours[t], correspondence);
        if (!colours) return;
        const cv::Mat image = images.frame(t);
        CMOTION_CHECK(image.size() == reference.frame_size() &&
                      (image.type() == CV_8UC3 || image.type() == CV_8UC4))
            << "reference images: the masks' size, 8-bit colour";
        out.described[t].appearance = ContourAppearance(out.contours[t], image);
      },
      threads);
  timings->describe = Since(t0);
  return out;
}

DescribedReference FromStart(DescribedReference* all, int start, bool keep_all) {
  DescribedReference out;
  out.first = all->first + start;
  if (keep_all) {
    out.contours.assign(all->contours.begin() + start, all->contours.end());
    out.described.assign(all->described.begin() + start, all->described.end());
    return out;
  }
  all->contours.erase(all->contours.begin(), all->contours.begin() + start);
  all->described.erase(all->described.begin(), all->described.begin() + start);
  out.contours = std::move(all->contours);
  out.described = std::move(all->described);
  all->contours.clear();
  all->described.clear();
  return out;
}

}  // namespace cmotion

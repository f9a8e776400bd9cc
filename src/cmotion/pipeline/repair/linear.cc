#include "cmotion/pipeline/repair/linear.h"

#include <algorithm>
#include <string>

#include "cmotion/contour/contour.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/pipeline/repair/blend.h"
#include "cmotion/pipeline/repair/composite.h"
#include "cmotion/pipeline/repair/hold.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/mesh.h"
#include "cmotion/render/texture.h"

namespace cmotion::repair {
namespace {

// The person of `from` (its contour described as `a`) carried along the
// contours interpolated from its own to its partners on `b`, one RGBA layer
// per gap frame (k = 1..count).
std::vector<cv::Mat> LinearLayers(const ClipFrame& from, const DescribedContour& a,
                                  const DescribedContour& b, int count) {
  const Correspondence c = Correspond(a, b);
  const TriangleMesh mesh = TriangulateContour(a.points);
  std::vector<int> handles(mesh.boundary_handles);
  for (int i = 0; i < mesh.boundary_handles; ++i) handles[i] = i;
  const ArapDeformer arap(mesh, handles);
  std::vector<cv::Mat> layers;
  for (int k = 1; k <= count; ++k) {
    const double w = static_cast<double>(k) / (count + 1);
    const Points2 targets = (1 - w) * a.points + w * c.target_points;
    layers.push_back(RenderTexture(from.image, mesh, arap.Solve(targets), from.image.size()));
  }
  return layers;
}

}  // namespace

std::vector<cv::Mat> LinearGapLayers(const GapContext& context, int points) {
  const int count = context.gap.length();
  ContourOptions co;
  co.points = points;
  const ClipFrame &s = context.before[0], &e = context.after[0];
  const DescribedContour ds =
      Describe(ExtractContour(s.mask, co, "the mask of frame " + std::to_string(s.index)));
  const DescribedContour de =
      Describe(ExtractContour(e.mask, co, "the mask of frame " + std::to_string(e.index)));
  std::vector<cv::Mat> b = LinearLayers(e, de, ds, count);
  std::reverse(b.begin(), b.end());
  return BlendAcrossGap(LinearLayers(s, ds, de, count), b);
}

void FillByLinearOrHold(const GapContext& context, int points, GapResult* result) {
  if (!context.before.empty() && !context.after.empty()) {
    result->method = "linear";
    Composite(LinearGapLayers(context, points), BackgroundFor(context), result);
  } else {
    result->method = "hold";
    FillByHold(context.before.empty() ? context.after[0] : context.before[0], result);
  }
}

}  // namespace cmotion::repair

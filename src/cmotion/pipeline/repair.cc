#include "cmotion/pipeline/repair.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <optional>
#include <regex>
#include <sstream>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/video/tracking.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/core/median.h"
#include "cmotion/core/parallel.h"
#include "cmotion/io/image_io.h"
#include "cmotion/manifold/isomap_lle.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/shape_distance.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/mesh.h"
#include "cmotion/render/texture.h"

namespace cmotion {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Eigen::MatrixXd HistogramsOf(const cv::Mat& mask, int points, const std::string& what) {
  ContourOptions co;
  co.points = points;
  return Describe(ExtractContour(mask, co, what)).histograms;
}

Eigen::MatrixXd HistogramsOf(const ClipFrame& frame, int points) {
  return HistogramsOf(frame.mask, points, "the mask of frame " + std::to_string(frame.index));
}

// D(frame, reference t) for every t (eq. 16), from the frame's histograms.
std::vector<double> DistancesToReference(const Eigen::MatrixXd& h, const RepairReference& reference,
                                         bool mirrored) {
  std::vector<double> d(reference.frames());
  for (int t = 0; t < reference.frames(); ++t) {
    d[t] = ShapeDistanceFromHistograms(h, reference.histograms(t, mirrored));
  }
  return d;
}

// A distance table at fractional reference time `tau` (inside [0, m-1]).
double At(const std::vector<double>& d, double tau) {
  const int k = std::min(static_cast<int>(std::floor(tau)), static_cast<int>(d.size()) - 2);
  const double w = tau - k;
  return (1 - w) * d[k] + w * d[k + 1];
}

// The candidates best first, each at least 3 frames (start plus end) from
// every better one kept, `keep` at most.
std::vector<SpanChoice> Distinct(std::vector<SpanChoice> all, int keep) {
  std::sort(all.begin(), all.end(),
            [](const SpanChoice& a, const SpanChoice& b) { return a.cost < b.cost; });
  std::vector<SpanChoice> kept;
  for (const SpanChoice& c : all) {
    if (static_cast<int>(kept.size()) >= keep) break;
    bool near = false;
    for (const SpanChoice& k : kept) {
      near = near || std::abs(k.start - c.start) + std::abs(k.end - c.end) < 3;
    }
    if (!near) kept.push_back(c);
  }
  return kept;
}

double MaskHeight(const cv::Mat& mask) { return std::max(1, cv::boundingRect(mask > 127).height); }

cv::Point2d Centroid(const cv::Mat& mask) {
  const cv::Moments mo = cv::moments(mask, true);
  if (mo.m00 <= 0) return {0, 0};
  return {mo.m10 / mo.m00, mo.m01 / mo.m00};
}

cv::Mat Alpha(const cv::Mat& layer) {
  cv::Mat a;
  cv::extractChannel(layer, a, 3);
  return a;
}

// An RGBA layer moved by `shift` pixels (bilinear; transparent outside).
cv::Mat Shifted(const cv::Mat& layer, cv::Point2d shift) {
  if (std::abs(shift.x) < 1e-3 && std::abs(shift.y) < 1e-3) return layer;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, shift.x, 0, 1, shift.y);
  cv::Mat out;
  cv::warpAffine(layer, out, m, layer.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(0, 0, 0, 0));
  return out;
}

// Signed distance to the edge of `mask` (> 0 inside), pixels.
cv::Mat SignedDistance(const cv::Mat& mask) {
  cv::Mat inside = mask > 127, outside = mask <= 127, din, dout, out;
  cv::distanceTransform(inside, din, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(outside, dout, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  out = din - dout;
  return out;
}

// Every gap frame the frame `from` repeated.
void FillByHold(const ClipFrame& from, GapResult* result) {
  for (int k = 0; k < result->gap.length(); ++k) {
    result->frames.push_back(from.image.clone());
    result->masks.push_back(from.mask > 127);
  }
}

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

// The whole frames before[0] and after[0] interpolated along dense optical
// flow (DIS) both ways, masks carried alike.
void FillByFlow(const ClipFrame& s, const ClipFrame& e, GapResult* result) {
  cv::Mat gs, ge, fse, fes;
  cv::cvtColor(s.image, gs, cv::COLOR_BGR2GRAY);
  cv::cvtColor(e.image, ge, cv::COLOR_BGR2GRAY);
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
  dis->calc(gs, ge, fse);
  dis->calc(ge, gs, fes);
  const int count = result->gap.length();
  cv::Mat ms, me;
  s.mask.convertTo(ms, CV_32F);
  e.mask.convertTo(me, CV_32F);
  for (int k = 1; k <= count; ++k) {
    const double w = static_cast<double>(k) / (count + 1);
    cv::Mat map_s(s.image.size(), CV_32FC2), map_e(s.image.size(), CV_32FC2);
    for (int y = 0; y < map_s.rows; ++y) {
      const cv::Vec2f* a = fse.ptr<cv::Vec2f>(y);
      const cv::Vec2f* b = fes.ptr<cv::Vec2f>(y);
      cv::Vec2f* pa = map_s.ptr<cv::Vec2f>(y);
      cv::Vec2f* pb = map_e.ptr<cv::Vec2f>(y);
      for (int x = 0; x < map_s.cols; ++x) {
        // The pixel at x at time w came from x - w F_se(x) in M_s and from
        // x - (1 - w) F_es(x) in M_e (the flow taken as locally constant).
        pa[x] = cv::Vec2f(static_cast<float>(x - w * static_cast<double>(a[x][0])),
                          static_cast<float>(y - w * static_cast<double>(a[x][1])));
        pb[x] = cv::Vec2f(static_cast<float>(x - (1 - w) * static_cast<double>(b[x][0])),
                          static_cast<float>(y - (1 - w) * static_cast<double>(b[x][1])));
      }
    }
    cv::Mat is, ie, wms, wme, frame, mask;
    cv::remap(s.image, is, map_s, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::remap(e.image, ie, map_e, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::remap(ms, wms, map_s, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::remap(me, wme, map_e, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::addWeighted(is, 1 - w, ie, w, 0, frame);
    cv::addWeighted(wms, 1 - w, wme, w, 0, mask);
    result->frames.push_back(frame);
    result->masks.push_back(mask > 127);
  }
}

// The layers (one per gap frame) composited over the background.
void Composite(const std::vector<cv::Mat>& layers, const cv::Mat& background, GapResult* result) {
  for (const cv::Mat& layer : layers) {
    result->frames.push_back(CompositeOver(layer, background));
    result->masks.push_back(Alpha(layer) > 127);
  }
}

cv::Mat BackgroundFor(const GapContext& context) {
  if (!context.background.empty()) return context.background;
  const ClipFrame& f = context.before.empty() ? context.after[0] : context.before[0];
  return InpaintBackground(f.image, f.mask);
}

// Both ends' persons carried along the interpolated contours, blended.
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

// Linear between the two ends; a gap with one side held. `method` says which.
void FillByLinearOrHold(const GapContext& context, int points, GapResult* result) {
  if (!context.before.empty() && !context.after.empty()) {
    result->method = "linear";
    Composite(LinearGapLayers(context, points), BackgroundFor(context), result);
  } else {
    result->method = "hold";
    FillByHold(context.before.empty() ? context.after[0] : context.before[0], result);
  }
}

// The person's travel per frame forward in time over a side's context frames
// (nearest first), from their mask centroids; none with one frame.
cv::Point2d TravelPerFrame(const std::vector<ClipFrame>& side) {
  if (side.size() < 2) return {0, 0};
  const ClipFrame &near = side.front(), &far = side.back();
  return (Centroid(near.mask) - Centroid(far.mask)) * (1.0 / (near.index - far.index));
}

// Layers 1..count of `layers` (layer 0: the person as in its frame) moved so
// that their mean travel per frame is `travel` (a one-sided gap has no far
// frame to carry the synthesis onto: the travel of the frames before it,
// where the reference's own, scaled, would drift).
std::vector<cv::Mat> WithTravel(const std::vector<cv::Mat>& layers, cv::Point2d travel, int count) {
  const cv::Point2d c0 = Centroid(Alpha(layers[0]) > 127);
  const cv::Point2d synth = (Centroid(Alpha(layers[count]) > 127) - c0) * (1.0 / count);
  std::vector<cv::Mat> out;
  for (int k = 1; k <= count; ++k) out.push_back(Shifted(layers[k], (travel - synth) * k));
  return out;
}

// The person of `from` moved by the reference frames `first`..`last` (in
// that order; last < first plays it backwards) at `times` after `first`.
std::vector<cv::Mat> SynthesizedLayers(const ClipFrame& from, const RepairReference& reference,
                                       bool mirrored, int first, int last,
                                       const std::vector<double>& times,
                                       const RepairOptions& options) {
  std::vector<cv::Mat> masks, images;
  const int step = last >= first ? 1 : -1;
  auto oriented = [mirrored](const cv::Mat& m) {
    if (!mirrored) return m;
    cv::Mat flipped;
    cv::flip(m, flipped, 1);
    return flipped;
  };
  for (int t = first;; t += step) {
    masks.push_back(oriented(reference.masks()[t]));
    if (!reference.images().empty()) images.push_back(oriented(reference.images()[t]));
    if (t == last) break;
  }
  AnimateOptions a = options.animate;
  a.points = options.points;
  a.start = 0;
  a.times = times;
  a.background = BackgroundMode::kTransparent;
  a.loop = false;  // the span's times are chosen by the search
  a.pose_check = false;
  return Animate(from.image, from.mask, masks, images, a).frames;
}

// M_s's and M_e's eq. 16 distances to every reference frame (empty for a
// missing end), in the orientation of the reference (as it is or mirrored,
// a walker going the other way) that the ends are nearer to, each at its
// best.
struct EndDistances {
  bool mirrored = false;
  std::vector<double> near, far;  // M_s's, M_e's
};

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

void FillByPaper(const GapContext& context, const RepairReference& reference,
                 const RepairOptions& options, GapResult* result) {
  auto t0 = Clock::now();
  std::vector<std::vector<double>> before, after;
  std::vector<int> before_index, after_index;
  const int sides = options.context + 1;
  EndDistances ends = DistancesOfEnds(context, reference, options);
  const bool mirrored = ends.mirrored;
  result->mirrored = mirrored;
  const int nb = std::min<int>(sides, context.before.size());
  const int na = std::min<int>(sides, context.after.size());
  before.resize(nb);
  after.resize(na);
  for (int k = 0; k < nb; ++k) before_index.push_back(context.before[k].index);
  for (int k = 0; k < na; ++k) after_index.push_back(context.after[k].index);
  if (nb > 0) before[0] = std::move(ends.near);
  if (na > 0) after[0] = std::move(ends.far);
  // The context frames' distances, one row a job.
  const int more_before = std::max(0, nb - 1), more_after = std::max(0, na - 1);
  ParallelFor(
      more_before + more_after,
      [&](int job) {
        const bool is_before = job < more_before;
        const int k = 1 + (is_before ? job : job - more_before);
        const ClipFrame& frame = is_before ? context.before[k] : context.after[k];
        (is_before ? before : after)[k] =
            DistancesToReference(HistogramsOf(frame, options.points), reference, mirrored);
      },
      options.threads);
  SpanHeights heights;
  heights.weight = options.height_weight;
  heights.reference = reference.heights();
  for (std::size_t k = 0; k < before.size(); ++k) {
    heights.before.push_back(MaskHeight(context.before[k].mask));
  }
  for (std::size_t k = 0; k < after.size(); ++k) {
    heights.after.push_back(MaskHeight(context.after[k].mask));
  }
  result->spans = FindSpans(before, before_index, after, after_index, context.gap, options.min_rate,
                            options.max_rate, 4, &heights, options.rate_weight);
  result->search_seconds = Since(t0);
  const bool two_sided = !context.before.empty() && !context.after.empty();
  auto fall_back = [&](const std::string& why) {
    result->note = why;
    FillByLinearOrHold(context, options.points, result);
  };
  if (result->spans.empty()) {
    fall_back("no reference span fits the gap at rates " + std::to_string(options.min_rate) + "-" +
              std::to_string(options.max_rate));
    return;
  }
  const SpanChoice& span = result->spans[0];
  if (span.cost > options.max_cost) {
    fall_back("the best reference span costs " + std::to_string(span.cost) + " > " +
              std::to_string(options.max_cost));
    return;
  }
  if (two_sided && span.cost >= options.linear_mix_to) {
    // Mixed with linear at full weight: linear's alone.
    fall_back("the best reference span costs " + std::to_string(span.cost) +
              ", past the linear mix's " + std::to_string(options.linear_mix_to));
    result->linear_mix = 1;
    return;
  }
  t0 = Clock::now();
  result->method = "paper";
  const int count = context.gap.length();
  // Forward from M_s: the span from its start at `rate` reference frames a
  // clip frame, to M_e's own time (one past the gap) when there is one.
  std::vector<double> times;
  for (int k = 0; k <= count + (two_sided ? 1 : 0); ++k) times.push_back(k * span.rate);
  std::vector<cv::Mat> forward, backward;
  if (!context.before.empty()) {
    std::vector<cv::Mat> f = SynthesizedLayers(context.before[0], reference, mirrored, span.start,
                                               span.end, times, options);
    if (two_sided) {
      // Carry the end of the synthesis onto M_e: the offset between where
      // it puts the person at M_e's time and where M_e has them, spread
      // along the gap.
      const cv::Point2d off = Centroid(context.after[0].mask) - Centroid(Alpha(f[count + 1]) > 127);
      for (int k = 1; k <= count; ++k) forward.push_back(Shifted(f[k], off * (k / (count + 1.0))));
    } else {
      forward = WithTravel(f, TravelPerFrame(context.before), count);
    }
  }
  if (!context.after.empty() && (options.blend || context.before.empty())) {
    std::vector<cv::Mat> b = SynthesizedLayers(context.after[0], reference, mirrored, span.end,
                                               span.start, times, options);
    // b[j]: j clip frames before M_e, i.e. gap frame count - j.
    if (!two_sided) {
      // Backwards in time, the travel runs the other way.
      b = WithTravel(b, -TravelPerFrame(context.after), count);
      b.insert(b.begin(), cv::Mat());  // b[j] again at j = 1..count
    }
    for (int k = 1; k <= count; ++k) {
      const int j = count + 1 - k;
      cv::Point2d off(0, 0);
      if (two_sided) {
        off = (Centroid(context.before[0].mask) - Centroid(Alpha(b[count + 1]) > 127)) *
              (j / (count + 1.0));
      }
      backward.push_back(Shifted(b[j], off));
    }
  }
  std::vector<cv::Mat> layers;
  if (!forward.empty() && !backward.empty())
    layers = BlendAcrossGap(forward, backward);
  else
    layers = forward.empty() ? backward : forward;
  const double mix = std::clamp((span.cost - options.linear_mix_from) /
                                    std::max(1e-9, options.linear_mix_to - options.linear_mix_from),
                                0.0, 1.0);
  if (two_sided && mix > 0) {
    const std::vector<cv::Mat> linear = LinearGapLayers(context, options.points);
    for (int k = 0; k < count; ++k) layers[k] = BlendLayers(layers[k], linear[k], mix);
    result->linear_mix = mix;
  }
  Composite(layers, BackgroundFor(context), result);
  result->synthesis_seconds = Since(t0);
}

// The person of `from` driven by the reference frames `indices` in that
// order (the first: the pose `from` is taken to be in), one RGBA layer per
// later index, each moved so that its centroid runs evenly from M_s's to
// M_e's: templates picked from anywhere in the reference have no root
// travel of their own to follow.
std::vector<cv::Mat> TemplateLayers(const GapContext& context, const RepairReference& reference,
                                    bool mirrored, const std::vector<int>& indices,
                                    const RepairOptions& options) {
  std::vector<cv::Mat> masks, images;
  for (int t : indices) {
    cv::Mat m = reference.masks()[t], im;
    if (!reference.images().empty()) im = reference.images()[t];
    if (mirrored) {
      cv::flip(m, m, 1);
      if (!im.empty()) cv::flip(im, im, 1);
    }
    masks.push_back(m);
    if (!im.empty()) images.push_back(im);
  }
  AnimateOptions a = options.animate;
  a.points = options.points;
  a.start = 0;
  a.times.clear();
  a.background = BackgroundMode::kTransparent;
  a.loop = false;
  a.pose_check = false;
  const ClipFrame& s = context.before[0];
  const std::vector<cv::Mat> frames = Animate(s.image, s.mask, masks, images, a).frames;
  const cv::Point2d cs = Centroid(s.mask), ce = Centroid(context.after[0].mask);
  const int count = static_cast<int>(indices.size()) - 1;
  std::vector<cv::Mat> layers;
  for (int k = 1; k <= count; ++k) {
    const cv::Point2d want = cs + (ce - cs) * (k / (count + 1.0));
    layers.push_back(Shifted(frames[k], want - Centroid(Alpha(frames[k]) > 127)));
  }
  return layers;
}

// After Xu et al. 2008 (motion cycle reconstruction): the reference's
// frames as templates, rearranged into the sequence from the one nearest
// M_s to the one nearest M_e, one template a gap frame, whose consecutive
// shape distances (eq. 16) sum least; a template is not repeated within
// two steps (the sequence would stand still). By dynamic programming over
// (previous, current) pairs; a reference of more than 80 frames is
// subsampled evenly to 80 templates.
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

// After Ding et al. 2007: the reference's silhouettes and M_s's and M_e's,
// each cropped to its box and scaled to 24 x 48, embedded together by LLE
// (2 dimensions, 8 neighbours); each gap frame's point interpolated
// linearly between M_s's and M_e's, and the reference frame nearest it in
// the embedding taken for its posture.
std::vector<int> DingSequence(const GapContext& context, const RepairReference& reference,
                              bool mirrored, int count) {
  const int m = reference.frames();
  const cv::Size cell(24, 48);
  Eigen::MatrixXd x(cell.area(), m + 2);
  auto column = [&](const cv::Mat& mask, bool flip, int col) {
    cv::Mat mk = mask > 127;
    if (flip) cv::flip(mk, mk, 1);
    const cv::Rect box = cv::boundingRect(mk);
    cv::Mat small;
    cv::resize(mk(box), small, cell, 0, 0, cv::INTER_AREA);
    for (int y = 0; y < cell.height; ++y) {
      for (int xx = 0; xx < cell.width; ++xx) {
        x(y * cell.width + xx, col) = small.at<uchar>(y, xx) / 255.0;
      }
    }
  };
  for (int t = 0; t < m; ++t) column(reference.masks()[t], mirrored, t);
  column(context.before[0].mask, false, m);
  column(context.after[0].mask, false, m + 1);
  const Neighbourhoods nb = NearestNeighbours(x, std::min(8, m));
  const Eigen::MatrixXd y = LleEmbedding(x, nb, 2);
  auto nearest = [&](const Eigen::Vector2d& p) {
    int best = 0;
    for (int t = 1; t < m; ++t) {
      if ((y.col(t) - p).squaredNorm() < (y.col(best) - p).squaredNorm()) best = t;
    }
    return best;
  };
  const Eigen::Vector2d ys = y.col(m), ye = y.col(m + 1);
  std::vector<int> seq = {nearest(ys)};
  for (int k = 1; k <= count; ++k) seq.push_back(nearest(ys + (ye - ys) * (k / (count + 1.0))));
  return seq;
}

void FillByTemplates(const GapContext& context, const RepairReference& reference,
                     const RepairOptions& options, GapResult* result) {
  if (context.before.empty() || context.after.empty()) {
    result->note = result->method + " needs good frames on both sides of the gap";
    FillByLinearOrHold(context, options.points, result);
    return;
  }
  auto t0 = Clock::now();
  const EndDistances ends = DistancesOfEnds(context, reference, options);
  result->mirrored = ends.mirrored;
  const int count = context.gap.length();
  const std::vector<int> seq =
      options.method == RepairMethod::kXu2008
          ? XuSequence(reference, ends.mirrored, ends.near, ends.far, count, options.threads)
          : DingSequence(context, reference, ends.mirrored, count);
  result->templates = seq;
  result->search_seconds = Since(t0);
  t0 = Clock::now();
  Composite(TemplateLayers(context, reference, ends.mirrored, seq, options), BackgroundFor(context),
            result);
  result->synthesis_seconds = Since(t0);
}

}  // namespace

std::vector<std::string> RepairMethodNames() {
  return {"paper", "hold", "linear", "flow", "xu2008", "ding2007"};
}

RepairMethod RepairMethodByName(const std::string& name) {
  if (name == "paper") return RepairMethod::kPaper;
  if (name == "hold") return RepairMethod::kHold;
  if (name == "linear") return RepairMethod::kLinear;
  if (name == "flow") return RepairMethod::kFlow;
  if (name == "xu2008") return RepairMethod::kXu2008;
  if (name == "ding2007") return RepairMethod::kDing2007;
  throw InputError("--method", "expected paper, hold, linear or flow, got '" + name + "'");
}

bool NeedsReference(RepairMethod method) {
  return method == RepairMethod::kPaper || method == RepairMethod::kXu2008 ||
         method == RepairMethod::kDing2007;
}

std::string RepairMethodName(RepairMethod method) {
  switch (method) {
    case RepairMethod::kPaper:
      return "paper";
    case RepairMethod::kHold:
      return "hold";
    case RepairMethod::kLinear:
      return "linear";
    case RepairMethod::kFlow:
      return "flow";
    case RepairMethod::kXu2008:
      return "xu2008";
    case RepairMethod::kDing2007:
      return "ding2007";
  }
  return "?";
}

std::vector<FrameSpan> ParseFrameRanges(const std::string& flag, const std::string& text,
                                        int frames) {
  static const std::regex kRange(R"(\s*(\d{1,9})\s*(?:-\s*(\d{1,9}))?\s*)");
  if (text.empty()) throw InputError(flag, "is empty");
  std::vector<FrameSpan> spans;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string part = text.substr(at, comma - at);
    std::smatch m;
    if (!std::regex_match(part, m, kRange)) {
      throw InputError(
          flag, "expected A-B[,C-D...] (inclusive, 0-based frame numbers), got '" + part + "'");
    }
    FrameSpan s;
    s.first = std::stoi(m[1]);
    s.last = m[2].matched ? std::stoi(m[2]) : s.first;
    if (s.last < s.first) throw InputError(flag, "range " + part + " is reversed");
    if (s.last >= frames) {
      throw InputError(flag, "range " + part + " lies outside the clip's frames 0-" +
                                 std::to_string(frames - 1));
    }
    spans.push_back(s);
    at = comma + 1;
  }
  std::sort(spans.begin(), spans.end(),
            [](const FrameSpan& a, const FrameSpan& b) { return a.first < b.first; });
  std::vector<FrameSpan> joined;
  for (const FrameSpan& s : spans) {
    if (!joined.empty() && s.first <= joined.back().last) {
      throw InputError(flag, "ranges " + std::to_string(joined.back().first) + "-" +
                                 std::to_string(joined.back().last) + " and " +
                                 std::to_string(s.first) + "-" + std::to_string(s.last) +
                                 " overlap");
    }
    if (!joined.empty() && s.first == joined.back().last + 1)
      joined.back().last = s.last;
    else
      joined.push_back(s);
  }
  return joined;
}

std::vector<FrameSpan> ParseMissing(const std::string& text, int frames) {
  std::vector<FrameSpan> joined = ParseFrameRanges("--missing", text, frames);
  if (joined.size() == 1 && joined[0].first == 0 && joined[0].last == frames - 1) {
    throw InputError("--missing",
                     "covers every frame of the clip: no good frame is left to repair from");
  }
  return joined;
}

RepairReference::RepairReference(std::vector<cv::Mat> masks, std::vector<cv::Mat> images,
                                 int points, int threads)
    : masks_(std::move(masks)),
      images_(std::move(images)),
      cache_(std::make_shared<TemplateCache>()) {
  if (masks_.size() < 2) throw InputError("--reference", "needs at least two frames");
  CMOTION_CHECK(images_.empty() || images_.size() == masks_.size());
  const int m = static_cast<int>(masks_.size());
  histograms_.resize(m);
  mirrored_histograms_.resize(m);
  heights_.resize(m);
  ParallelFor(
      m,
      [&](int t) {
        const std::string what = "reference frame " + std::to_string(t);
        histograms_[t] = HistogramsOf(masks_[t], points, what);
        cv::Mat flipped;
        cv::flip(masks_[t], flipped, 1);
        mirrored_histograms_[t] = HistogramsOf(flipped, points, what);
        heights_[t] = MaskHeight(masks_[t]);
      },
      threads);
}

struct RepairReference::TemplateCache {
  std::once_flag once[2];
  Templates templates[2];
};

const RepairReference::Templates& RepairReference::templates(bool mirrored, int threads) const {
  const int o = mirrored ? 1 : 0;
  std::call_once(cache_->once[o], [&] {
    Templates& t = cache_->templates[o];
    const int m = std::min(frames(), 80);
    for (int i = 0; i < m; ++i) {
      t.frames.push_back(static_cast<int>(static_cast<long>(i) * frames() / m));
    }
    t.distances.assign(m, std::vector<double>(m, 0));
    ParallelFor(
        m,
        [&](int i) {
          for (int j = 0; j < m; ++j) {
            if (j != i) {
              t.distances[i][j] = ShapeDistanceFromHistograms(histograms(t.frames[i], mirrored),
                                                              histograms(t.frames[j], mirrored));
            }
          }
        },
        threads);
  });
  return cache_->templates[o];
}

void RepairOptions::Check() const {
  CMOTION_CHECK(points >= 8 && points <= 5000) << "RepairOptions.points";
  CMOTION_CHECK(context >= 0 && context <= 100) << "RepairOptions.context";
  CMOTION_CHECK(min_rate > 0 && max_rate >= min_rate) << "RepairOptions rates";
  CMOTION_CHECK(max_cost > 0) << "RepairOptions.max_cost";
  CMOTION_CHECK(own_motion_from >= 0 && own_min_frames >= 2) << "RepairOptions own motion";
}

std::vector<SpanChoice> FindSpans(const std::vector<std::vector<double>>& before,
                                  const std::vector<int>& before_index,
                                  const std::vector<std::vector<double>>& after,
                                  const std::vector<int>& after_index, const FrameSpan& gap,
                                  double min_rate, double max_rate, int keep,
                                  const SpanHeights* heights, double rate_weight) {
  CMOTION_CHECK(!before.empty() || !after.empty());
  CMOTION_CHECK(before.size() == before_index.size() && after.size() == after_index.size());
  const int m = static_cast<int>(before.empty() ? after[0].size() : before[0].size());
  CMOTION_CHECK_GE(m, 2);
  const int count = gap.length();
  // Adds the distance of each context frame to the reference at its own
  // time along the span: `tau0` at the frame nearest the gap, `direction`
  // the way away from the gap. A frame whose time falls outside the
  // reference costs the median of its distances (what a span cannot show
  // is not taken for a match: else a span near an end of the reference,
  // its context outside, would cost only its boundary frames).
  std::vector<double> before_median, after_median;
  for (const auto& row : before) before_median.push_back(Median(row));
  for (const auto& row : after) after_median.push_back(Median(row));
  auto side_cost = [m](const std::vector<std::vector<double>>& d, const std::vector<double>& median,
                       const std::vector<int>& index, double tau0, double rate, int direction,
                       double* sum, int* n) {
    for (std::size_t k = 0; k < d.size(); ++k) {
      const double tau = tau0 + direction * std::abs(index[k] - index[0]) * rate;
      *sum += tau < 0 || tau > m - 1 ? median[k] : At(d[k], tau);
      ++*n;
    }
  };
  if (heights != nullptr) {
    CMOTION_CHECK(heights->before.size() == before.size() &&
                  heights->after.size() == after.size() &&
                  static_cast<int>(heights->reference.size()) == m);
  }
  // The height term: each context frame's height relative to that of the
  // one nearest the gap (`h0` at reference time `tau0`) against the
  // reference's at its own time.
  auto height_cost = [&](const std::vector<double>& h, const std::vector<int>& index,
                         double tau_near, double rate, int direction, double h0, double tau0,
                         double* sum, int* n) {
    const double r0 = std::log(At(heights->reference, tau0));
    for (std::size_t k = 0; k < h.size(); ++k) {
      const double tau = tau_near + direction * std::abs(index[k] - index[0]) * rate;
      if (tau < 0 || tau > m - 1 || (tau == tau0 && h[k] == h0)) continue;
      *sum += std::abs(std::log(h[k] / h0) - (std::log(At(heights->reference, tau)) - r0));
      ++*n;
    }
  };
  std::vector<SpanChoice> all;
  if (!before.empty() && !after.empty()) {
    const int s = before_index[0], e = after_index[0];
    for (int ts = 0; ts < m; ++ts) {
      for (int te = ts + 1; te < m; ++te) {
        const double rate = static_cast<double>(te - ts) / (e - s);
        if (rate < min_rate || rate > max_rate) continue;
        double sum = 0;
        int n = 0;
        side_cost(before, before_median, before_index, ts, rate, -1, &sum, &n);
        side_cost(after, after_median, after_index, te, rate, +1, &sum, &n);
        double cost = sum / n + rate_weight * std::abs(std::log2(rate));
        if (heights != nullptr && heights->weight > 0) {
          double hs = 0;
          int hn = 0;
          const double h0 = heights->before[0];
          height_cost(heights->before, before_index, ts, rate, -1, h0, ts, &hs, &hn);
          height_cost(heights->after, after_index, te, rate, +1, h0, ts, &hs, &hn);
          if (hn > 0) cost += heights->weight * hs / hn;
        }
        all.push_back({ts, te, rate, cost});
      }
    }
    return Distinct(std::move(all), keep);
  }
  // One side: the rate from the context's fit, on a geometric grid; with no
  // context, or a tie, the one nearest 1 (a tiny cost per octave from it).
  std::vector<double> rates = {1.0};
  for (int k = 0; k <= 24; ++k) rates.push_back(min_rate * std::pow(max_rate / min_rate, k / 24.0));
  const bool forward = !before.empty();
  for (int t = 0; t < m; ++t) {
    for (double rate : rates) {
      if (rate < min_rate || rate > max_rate) continue;
      const double reach = count * rate;  // the gap's far frame from the near one
      if (forward ? t + reach > m - 1 : t - reach < 0) continue;
      double sum = 0;
      int n = 0;
      if (forward)
        side_cost(before, before_median, before_index, t, rate, -1, &sum, &n);
      else
        side_cost(after, after_median, after_index, t, rate, +1, &sum, &n);
      double cost = sum / n + (rate_weight + 1e-6) * std::abs(std::log2(rate));
      if (heights != nullptr && heights->weight > 0) {
        double hs = 0;
        int hn = 0;
        if (forward)
          height_cost(heights->before, before_index, t, rate, -1, heights->before[0], t, &hs, &hn);
        else
          height_cost(heights->after, after_index, t, rate, +1, heights->after[0], t, &hs, &hn);
        if (hn > 0) cost += heights->weight * hs / hn;
      }
      if (forward)
        all.push_back({t, std::min(m - 1, static_cast<int>(std::ceil(t + reach))), rate, cost});
      else
        all.push_back({std::max(0, static_cast<int>(std::floor(t - reach))), t, rate, cost});
    }
  }
  return Distinct(std::move(all), keep);
}

cv::Mat BlendLayers(const cv::Mat& f, const cv::Mat& b, double w) {
  CMOTION_CHECK(f.type() == CV_8UC4 && b.type() == CV_8UC4 && f.size() == b.size());
  // Both moved to their weighted mean centroid first, so that a shape
  // blended with a displaced copy of itself stays whole (the mean of two
  // signed distances apart by more than a shape's width is empty).
  const cv::Point2d cf = Centroid(Alpha(f) > 127), cb = Centroid(Alpha(b) > 127);
  const cv::Point2d c = (1 - w) * cf + w * cb;
  const cv::Mat fs = Shifted(f, c - cf), bs = Shifted(b, c - cb);
  const cv::Mat af = Alpha(fs), ab = Alpha(bs);
  const cv::Mat sdf = (1 - w) * SignedDistance(af) + w * SignedDistance(ab);
  const cv::Mat inside = sdf > 0;
  cv::Mat layer(f.size(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::Mat uncovered = cv::Mat::zeros(f.size(), CV_8UC1);
  for (int y = 0; y < f.rows; ++y) {
    const cv::Vec4b* pf = fs.ptr<cv::Vec4b>(y);
    const cv::Vec4b* pb = bs.ptr<cv::Vec4b>(y);
    const uchar* in = inside.ptr<uchar>(y);
    cv::Vec4b* po = layer.ptr<cv::Vec4b>(y);
    uchar* un = uncovered.ptr<uchar>(y);
    for (int x = 0; x < f.cols; ++x) {
      if (!in[x]) continue;
      po[x][3] = 255;
      // The colours of the rendering that weighs more wherever it covers,
      // the other's elsewhere: a cross-fade of two renderings whose limbs
      // lie apart shows both limbs, half transparent.
      const bool f_first = w < 0.5;
      const cv::Vec4b& first = f_first ? pf[x] : pb[x];
      const cv::Vec4b& second = f_first ? pb[x] : pf[x];
      const cv::Vec4b* from = first[3] >= 128 ? &first : second[3] >= 128 ? &second : nullptr;
      if (from == nullptr && std::max(first[3], second[3]) > 0)
        from = first[3] >= second[3] ? &first : &second;
      if (from == nullptr) {
        un[x] = 255;
        continue;
      }
      for (int ch = 0; ch < 3; ++ch) po[x][ch] = (*from)[ch];
    }
  }
  // Inside the blended shape but in neither rendering: from around.
  if (cv::countNonZero(uncovered) > 0) {
    cv::Mat bgr, filled;
    cv::cvtColor(layer, bgr, cv::COLOR_BGRA2BGR);
    cv::inpaint(bgr, uncovered, filled, 3, cv::INPAINT_TELEA);
    const cv::Mat alpha = Alpha(layer);
    cv::cvtColor(filled, layer, cv::COLOR_BGR2BGRA);
    cv::insertChannel(alpha, layer, 3);
  }
  return layer;
}

std::vector<cv::Mat> BlendAcrossGap(const std::vector<cv::Mat>& forward,
                                    const std::vector<cv::Mat>& backward) {
  CMOTION_CHECK_EQ(forward.size(), backward.size());
  const int count = static_cast<int>(forward.size());
  std::vector<cv::Mat> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(BlendLayers(forward[k], backward[k], (k + 1.0) / (count + 1)));
  }
  return out;
}

namespace {
// `reference` may be null only for a method that needs none.
GapResult RepairGapFrom(const GapContext& context, const RepairReference* reference,
                        const RepairOptions& options) {
  options.Check();
  CMOTION_CHECK(reference != nullptr || !NeedsReference(options.method))
      << "method " << RepairMethodName(options.method) << " needs a reference";
  GapResult result;
  result.gap = context.gap;
  if (context.before.empty() && context.after.empty()) {
    throw InputError("--missing", "gap " + std::to_string(context.gap.first) + "-" +
                                      std::to_string(context.gap.last) +
                                      " has no good frame on either side");
  }
  for (const auto* side : {&context.before, &context.after}) {
    for (const ClipFrame& f : *side) {
      CMOTION_CHECK(f.image.type() == CV_8UC3 && f.mask.type() == CV_8UC1 &&
                    f.mask.size() == f.image.size());
    }
  }
  if (!context.before.empty()) result.before = context.before[0].index;
  if (!context.after.empty()) result.after = context.after[0].index;
  const bool two_sided = result.before >= 0 && result.after >= 0;
  result.method = RepairMethodName(options.method);
  const auto t0 = Clock::now();
  switch (options.method) {
    case RepairMethod::kPaper:
      FillByPaper(context, *reference, options, &result);
      return result;
    case RepairMethod::kHold:
      FillByHold(context.before.empty() ? context.after[0] : context.before[0], &result);
      break;
    case RepairMethod::kXu2008:
    case RepairMethod::kDing2007:
      FillByTemplates(context, *reference, options, &result);
      return result;
    case RepairMethod::kLinear:
    case RepairMethod::kFlow:
      if (two_sided && options.method == RepairMethod::kFlow) {
        FillByFlow(context.before[0], context.after[0], &result);
      } else {
        FillByLinearOrHold(context, options.points, &result);
        if (!two_sided) result.note = "a gap at the clip's end has one side: held";
      }
      break;
  }
  result.synthesis_seconds = Since(t0);
  return result;
}
}  // namespace

GapResult RepairGap(const GapContext& context, const RepairReference& reference,
                    const RepairOptions& options) {
  return RepairGapFrom(context, &reference, options);
}

GapResult RepairGap(const GapContext& context, const RepairOptions& options) {
  return RepairGapFrom(context, nullptr, options);
}

namespace {
double BestCost(const GapResult& r) {
  return r.spans.empty() ? std::numeric_limits<double>::infinity() : r.spans[0].cost;
}
std::string Fixed(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v;
  return s.str();
}
}  // namespace

bool WantsOwnMotion(const GapResult* with_reference, const RepairOptions& options) {
  if (with_reference == nullptr) return NeedsReference(options.method);
  if (options.method != RepairMethod::kPaper) return false;
  return with_reference == nullptr || BestCost(*with_reference) > options.own_motion_from;
}

GapResult RepairGapWithOwnMotion(const GapContext& context, const OwnMotion& own,
                                 const GapResult* with_reference, const RepairOptions& options) {
  options.Check();
  std::optional<GapResult> best;
  for (const auto* run : {&own.before, &own.after}) {
    if (static_cast<int>(run->size()) < options.own_min_frames) continue;
    // The reference plays forward in time, in the order of the indices.
    std::vector<const ClipFrame*> ordered;
    for (const ClipFrame& f : *run) ordered.push_back(&f);
    std::sort(ordered.begin(), ordered.end(),
              [](const ClipFrame* a, const ClipFrame* b) { return a->index < b->index; });
    std::vector<cv::Mat> masks, images;
    for (const ClipFrame* f : ordered) masks.push_back(f->mask), images.push_back(f->image);
    GapResult r = RepairGap(
        context, RepairReference(masks, images, options.points, options.threads), options);
    r.reference_frames = {ordered.front()->index, ordered.back()->index};
    if (!best || BestCost(r) < BestCost(*best)) best = std::move(r);
  }
  if (with_reference != nullptr) {
    if (best && BestCost(*best) < BestCost(*with_reference)) {
      const std::string why =
          "the person's own frames " + std::to_string(best->reference_frames.first) + "-" +
          std::to_string(best->reference_frames.second) + " as the reference: best span cost " +
          Fixed(BestCost(*best)) + " against the reference's " + Fixed(BestCost(*with_reference));
      best->note = best->note.empty() ? why : why + "; " + best->note;
      return std::move(*best);
    }
    return *with_reference;
  }
  if (!best) {
    throw InputError("--reference", "self: gap " + std::to_string(context.gap.first) + "-" +
                                        std::to_string(context.gap.last) + " has fewer than " +
                                        std::to_string(options.own_min_frames) +
                                        " good frames in a row on either side");
  }
  return std::move(*best);
}

}  // namespace cmotion

#include "cmotion/pipeline/animate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <future>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/io/image_io.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/shape_distance.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/pipeline/carve.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/fill.h"
#include "cmotion/render/mesh.h"
#include "cmotion/render/texture.h"

namespace cmotion {
namespace {

using Clock = std::chrono::steady_clock;

// `image` blurred by a Gaussian of `sigma` (at most 2), inside `box`
// alone: the same pixels as blurring the whole image, from a part grown by
// the kernel's reach (a filter on a part of an image treats its edge as the
// image's edge).
cv::Mat BlurInside(const cv::Mat& image, const cv::Rect& box, double sigma) {
  CMOTION_CHECK(sigma > 0 && sigma <= 2);
  constexpr int kReach = 8;
  const cv::Rect grown =
      cv::Rect(box.x - kReach, box.y - kReach, box.width + 2 * kReach, box.height + 2 * kReach) &
      cv::Rect(0, 0, image.cols, image.rows);
  cv::Mat blurred;
  cv::GaussianBlur(image(grown).clone(), blurred, cv::Size(0, 0), sigma);
  return blurred(box - grown.tl()).clone();
}

// The render `person` (BGRA, straight alpha; the same alpha also in
// `alpha`) made whole in `holes` (255, inside `box`): covered there and a
// pixel around, the colours inpainted from the person's own around them.
// Both alphas stay the same.
void FillHoles(const cv::Mat& holes, const cv::Rect& box, cv::Mat* person, cv::Mat* alpha) {
  cv::Mat grown;
  cv::dilate(holes(box), grown, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  cv::Mat colours, filled;
  cv::cvtColor((*person)(box), colours, cv::COLOR_BGRA2BGR);
  cv::inpaint(colours, grown, filled, 3, cv::INPAINT_TELEA);
  cv::Mat inside = (*person)(box);
  cv::cvtColor(filled, colours, cv::COLOR_BGR2BGRA);
  colours.copyTo(inside, grown);  // opaque there: BGR2BGRA's alpha is 255
  (*alpha)(box).setTo(255, grown);
}

// The calling thread's processor time: the frames' parts are timed by it,
// so that threads sharing a core do not count each other's work.
double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The mesh's edges, drawn anti-aliased on `frame` (CV_8UC4) with the
// contour edges (the handles) in their own colour (Figs. 8 and 10).
void DrawMesh(const TriangleMesh& mesh, const Points2& vertices, cv::Mat* frame) {
  constexpr int kShift = 4;  // sub-pixel line ends
  auto at = [&](int v) {
    return cv::Point(static_cast<int>(std::lround(vertices(0, v) * (1 << kShift))),
                     static_cast<int>(std::lround(vertices(1, v) * (1 << kShift))));
  };
  for (Eigen::Index f = 0; f < mesh.triangles.cols(); ++f) {
    for (int e = 0; e < 3; ++e) {
      const int a = mesh.triangles(e, f), b = mesh.triangles((e + 1) % 3, f);
      if (a > b) continue;  // interior edges are shared: draw once
      cv::line(*frame, at(a), at(b), cv::Scalar(255, 255, 255, 255), 1, cv::LINE_AA, kShift);
    }
  }
  const int n = mesh.boundary_handles;
  for (int i = 0; i < n; ++i) {
    cv::line(*frame, at(i), at((i + 1) % n), cv::Scalar(0, 0, 255, 255), 1, cv::LINE_AA, kShift);
  }
}

}  // namespace

void AnimateOptions::Check() const {
  CMOTION_CHECK(points >= 8 && points <= 5000) << "AnimateOptions.points";
  CMOTION_CHECK_GE(start, -1) << "AnimateOptions.start";
  CMOTION_CHECK(supersample >= 1 && supersample <= 8) << "AnimateOptions.supersample";
  CMOTION_CHECK_GE(reference_colour_weight, 0) << "AnimateOptions.reference_colour_weight";
  CMOTION_CHECK_GE(carve_margin, 0) << "AnimateOptions.carve_margin";
  CMOTION_CHECK(carve_width_gain >= 0 && carve_width_gain <= 10)
      << "AnimateOptions.carve_width_gain";
  perspective_options.Check();
  CMOTION_CHECK(times.empty() || times[0] == 0) << "AnimateOptions.times starts at 0";
  CMOTION_CHECK(speed > 0 && speed <= 100) << "AnimateOptions.speed";
  CMOTION_CHECK(travel >= 0 && travel <= 10) << "AnimateOptions.travel";
  CMOTION_CHECK(frames >= 0) << "AnimateOptions.frames";
  for (double t : times) CMOTION_CHECK(std::isfinite(t)) << "AnimateOptions.times";
}

std::vector<Points2> ResampleTrajectories(const std::vector<Points2>& trajectories,
                                          const std::vector<double>& times, bool on_manifold) {
  CMOTION_CHECK_GE(trajectories.size(), 2u);
  std::vector<Points2> out;
  out.reserve(times.size());
  if (on_manifold) {
    const ContourManifold manifold(trajectories, {});
    for (double t : times) out.push_back(manifold.PostureAt(t));
    return out;
  }
  const int last = static_cast<int>(trajectories.size()) - 1;
  for (double t : times) {
    const int k = std::clamp(static_cast<int>(std::floor(t)), 0, last - 1);
    const double w = t - k;  // outside [0, 1] past either end
    out.push_back((1 - w) * trajectories[k] + w * trajectories[k + 1]);
  }
  return out;
}

MotionCycle FindCycle(const std::vector<Points2>& trajectories) {
  MotionCycle cycle;
  const int m = static_cast<int>(trajectories.size());
  if (m < 3) return cycle;
  std::vector<Points2> centred(m);
  std::vector<Eigen::Vector2d> mean(m);
  for (int t = 0; t < m; ++t) {
    mean[t] = trajectories[t].rowwise().mean();
    centred[t] = trajectories[t].colwise() - mean[t];
  }
  Points2 average = Points2::Zero(2, centred[0].cols());
  for (const Points2& c : centred) average += c / m;
  double spread = 0;
  for (const Points2& c : centred) spread += (c - average).squaredNorm() / c.cols() / m;
  spread = std::sqrt(spread);
  if (spread <= 0) return cycle;
  // Mean RMS distance between frames `shift` apart.
  std::vector<double> apart(m, 0);
  for (int shift = 1; shift < m; ++shift) {
    for (int t = shift; t < m; ++t) {
      apart[shift] +=
          std::sqrt((centred[t] - centred[t - shift]).squaredNorm() / centred[t].cols());
    }
    apart[shift] /= (m - shift) * spread;
  }
  const double highest = *std::max_element(apart.begin() + 1, apart.end());
  // The shifts past the first rise to half the largest distance; the least
  // distance there, and the first local minimum within 0.1 of it (a period,
  // not two: a walk's half cycle, its legs swapped, is a local minimum too,
  // but farther).
  int first = 2;
  while (first < m && apart[first] < 0.5 * highest) ++first;
  if (first >= m) return cycle;
  const double least = *std::min_element(apart.begin() + first, apart.end());
  for (int shift = first; shift < m; ++shift) {
    const bool minimum =
        apart[shift] <= apart[shift - 1] && (shift + 1 == m || apart[shift] <= apart[shift + 1]);
    if (minimum && apart[shift] <= least + 0.1) {
      cycle.period = shift;
      cycle.mismatch = apart[shift];
      for (int t = shift; t < m; ++t) cycle.drift += (mean[t] - mean[t - shift]) / (m - shift);
      return cycle;
    }
  }
  return cycle;
}

cv::Mat InpaintBackground(const cv::Mat& photo_bgr, const cv::Mat& mask, bool smooth) {
  cv::Mat grown, out;
  cv::dilate(mask, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  if (!smooth) return FillHole(photo_bgr, grown);
  cv::inpaint(photo_bgr, grown, out, 5, cv::INPAINT_TELEA);
  return out;
}

AnimateResult Animate(const cv::Mat& photo, const cv::Mat& photo_mask,
                      const std::vector<cv::Mat>& reference,
                      const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                      const std::function<void(int, int)>& progress) {
  std::vector<cv::Mat> frames, masks;
  AnimateResult result = AnimateTo(
      photo, photo_mask, reference, reference_images, options,
      [&](int, const cv::Mat& frame, const cv::Mat& mask) {
        frames.push_back(frame);
        masks.push_back(mask);
      },
      progress);
  result.frames = std::move(frames);
  result.masks = std::move(masks);
  return result;
}

ReferenceImages HeldImages(const std::vector<cv::Mat>& images) {
  return {static_cast<int>(images.size()), [&images](int i) { return images[i]; }};
}

AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const std::vector<cv::Mat>& reference,
                        const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                        const FrameSink& sink, const std::function<void(int, int)>& progress) {
  return AnimateTo(photo, photo_mask, CroppedMasks(reference), HeldImages(reference_images),
                   options, sink, progress);
}

AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const CroppedMasks& reference, const ReferenceImages& reference_images,
                        const AnimateOptions& options, const FrameSink& sink,
                        const std::function<void(int, int)>& progress) {
  options.Check();
  CMOTION_CHECK(photo.type() == CV_8UC3 || photo.type() == CV_8UC4);
  CMOTION_CHECK(photo_mask.type() == CV_8UC1 && photo_mask.size() == photo.size());
  CMOTION_CHECK(options.background_image.empty() ||
                (options.background_image.type() == CV_8UC3 &&
                 options.background_image.size() == photo.size()))
      << "AnimateOptions.background_image: CV_8UC3, the photo's size";
  if (reference.size() < 2) throw InputError("--reference", "needs at least two frames");
  CMOTION_CHECK(reference_images.count == 0 ||
                reference_images.count == static_cast<int>(reference.size()))
      << "one reference image per mask";
  const int threads = ThreadCount(options.threads);
  AnimateResult result;
  ContourOptions co;
  co.points = options.points;

  // The photo's background (with the person filled in: the slowest single
  // step before the frames) made beside the reference's correspondence when
  // there is a core to spare; the same image either way.
  cv::Mat photo_bgr;
  if (photo.channels() == 4)
    cv::cvtColor(photo, photo_bgr, cv::COLOR_BGRA2BGR);
  else
    photo_bgr = photo;
  const auto make_background = [&]() -> cv::Mat {
    if (!options.background_image.empty()) return options.background_image;
    switch (options.background) {
      case BackgroundMode::kInpaint:
      case BackgroundMode::kSmooth:
        return InpaintBackground(photo_bgr, photo_mask,
                                 options.background == BackgroundMode::kSmooth);
      case BackgroundMode::kOriginal:
        return photo_bgr;
      case BackgroundMode::kColour:
        return cv::Mat(photo.size(), CV_8UC3, options.colour);
      case BackgroundMode::kTransparent:
        break;
    }
    return {};
  };
  // (Deferred when the canvas may grow: a grown run makes its own.)
  std::future<cv::Mat> made_background =
      std::async(threads > 1 && !options.canvas_fit ? std::launch::async : std::launch::deferred,
                 make_background);

  auto t0 = Clock::now();
  const Contour s1 = ExtractContour(photo_mask, co, "photo mask");
  // Each reference frame's contour on its own, on every core (a bad frame
  // is named as a loop in order would: ParallelFor).
  std::vector<Contour> m(reference.size());
  ParallelFor(
      static_cast<int>(reference.size()),
      [&](int t) {
        m[t] = ExtractContour(reference.Full(t), co, "reference frame " + std::to_string(t));
      },
      threads);
  result.timings.contours = Since(t0);
  // Every contour's shape contexts, computed once: for the start, the
  // trajectories and the photo's correspondence.
  t0 = Clock::now();
  const CorrespondenceOptions correspondence;
  const DescribedContour photo_contour = Describe(s1, correspondence);
  std::vector<DescribedContour> described(m.size());
  const bool colours = options.reference_colour_weight > 0 && reference_images.count > 0;
  const auto described_from = Clock::now();
  ParallelFor(
      static_cast<int>(m.size()),
      [&](int t) {
        described[t] = Describe(m[t], correspondence);
        if (!colours) return;
        const cv::Mat image = reference_images.frame(t);
        CMOTION_CHECK(image.size() == reference.frame_size() &&
                      (image.type() == CV_8UC3 || image.type() == CV_8UC4))
            << "reference images: the masks' size, 8-bit colour";
        described[t].appearance = ContourAppearance(m[t], image);
      },
      threads);
  result.timings.describe = Since(described_from);
  // The start: given, or the reference frame nearest the photo (eq. 16);
  // the distances also tell whether the photo's pose is near any of them.
  int start = options.start;
  if (start < 0 || options.pose_check) {
    result.start_distances.resize(m.size() - 1);
    ParallelFor(
        static_cast<int>(m.size()) - 1,
        [&](int t) {
          result.start_distances[t] =
              ShapeDistanceFromHistograms(photo_contour.histograms, described[t].histograms);
        },
        threads);
    result.nearest_frame = static_cast<int>(
        std::min_element(result.start_distances.begin(), result.start_distances.end()) -
        result.start_distances.begin());
    if (start < 0) start = result.nearest_frame;
  }
  if (start + 2 > static_cast<int>(m.size())) {
    throw InputError("--start", "frame " + std::to_string(start) +
                                    " leaves fewer than two of the " + std::to_string(m.size()) +
                                    " reference frames");
  }
  m.erase(m.begin(), m.begin() + start);
  described.erase(described.begin(), described.begin() + start);
  result.start = start;

  // Reference trajectories from M_0's samples, and the photo's contour
  // matched onto M_0 (eq. 1-4 and the final alignment).
  CorrespondenceOptions chaining = TrajectoryCorrespondenceOptions();
  chaining.appearance_weight = options.reference_colour_weight;
  const auto chained_from = Clock::now();
  std::vector<Points2> traj = ChainTrajectories(described, chaining, options.chain, threads);
  result.timings.chaining = Since(chained_from);
  const Correspondence photo_to_ref = Correspond(photo_contour, described[0], correspondence);
  described.clear();
  result.timings.correspondence = Since(t0);

  t0 = Clock::now();
  if (options.use_manifold && traj.size() >= 3) {
    traj = ContourManifold(traj, {}).back_projected();
  }
  SmoothAlongContours(&traj, m, options.trajectory_smoothing);
  if (options.perspective) {
    result.perspective =
        FitPerspective(traj, 0.5 * reference.frame_size().width, options.perspective_options);
    for (std::size_t t = 0; t < traj.size(); ++t) {
      traj[t] = RemovePerspective(result.perspective, static_cast<int>(t), traj[t]);
    }
  }
  // Each output frame's nearest reference frame (for the carving).
  std::vector<int> nearest(traj.size());
  for (std::size_t t = 0; t < traj.size(); ++t) nearest[t] = static_cast<int>(t);
  std::vector<double> times = options.times;
  if (times.empty() && (options.speed != 1.0 || options.frames > 0)) {
    const int count =
        options.frames > 0
            ? options.frames
            : static_cast<int>(std::floor((static_cast<double>(m.size()) - 1) / options.speed)) + 1;
    for (int k = 0; k < count; ++k) times.push_back(k * options.speed);
  }
  // A cyclic reference played past its end goes round again: each time
  // beyond the last frame taken back by whole periods, its root moved on by
  // as many periods' drift (taken off again for the carving, whose
  // reference mask stays where the reference is).
  // One entry per output frame (zero where not looped).
  std::vector<Eigen::Vector2d> looped_shift(times.empty() ? traj.size() : times.size(),
                                            Eigen::Vector2d::Zero());
  if (!times.empty()) {
    const int last = static_cast<int>(m.size()) - 1;
    if (options.loop && *std::max_element(times.begin(), times.end()) > last) {
      result.cycle = FindCycle(traj);
      result.looped = result.cycle.period > 0 && result.cycle.mismatch <= options.cycle_tolerance;
    }
    for (std::size_t k = 0; k < times.size() && options.loop; ++k) {
      if (times[k] <= last) continue;
      if (result.looped) {
        const int rounds = static_cast<int>(std::ceil((times[k] - last) / result.cycle.period));
        times[k] -= rounds * result.cycle.period;
        looped_shift[k] = rounds * result.cycle.drift;
      } else {
        // Not cyclic: the last posture held (extended along the last step,
        // a posture soon degenerates: a person collapses within tens of
        // frames).
        if (result.held_from < 0) result.held_from = static_cast<int>(k);
        times[k] = last;
      }
    }
    traj = ResampleTrajectories(traj, times, options.resample_on_manifold);
    for (std::size_t k = 0; k < traj.size(); ++k) traj[k].colwise() += looped_shift[k];
    nearest.clear();
    for (double t : times) {
      nearest.push_back(std::clamp(static_cast<int>(std::lround(t)), 0, last));
    }
  }
  result.timings.manifold = Since(t0);

  // Each photo point's partner on M_0 as a fractional sample index.
  const double perimeter0 = Perimeter(m[0]);
  const int n_ref = static_cast<int>(m[0].cols());
  const Eigen::VectorXd partner = photo_to_ref.target_arc / perimeter0 * n_ref;
  const double ratio = ContourHeight(s1) / std::max(1.0, ContourHeight(m[0]));
  const ShapeSynthesizer synthesizer(s1, partner, n_ref, ratio, options.synthesis);
  result.outline_mismatch = synthesizer.BeyondLeverLimits(traj[0]);
  std::vector<Eigen::Vector2d> root = TrackRoot(traj);
  // Less of the reference's travel: each frame moved back by the rest of
  // its root's horizontal motion (put back for the carving's reference
  // mask, which stays where the reference is).
  std::vector<Eigen::Vector2d> untravelled(traj.size(), Eigen::Vector2d::Zero());
  if (options.travel != 1.0) {
    for (std::size_t t = 0; t < traj.size(); ++t) {
      untravelled[t].x() = (1.0 - options.travel) * (root[t].x() - root[0].x());
      traj[t].colwise() -= untravelled[t];
      root[t] -= untravelled[t];
    }
  }
  // A canvas grown to hold every frame: the photo, its mask and its
  // background padded, and the whole run made again on them (the photo's
  // contour, so every target, moves with the padding).
  if (options.canvas_fit) {
    cv::Rect2d extent(0, 0, photo.cols, photo.rows);
    for (std::size_t t = 0; t < traj.size(); ++t) {
      const Points2 p = synthesizer.Synthesize(traj[0], traj[t], root[t] - root[0]);
      if (p.cols() == 0) continue;
      const Eigen::Vector2d lo = p.rowwise().minCoeff(), hi = p.rowwise().maxCoeff();
      extent |= cv::Rect2d(lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y());
    }
    constexpr int kMargin = 4;
    const auto grow = [](double beyond) {
      return beyond > 0 ? static_cast<int>(std::ceil(beyond)) + kMargin : 0;
    };
    const int left = grow(-extent.x), top = grow(-extent.y),
              right = grow(extent.br().x - photo.cols), bottom = grow(extent.br().y - photo.rows);
    // (A canvas that already holds every frame is kept: the run goes on.)
    if (left + top + right + bottom > 0) {
      constexpr int kMostSide = 8192;
      if (photo.cols + left + right > kMostSide || photo.rows + top + bottom > kMostSide) {
        throw InputError("--canvas", "the frames would need a canvas over " +
                                         std::to_string(kMostSide) +
                                         " pixels a side (--travel 0 keeps the person in place)");
      }
      AnimateOptions grown = options;
      grown.canvas_fit = false;
      cv::Mat padded_photo, padded_mask;
      cv::copyMakeBorder(photo, padded_photo, top, bottom, left, right, cv::BORDER_REFLECT);
      cv::copyMakeBorder(photo_mask, padded_mask, top, bottom, left, right, cv::BORDER_CONSTANT,
                         cv::Scalar(0));
      const cv::Mat background = make_background();
      if (!background.empty()) {
        // The background (the person's place filled) mirrored out to the new
        // edges; a colour stays a colour.
        cv::copyMakeBorder(background, grown.background_image, top, bottom, left, right,
                           options.background == BackgroundMode::kColour ? cv::BORDER_CONSTANT
                                                                         : cv::BORDER_REFLECT,
                           options.colour);
      }
      AnimateResult padded =
          AnimateTo(padded_photo, padded_mask, reference, reference_images, grown, sink, progress);
      padded.canvas_offset = cv::Point(left, top);
      return padded;
    }
  }
  // Where the sides of the carved gaps lie, from the two bodies' widths: a
  // slimmer photo's gaps are widened (by at most 5% of its height); a
  // stouter one's are not narrowed, which closes the narrow gaps between a
  // stout photo's legs mid-stride that its truth still shows.
  if (options.carve) {
    const double height_limit = 0.05 * ContourHeight(s1);
    result.carve_inner_margin =
        options.carve_margin +
        std::clamp(
            options.carve_width_gain *
                SideWidthDifference(s1, photo_mask, m[0], reference.Full(start), partner, ratio),
            -height_limit, 0.0);
  }

  t0 = Clock::now();
  const TriangleMesh mesh = TriangulateContour(s1);
  result.timings.triangulation = Since(t0);
  std::vector<int> handles(mesh.boundary_handles);
  for (int i = 0; i < mesh.boundary_handles; ++i) handles[i] = i;
  const ArapDeformer arap(mesh, handles);
  result.timings.mesh = Since(t0);
  result.timings.arap_factor = result.timings.mesh - result.timings.triangulation;

  t0 = Clock::now();
  const cv::Mat background = made_background.get();
  cv::Mat background_bgra;
  if (!background.empty()) cv::cvtColor(background, background_bgra, cv::COLOR_BGR2BGRA);
  result.timings.background = Since(t0);
  t0 = Clock::now();
  TextureOptions to;
  to.supersample = options.supersample;
  const int frames = static_cast<int>(traj.size());
  // Each frame is made on its own (its targets, the ARAP solve, the
  // texture, the carving, the composite), `threads` at a time in chunks,
  // and handed to the sink in order: the output does not depend on the
  // thread count, and at most a chunk of frames is held.
  // What the carving keeps of frame t's render (coverage `alpha`) with the
  // synthesized contour `targets`: the reference frame it follows, carried
  // onto it (empty where the render is empty).
  const auto CarveFrame = [&](int t, const Points2& targets, const cv::Mat& alpha,
                              cv::Mat* carried_out = nullptr,
                              cv::Rect* roi_out = nullptr) -> cv::Mat {
    const cv::Rect box = cv::boundingRect(alpha);
    if (box.area() == 0) return {};
    // Where the reference shows background inside the moved photo (legs
    // that touch in the photo and part in the motion, holes), the photo is
    // cut.
    const int pad = static_cast<int>(std::ceil(std::max({static_cast<double>(options.carve_margin),
                                                         std::abs(result.carve_inner_margin),
                                                         static_cast<double>(kCarveEdgeBand)}))) +
                    2;
    const cv::Rect roi =
        cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
        cv::Rect(0, 0, alpha.cols, alpha.rows);
    const cv::Mat carried =
        CarryReferenceMask(reference.Full(start + nearest[t]), targets,
                           RestorePerspective(result.perspective, nearest[t],
                                              synthesizer.PartnerPoints(traj[t]).colwise() +
                                                  (untravelled[t] - looped_shift[t])),
                           roi, alpha.size(), 8);
    cv::Mat keep = CarveKeep(carried, alpha, roi, options.carve_margin, result.carve_inner_margin);
    if (options.carve_in_one_piece) keep = KeepInOnePiece(std::move(keep), carried, alpha, roi);
    if (carried_out != nullptr) *carried_out = carried;
    if (roi_out != nullptr) *roi_out = roi;
    return keep;
  };
  // The photo's parts that the reference's start frame already leaves out
  // (a stouter body, another pose of the arms, a mask that took some
  // background): 255 there, as an image to carry with the texture.
  cv::Mat start_excess;
  if (options.carve && options.carve_from_start) {
    cv::Mat rest = photo_mask > 127;
    const cv::Mat keep0 = CarveFrame(0, synthesizer.Synthesize(traj[0], traj[0], {0, 0}), rest);
    if (!keep0.empty() && cv::countNonZero(rest & (keep0 < 128)) > 0) {
      // Grown by a few pixels, so that no seam opens between it and what
      // the carving keeps.
      cv::Mat excess = rest & (keep0 < 128);
      cv::dilate(excess, excess, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
      start_excess = excess;
    }
  }
  // The self-check's figures of each reference frame the output follows.
  std::vector<SilhouetteFigures> reference_figures(m.size());
  ParallelFor(
      static_cast<int>(m.size()),
      [&](int k) { reference_figures[k] = MeasureSilhouette(reference.Full(start + k)); }, threads);
  struct Made {
    cv::Mat frame, mask;
    double outside = 0;  // the share of mesh vertices outside the picture
    FrameCheck check;
    // Seconds of each part (AnimateTimings).
    double synthesis = 0, arap_solve = 0, texture = 0, carve = 0, check_seconds = 0, composite = 0;
  };
  auto make = [&](int t, Made* made) {
    double t1 = ThreadSeconds();
    const Points2 targets = synthesizer.Synthesize(traj[0], traj[t], root[t] - root[0]);
    made->synthesis = ThreadSeconds() - t1;
    t1 = ThreadSeconds();
    const Points2 vertices = t == 0 ? mesh.vertices : arap.Solve(targets);
    made->arap_solve = ThreadSeconds() - t1;
    if (vertices.cols() > 0) {
      int outside = 0;
      for (int v = 0; v < vertices.cols(); ++v) {
        outside += vertices(0, v) < -2 || vertices(1, v) < -2 || vertices(0, v) > photo.cols + 1 ||
                   vertices(1, v) > photo.rows + 1;
      }
      made->outside = static_cast<double>(outside) / vertices.cols();
    }
    t1 = ThreadSeconds();
    // (What the start frame leaves out of the photo, carried with it.)
    cv::Mat carried_excess;
    cv::Mat person = start_excess.empty()
                         ? RenderTexture(photo_bgr, mesh, vertices, photo.size(), to)
                         : RenderTexture(photo_bgr, mesh, vertices, photo.size(), to, start_excess,
                                         &carried_excess);
    cv::Mat alpha;
    cv::extractChannel(person, alpha, 3);
    made->texture = ThreadSeconds() - t1;
    t1 = ThreadSeconds();
    // Outside the render's box the frame is the background: the carving
    // and the composite work inside it alone (filters on a part of an image
    // read its neighbours, so the box's pixels are as for the whole frame).
    const cv::Rect box = cv::boundingRect(alpha);
    if (options.carve && box.area() > 0) {
      cv::Mat keep, carried;
      cv::Rect roi;
      if (t == 0) {
        // The photo's own silhouette: holes (feet that touch enclose one)
        // are not in its outer contour, so not in the mesh.
        keep = BlurInside(photo_mask, box, 0.5);
      } else if (cv::Mat carved = CarveFrame(t, targets, alpha, &carried, &roi); !carved.empty()) {
        // What the carving would already cut from the photo at the start
        // stays (the photo is the first frame): carried to this frame.
        if (!carried_excess.empty()) carved = cv::max(carved, carried_excess);
        keep = BlurInside(carved, box, 1.0);
      }
      if (!keep.empty()) {
        cv::Mat alpha_box = alpha(box);
        cv::multiply(alpha_box, keep, alpha_box, 1.0 / 255);
        cv::insertChannel(alpha, person, 3);
      }
      // The holes the carried reference covers, in the coverage as it is
      // now (the seams the blur closed included).
      if (options.carve_fill_holes && !carried.empty()) {
        const cv::Mat holes = HolesTheReferenceCovers(alpha, carried, roi);
        if (!holes.empty()) FillHoles(holes, box, &person, &alpha);
      }
    }
    made->carve = ThreadSeconds() - t1;
    t1 = ThreadSeconds();
    made->mask = alpha > 127;
    made->check = {MeasureSilhouette(made->mask), reference_figures[nearest[t]]};
    made->check_seconds = ThreadSeconds() - t1;
    t1 = ThreadSeconds();
    if (options.background == BackgroundMode::kTransparent) {
      made->frame = person;
    } else {
      made->frame = background_bgra.clone();
      if (box.area() > 0) {
        cv::Mat inside = made->frame(box);
        cv::cvtColor(CompositeOver(person(box), background(box)), inside, cv::COLOR_BGR2BGRA);
      }
    }
    if (options.mesh_overlay) DrawMesh(mesh, vertices, &made->frame);
    made->composite = ThreadSeconds() - t1;
  };
  // The frames are made `threads` at a time, a few ahead of the one the
  // sink has, and handed to it in order as each is ready (the sink's
  // writing overlaps the making of the next ones).
  const int window = threads == 1 ? 1 : 3 * threads;
  std::vector<Made> made(window);
  double outside_at_start = 0;
  OrderedParallelFor(
      frames, window, [&](int t) { make(t, &made[t % window]); },
      [&](int t) {
        Made& done = made[t % window];
        // Leaving the picture: a tenth more of the mesh's vertices outside
        // it than in the photo itself (where a person cut by its edge
        // already has some there, and would otherwise "leave" at the first
        // move).
        if (t == 0) outside_at_start = done.outside;
        if (result.leaves_picture_at < 0 && done.outside > outside_at_start + 0.1) {
          result.leaves_picture_at = t;
        }
        result.checks.push_back(done.check);
        AnimateTimings& tm = result.timings;
        tm.synthesis += done.synthesis;
        tm.arap_solve += done.arap_solve;
        tm.texture += done.texture;
        tm.carve += done.carve;
        tm.check += done.check_seconds;
        tm.composite += done.composite;
        const auto t1 = Clock::now();
        sink(t, done.frame, done.mask);
        tm.sink += Since(t1);
        done = Made{};
        if (progress) progress(t + 1, frames);
      },
      threads);
  result.timings.frames = Since(t0);
  return result;
}

}  // namespace cmotion

#include "cmotion/pipeline/animate/timing.h"

#include <algorithm>
#include <cmath>

#include "cmotion/core/check.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/synth/shape_synthesis.h"

namespace cmotion {
namespace {

// The reference times of the output frames by --speed and --frames, when
// AnimateOptions::times does not give them (empty: every reference frame).
std::vector<double> OutputTimes(const AnimateOptions& options, int reference_frames) {
  std::vector<double> times = options.times;
  if (times.empty() && (options.speed != 1.0 || options.frames > 0)) {
    const int count = options.frames > 0
                          ? options.frames
                          : static_cast<int>(std::floor(
                                (static_cast<double>(reference_frames) - 1) / options.speed)) +
                                1;
    for (int k = 0; k < count; ++k) times.push_back(k * options.speed);
  }
  return times;
}

// A cyclic reference played past its end goes round again: each time
// beyond the last frame taken back by whole periods, its root moved on by
// as many periods' drift (taken off again for the carving, whose
// reference mask stays where the reference is). Any other holds its last
// posture (extended along the last step, a posture soon degenerates: a
// person collapses within tens of frames).
void PlayPastTheEnd(const std::vector<Points2>& trajectories, const AnimateOptions& options,
                    std::vector<double>* times, Timeline* timeline) {
  const int last = static_cast<int>(trajectories.size()) - 1;
  if (options.loop && *std::max_element(times->begin(), times->end()) > last) {
    timeline->cycle = FindCycle(trajectories);
    timeline->looped =
        timeline->cycle.period > 0 && timeline->cycle.mismatch <= options.cycle_tolerance;
  }
  for (std::size_t k = 0; k < times->size() && options.loop; ++k) {
    double& time = (*times)[k];
    if (time <= last) continue;
    if (timeline->looped) {
      const int rounds = static_cast<int>(std::ceil((time - last) / timeline->cycle.period));
      time -= rounds * timeline->cycle.period;
      timeline->looped_shift[k] = rounds * timeline->cycle.drift;
    } else {
      if (timeline->held_from < 0) timeline->held_from = static_cast<int>(k);
      time = last;
    }
  }
}

// Less of the reference's travel: each frame moved back by the rest of its
// root's horizontal motion (put back for the carving's reference mask,
// which stays where the reference is).
void TakeOffTravel(double travel, Timeline* timeline) {
  const std::size_t frames = timeline->trajectories.size();
  timeline->root = TrackRoot(timeline->trajectories);
  timeline->untravelled.assign(frames, Eigen::Vector2d::Zero());
  if (travel == 1.0) return;
  std::vector<Eigen::Vector2d>& root = timeline->root;
  for (std::size_t t = 0; t < frames; ++t) {
    timeline->untravelled[t].x() = (1.0 - travel) * (root[t].x() - root[0].x());
    timeline->trajectories[t].colwise() -= timeline->untravelled[t];
    root[t] -= timeline->untravelled[t];
  }
}

}  // namespace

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

Timeline TimeMotion(std::vector<Points2> trajectories, const AnimateOptions& options) {
  Timeline timeline;
  const int reference_frames = static_cast<int>(trajectories.size());
  std::vector<double> times = OutputTimes(options, reference_frames);
  timeline.looped_shift.assign(times.empty() ? trajectories.size() : times.size(),
                               Eigen::Vector2d::Zero());
  if (times.empty()) {
    for (int t = 0; t < reference_frames; ++t) timeline.nearest.push_back(t);
    timeline.trajectories = std::move(trajectories);
  } else {
    PlayPastTheEnd(trajectories, options, &times, &timeline);
    timeline.trajectories = ResampleTrajectories(trajectories, times, options.resample_on_manifold);
    for (std::size_t k = 0; k < times.size(); ++k) {
      timeline.trajectories[k].colwise() += timeline.looped_shift[k];
    }
    for (double t : times) {
      timeline.nearest.push_back(
          std::clamp(static_cast<int>(std::lround(t)), 0, reference_frames - 1));
    }
  }
  TakeOffTravel(options.travel, &timeline);
  return timeline;
}

}  // namespace cmotion

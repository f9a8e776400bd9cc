#include "cmotion/eval/speed_table.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/parallel.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/frame_output.h"
#include "cmotion/io/image_io.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/manifold/isomap_lle.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/pipeline/repair.h"
#include "cmotion/pipeline/repair_clip.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/mesh.h"
#include "cmotion/render/texture.h"

namespace cmotion {

void SpeedTableOptions::Check() const {
  CMOTION_CHECK_GE(repetitions, 1);
  CMOTION_CHECK_GE(frames, 3);
  CMOTION_CHECK_GE(points, 16);
  CMOTION_CHECK_GE(shared_points, 16);
}

namespace {

using Clock = std::chrono::steady_clock;

// The median over `repetitions` runs of `work`, in milliseconds.
double MedianMs(int repetitions, const std::function<void()>& work) {
  std::vector<double> ms;
  for (int r = 0; r < repetitions; ++r) {
    const auto t0 = Clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + static_cast<long>(ms.size() / 2), ms.end());
  return ms[ms.size() / 2];
}

struct Inputs {
  std::vector<cv::Mat> reference;  // masks
  cv::Mat photo, photo_mask;
  cv::Mat photo_next;  // the photo's body one walk frame on (the OMS targets)
  int stature = 0;
};

Inputs MakeInputs(cv::Size size, int frames, double travel) {
  Inputs in;
  puppet::SequenceOptions o;
  o.frames = frames;
  o.timing.travel = travel;
  o.render.size = size;
  o.render.background = puppet::Background::kPlain;
  in.reference = puppet::RenderSequence(o).masks;
  puppet::SequenceOptions p = o;
  p.frames = 2;
  p.body = puppet::BodyPreset("stocky");
  p.render.background = puppet::Background::kTextured;
  const puppet::RenderedSequence photo = puppet::RenderSequence(p, true);
  in.photo = photo.images[0];
  in.photo_mask = photo.masks[0];
  in.photo_next = photo.masks[1];
  in.stature = cv::boundingRect(in.reference[0]).height;
  return in;
}

std::vector<Contour> Contours(const std::vector<cv::Mat>& masks, int points) {
  ContourOptions co;
  co.points = points;
  std::vector<Contour> out;
  for (const cv::Mat& m : masks) out.push_back(ExtractContour(m, co));
  return out;
}

// OMS: the photo's mesh moved to its body's next walk posture (the
// handles' targets), ARAP and texture, per frame.
class Oms {
 public:
  Oms(const Inputs& in, int points) : in_(in) {
    ContourOptions co;
    co.points = points;
    mesh_ = TriangulateContour(ExtractContour(in.photo_mask, co));
    std::vector<int> handles(static_cast<std::size_t>(mesh_.boundary_handles));
    for (int i = 0; i < mesh_.boundary_handles; ++i) handles[static_cast<std::size_t>(i)] = i;
    arap_.emplace(mesh_, handles);
    targets_ = ExtractContour(in.photo_next, co);
  }
  int Vertices() const { return static_cast<int>(mesh_.vertices.cols()); }
  double Ms(int supersample, int repetitions) const {
    TextureOptions to;
    to.supersample = supersample;
    return MedianMs(repetitions, [&] {
      const Points2 v = arap_->Solve(targets_);
      (void)RenderTexture(in_.photo, mesh_, v, in_.photo.size(), to);
    });
  }

 private:
  const Inputs& in_;
  TriangleMesh mesh_;
  std::optional<ArapDeformer> arap_;
  Points2 targets_;
};

}  // namespace

std::vector<SpeedRow> MeasureTableOne(const SpeedTableOptions& options) {
  options.Check();
  std::vector<SpeedRow> rows;
  const double m = options.frames;
  for (const cv::Size& size : options.sizes) {
    const Inputs in = MakeInputs(size, options.frames, 0.3);
    SpeedRow row;
    row.size = size;
    row.stature = in.stature;
    // CMC as animate builds it: the reference's contours, the chained
    // correspondence, the manifold.
    row.cmc_olpp = MedianMs(options.repetitions,
                            [&] {
                              const auto traj =
                                  ChainTrajectories(Contours(in.reference, options.points), {},
                                                    ChainMode::kOwnSamples);
                              ContourManifold manifold(traj, {});
                              (void)manifold.embedding();
                            }) /
                   m;
    // The three embeddings on the same trajectories and graph: the shared
    // part (contours, correspondence) timed once, each method's own part
    // (features, embedding) on top.
    std::vector<Points2> traj;
    const double shared = MedianMs(options.repetitions, [&] {
      traj = ChainTrajectories(Contours(in.reference, options.shared_points), {},
                               ChainMode::kOwnSamples);
    });
    const Neighbourhoods neighbours =
        GraphNeighbourhoods(ContourGraph(options.frames, options.shared_points));
    row.cmc_shared[0] =
        (shared + MedianMs(options.repetitions, [&] { ContourManifold manifold(traj, {}); })) / m;
    row.cmc_shared[1] =
        (shared + MedianMs(options.repetitions,
                           [&] { (void)IsomapEmbedding(NodeFeatures(traj, {}), neighbours, 6); })) /
        m;
    row.cmc_shared[2] =
        (shared + MedianMs(options.repetitions,
                           [&] { (void)LleEmbedding(NodeFeatures(traj, {}), neighbours, 6); })) /
        m;
    const Oms oms(in, options.points);
    row.vertices = oms.Vertices();
    row.oms = oms.Ms(2, std::max(options.repetitions, 20));
    row.oms_plain = oms.Ms(1, std::max(options.repetitions, 20));
    rows.push_back(row);
  }
  return rows;
}

const std::vector<PaperRow>& PaperTableOne() {
  static const std::vector<PaperRow> rows = {{{549, 554}, 14.22, 2.36, 0.60, 1.658},
                                             {{552, 376}, 108.47, 2.28, 0.26, 2.232},
                                             {{300, 387}, 66.92, 2.40, 0.45, 1.587},
                                             {{556, 818}, 65.84, 2.34, 0.63, 3.585},
                                             {{500, 333}, 68.13, 2.52, 0.57, 2.103}};
  return rows;
}

namespace {

// A fresh temporary output of `kind` ("folder" or "mp4"), removed on
// destruction; `path` empty for "none".
struct ScratchOutput {
  explicit ScratchOutput(const std::string& kind) {
    CMOTION_CHECK(kind == "none" || kind == "folder" || kind == "mp4")
        << "end-to-end output: none, folder or mp4";
    if (kind == "none") return;
    dir = std::filesystem::temp_directory_path() /
          ("cmotion-bench-" + std::to_string(::getpid()) + "-" + std::to_string(++count));
    std::filesystem::create_directories(dir);
    path = kind == "mp4" ? dir / "out.mp4" : dir / "out";
  }
  ~ScratchOutput() {
    std::error_code ignored;
    if (!dir.empty()) std::filesystem::remove_all(dir, ignored);
  }
  std::filesystem::path dir, path;
  static inline int count = 0;
};

EndToEndRun MedianRun(std::vector<EndToEndRun> runs) {
  std::nth_element(
      runs.begin(), runs.begin() + static_cast<long>(runs.size() / 2), runs.end(),
      [](const EndToEndRun& a, const EndToEndRun& b) { return a.seconds < b.seconds; });
  return runs[runs.size() / 2];
}

}  // namespace

namespace {

// `repetitions` runs of `run_once` (handed a fresh FrameOutput of `output`,
// or null for "none"), each timed with its writing; the median.
EndToEndRun TimedRuns(int repetitions, int threads, const std::string& output,
                      const std::function<void(FrameOutput*, EndToEndRun*)>& run_once) {
  std::vector<EndToEndRun> runs;
  for (int r = 0; r < std::max(1, repetitions); ++r) {
    const ScratchOutput scratch(output);
    EndToEndRun run;
    run.threads = threads;
    const auto t0 = Clock::now();
    std::optional<FrameOutput> out;
    if (!scratch.path.empty()) {
      out.emplace(scratch.path, std::vector<std::filesystem::path>{}, false, 25.0, threads);
    }
    run_once(out ? &*out : nullptr, &run);
    if (out) out->Finish("{}\n");
    run.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    runs.push_back(run);
  }
  return MedianRun(runs);
}

}  // namespace

EndToEndRun MeasureAnimateEndToEnd(cv::Size size, int frames, int threads, int repetitions,
                                   const std::string& output) {
  // On the spot: a long reference would walk out of the picture.
  const Inputs in = MakeInputs(size, frames, 0);
  AnimateOptions options;
  options.threads = threads;
  const CroppedMasks reference(in.reference);
  return TimedRuns(repetitions, threads, output, [&](FrameOutput* out, EndToEndRun* run) {
    run->timings = AnimateTo(in.photo, in.photo_mask, reference, ReferenceImages{}, options,
                             [&](int t, const cv::Mat& frame, const cv::Mat& mask) {
                               if (out != nullptr) out->Write(t, frame, mask);
                               ++run->frames;
                             })
                       .timings;
  });
}

EndToEndRun MeasureRepairEndToEnd(cv::Size size, int frames, int threads, int repetitions,
                                  const std::string& output) {
  puppet::SequenceOptions o;
  o.frames = frames;
  o.timing.travel = 0;
  o.render.size = size;
  o.render.background = puppet::Background::kTextured;
  o.body = puppet::BodyPreset("stocky");
  const puppet::RenderedSequence clip_frames = puppet::RenderSequence(o, true);
  puppet::SequenceOptions r = o;
  r.body = puppet::BodyPreset("adult");
  r.frames = std::min(frames, 60);
  r.render.background = puppet::Background::kPlain;
  const puppet::RenderedSequence ref = puppet::RenderSequence(r, true);
  const ScratchOutput clip_dir("folder");
  std::filesystem::create_directories(clip_dir.path);
  std::string missing;
  for (int k = 0; k < frames; ++k) {
    const bool gap = k % 40 >= 20 && k % 40 < 28 && k + 8 < frames;
    if (gap) {
      if (k % 40 == 20) {
        missing += (missing.empty() ? "" : ",") + std::to_string(k) + "-" + std::to_string(k + 7);
      }
      continue;  // absent from the folder
    }
    WritePng(clip_dir.path / FrameName(k), clip_frames.images[k]);
    WritePng(clip_dir.path / MaskName(k), clip_frames.masks[k]);
  }
  CMOTION_CHECK(!missing.empty()) << "MeasureRepairEndToEnd: at least 29 frames";
  ClipRepairOptions options;
  options.missing = missing;
  options.repair.threads = threads;
  return TimedRuns(repetitions, threads, output, [&](FrameOutput* out, EndToEndRun* run) {
    const ClipSource clip(clip_dir.path, ThreadCount(threads) > 1);
    const RepairReference reference(ref.masks, ref.images, options.repair.points, threads);
    RepairClip(clip, &reference, options,
               [&](int index, const cv::Mat& frame, const cv::Mat& mask, bool) {
                 if (out != nullptr) out->Write(index, frame, mask);
                 ++run->frames;
               });
  });
}

std::vector<ScalingRow> MeasureScaling(const std::string& what, int repetitions) {
  std::vector<ScalingRow> rows;
  const cv::Size base(556, 818);
  const auto cmc = [&](const Inputs& in, int points) {
    return MedianMs(repetitions,
                    [&] {
                      const auto traj = ChainTrajectories(Contours(in.reference, points), {},
                                                          ChainMode::kOwnSamples);
                      ContourManifold manifold(traj, {});
                      (void)manifold.embedding();
                    }) /
           static_cast<double>(in.reference.size());
  };
  const auto oms = [&](const Inputs& in, int points) {
    return Oms(in, points).Ms(2, std::max(repetitions, 10));
  };
  if (what == "points") {
    const Inputs in = MakeInputs(base, 20, 0.3);
    for (int n : {100, 200, 400, 800}) rows.push_back({n, cmc(in, n), oms(in, n)});
  } else if (what == "frames") {
    for (int m : {25, 50, 100, 200, 400}) {
      const Inputs in = MakeInputs(base, m, 0);
      rows.push_back({m, cmc(in, 200), oms(in, 200)});
    }
  } else {
    CMOTION_CHECK(what == "size") << "MeasureScaling: points, frames or size";
    for (int percent : {50, 100, 150, 200}) {
      const cv::Size size(base.width * percent / 100, base.height * percent / 100);
      const Inputs in = MakeInputs(size, 20, 0.3);
      rows.push_back({percent, cmc(in, 200), oms(in, 200)});
    }
  }
  return rows;
}

}  // namespace cmotion

// cmotion repair: a clip of a person with missing or damaged frames + a
// reference motion (a folder of masks) -> every frame of the clip, the
// missing ones filled. Flags -> ClipRepairOptions -> RepairClip -> the
// frames and run.json (RepairReport::ToJson).
#include <chrono>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/exe/reference_input.h"
#include "cmotion/exe/repair_flags.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/frame_output.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/pipeline/repair_clip.h"

namespace cmotion {
namespace {

// What the flags hold besides the options they write directly.
struct RepairArgs {
  std::string video, masks, missing, reference, output, method = "paper", person;
  ClipRepairOptions options;
  ReferenceFlags ref_flags;
  RepairFlags flags;
  double fps = 0;
  bool quiet = false, force = false, whole = false;
};

// The clip, the frames to repair, the reference and the person.
void AddInputFlags(CLI::App& app, RepairArgs* a) {
  app.add_option("--video", a->video,
                 "the clip: a frame folder (frame_NNNN.png; a number absent from it is a missing "
                 "frame) or a video file")
      ->required();
  app.add_option("--masks", a->masks,
                 "folder of the person's masks (mask_NNNN.png); default: the clip folder's own, "
                 "else extracted against the clip's median background (static camera)");
  app.add_option("--missing", a->missing,
                 "frames to repair: A-B[,C-D...] (inclusive, 0-based; replaced even when a file "
                 "exists), or auto (absent, blank or near-black frames, and silhouettes missing "
                 "or abnormal against their neighbours)")
      ->required();
  app.add_option("--reference", a->reference,
                 "folder of the reference motion's masks (and its frames, whose colours help "
                 "match them), a video file or folder of frames whose person is extracted and "
                 "tracked first, or self: the person's own motion in the runs of good frames "
                 "either side of each gap")
      ->required();
  AddReferenceFlags(app, &a->ref_flags);
  app.add_option("--person", a->person,
                 "X,Y: a point on the person to repair in frame --person-frame, for a clip of "
                 "several people without masks (everyone is tracked against the clip's median and "
                 "that person's track is repaired); default: each frame's largest foreground "
                 "region");
  app.add_option("--person-id", a->options.person_id,
                 "the person to repair by track id (the ids of `cmotion silhouettes --all "
                 "--method median` on the clip)");
  app.add_option("--person-frame", a->options.person_frame,
                 "the frame --person points into (default: the one before the first gap named, "
                 "else 0)")
      ->check(CLI::NonNegativeNumber);
}

// The method and its parameters, the output and how it is made.
void AddRepairAndOutputFlags(CLI::App& app, RepairArgs* a) {
  app.add_option("--output", a->output, "output folder, or a .mp4/.avi/.gif file")->required();
  app.add_option("--method", a->method,
                 "paper (eq. 16 span search, synthesis from both ends), hold, linear "
                 "(corresponded contours interpolated, same renderer), flow (frames "
                 "interpolated along DIS optical flow), xu2008 (reference templates "
                 "rearranged by shape distance) or ding2007 (postures interpolated in an "
                 "LLE embedding)")
      ->capture_default_str()
      ->check(CLI::IsMember(RepairMethodNames()));
  AddRepairFlags(app, &a->options.repair, &a->flags);
  app.add_flag("--replace-whole", a->whole,
               "replace a damaged frame (one present but named missing, or found so) whole; by "
               "default only the person and where its own silhouette lay are replaced, the frame "
               "kept as it is elsewhere");
  app.add_option("--fps", a->fps, "frame rate of a video output (0: the clip's, or 25)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 240.0));
  app.add_flag("--force", a->force, kForceHelp);
  app.add_option("--threads", a->options.repair.threads,
                 "threads describing the frames, reading the clip ahead, repairing gaps side by "
                 "side and writing a folder's PNGs (0: every core); the output is the same for "
                 "any count")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  app.add_flag("--quiet,-q", a->quiet, "no progress bar");
}

// After parsing: the flags into the options; InputError for flags that do
// not go together.
void ApplyArgs(RepairArgs* a) {
  ClipRepairOptions& options = a->options;
  ApplyRepairFlags(a->flags, &options.repair);
  if (!a->person.empty()) options.person_seed = ParsePoint(a->person, "--person");
  if (!a->person.empty() && options.person_id >= 0)
    throw InputError("--person", "give --person or --person-id, not both");
  if (options.person_frame >= 0 && a->person.empty())
    throw InputError("--person-frame", "goes with --person");
  options.keep_damaged_background = !a->whole;
  options.missing = a->missing;
  options.masks = a->masks;
  options.repair.method = RepairMethodByName(a->method);
  const ReferenceFlags& rf = a->ref_flags;
  if (a->reference == "self" && (!rf.range.empty() || !rf.track.empty() || rf.track_id >= 0))
    throw InputError("--reference", "self takes no --reference-range, --track or --track-id");
}

void CheckPersonSeed(const ClipRepairOptions& options, const ClipSource& clip) {
  if (options.person_seed.x >= 0 &&
      !options.person_seed.inside(cv::Rect(cv::Point(), clip.size()))) {
    throw InputError("--person", "point is outside the " + std::to_string(clip.size().width) + "x" +
                                     std::to_string(clip.size().height) + " frames");
  }
}

// The warning of several people, the person tracked, and the summary line.
void PrintSummary(const RepairReport& report, bool quiet, const std::string& output) {
  if (!report.several_people_at.empty()) {
    std::string at;
    for (std::size_t k = 0; k < report.several_people_at.size() && k < 6; ++k)
      at += (k ? ", " : "") + std::to_string(report.several_people_at[k]);
    if (report.several_people_at.size() > 6) at += ", ...";
    std::cerr << "cmotion repair: warning: the clip shows more than one person beside the gaps "
                 "(frames "
              << at
              << "): each frame's largest is taken, which may not be the same person either side; "
                 "name the person with --person X,Y or --person-id N\n";
  }
  if (!quiet && report.person_track >= 0) {
    std::cerr << "cmotion repair: the person is track " << report.person_track << " ("
              << report.person_why << "), frames " << report.person_first << "-"
              << report.person_last << ", of " << report.people << " tracked\n";
  }
  if (!quiet) {
    std::cerr << "cmotion repair: " << report.missing.size() << " frames in " << report.gaps.size()
              << " gaps repaired, " << report.frames << " frames in " << report.seconds << " s -> "
              << output << "\n";
  }
}

}  // namespace

int RunRepair(int argc, char** argv) {
  CLI::App app(
      "Repair the missing or damaged frames of a person in a clip with a reference motion "
      "performed by someone else (the paper's motion repairing, eq. 16). The output holds every "
      "frame of the clip: the good ones as they were, the missing ones filled.",
      "cmotion repair");
  RepairArgs a;
  AddInputFlags(app, &a);
  AddRepairAndOutputFlags(app, &a);
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  ApplyArgs(&a);
  const ClipRepairOptions& options = a.options;
  const bool self = a.reference == "self";
  const std::vector<std::filesystem::path> inputs = {a.video, a.masks,
                                                     self ? std::string() : a.reference};
  if (IsVideoPath(a.output))
    CheckOutputFile(a.output, inputs, a.force);
  else
    CheckOutputFolder(a.output, inputs, a.force);

  const auto start = std::chrono::steady_clock::now();
  const ClipSource clip(a.video, ThreadCount(options.repair.threads) > 1);
  CheckPersonSeed(options, clip);
  std::optional<RepairReference> ref_motion;
  nlohmann::json reference_info = {{"from", "self"}};
  if (!self) {
    const ReferenceMotion ref = LoadReference(a.reference, a.ref_flags, ColourFrames::kNow, a.quiet,
                                              options.repair.threads);
    reference_info = ref.info;
    ref_motion.emplace(ref.masks.FullAll(), ref.images, options.repair.points);
  }

  // A folder's PNGs encoded on every core beside the repair.
  FrameOutput out(a.output, inputs, a.force, a.fps > 0 ? a.fps : clip.fps(),
                  options.repair.threads);
  Progress bar("repair", clip.frames(), a.quiet);
  RepairReport report = RepairClip(
      clip, ref_motion ? &*ref_motion : nullptr, options,
      [&](int index, const cv::Mat& frame, const cv::Mat& mask, bool) {
        out.Write(index, frame, mask);
      },
      [&bar](int done, int) { bar.Update(done); });
  out.Flush();
  bar.Finish();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.reference = a.reference;
  report.reference_source = reference_info.dump();
  out.Finish(report.ToJson().dump(1) + "\n");
  PrintSummary(report, a.quiet, a.output);
  return 0;
}

}  // namespace cmotion

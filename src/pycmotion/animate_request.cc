#include "animate_request.h"

#include <regex>

#include <CLI/CLI.hpp>

#include "cmotion/core/error.h"
#include "cmotion/io/image_io.h"
#include "cmotion/segment/photo_person.h"
#include "flags.h"

namespace cmotion::py_module {
namespace {

// The declarations of RunAnimate's flags (exe/animate_command.cc) that are
// options of the module, without their help texts.
void AddAnimateFlags(CLI::App& app, AnimateRequest* r, std::string* start, bool* flags) {
  AnimateOptions& o = r->options;
  app.add_option("--bbox", r->bbox);
  AddReferenceFlags(app, &r->reference);
  app.add_option("--background", r->background);
  app.add_option("--points", o.points);
  app.add_flag("--manifold", flags[0]);
  app.add_option("--synthesis", r->synthesis)->check(CLI::IsMember(SynthesisNames()));
  app.add_option("--segment-window", o.synthesis.window)->check(CLI::Range(1, 1000));
  app.add_option("--anchor-weight", o.synthesis.anchor_weight)->check(CLI::PositiveNumber);
  app.add_flag("--no-segment-scale", flags[1]);
  app.add_option("--trajectories", r->chain)->check(CLI::IsMember({"anchored", "own", "tracked"}));
  app.add_option("--trajectory-smoothing", o.trajectory_smoothing)->check(CLI::Range(0.0, 100.0));
  app.add_option("--width-turn", o.synthesis.width_turn)->check(CLI::Range(0.0, 1.0));
  app.add_option("--reference-colours", o.reference_colour_weight)->check(CLI::Range(0.0, 100.0));
  app.add_flag("--mesh-overlay", o.mesh_overlay);
  app.add_flag("--no-carve", flags[2]);
  app.add_flag("--no-fill-holes", flags[3]);
  app.add_option("--canvas", r->canvas);
  app.add_flag("--carve-absolute", flags[4]);
  app.add_option("--carve-width-gain", o.carve_width_gain)->check(CLI::Range(0.0, 10.0));
  app.add_option("--perspective", r->perspective)->check(CLI::IsMember({"auto", "off"}));
  app.add_option("--perspective-min-change", o.perspective_options.min_change)
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--start", *start);
  app.add_option("--travel", o.travel)->check(CLI::Range(0.0, 10.0));
  app.add_option("--speed", o.speed)->check(CLI::Range(0.05, 20.0));
  app.add_option("--frames", o.frames)->check(CLI::Range(0, 100000));
  app.add_flag("--no-loop", flags[5]);
  app.add_option("--threads", o.threads)->check(CLI::Range(0, 256));
}

int ParseStart(const std::string& start) {
  if (start == "auto") return -1;
  try {
    std::size_t used = 0;
    const int frame = std::stoi(start, &used);
    if (used != start.size() || frame < 0) throw std::invalid_argument("");
    return frame;
  } catch (const std::exception&) {
    throw InputError("--start", "expected a frame number or auto, got '" + start + "'");
  }
}

void ApplyBackground(const std::string& background, AnimateOptions* o) {
  static const std::regex kColour(R"(#([0-9a-fA-F]{2})([0-9a-fA-F]{2})([0-9a-fA-F]{2}))");
  std::smatch cm;
  if (background == "inpaint")
    o->background = BackgroundMode::kInpaint;
  else if (background == "smooth")
    o->background = BackgroundMode::kSmooth;
  else if (background == "transparent")
    o->background = BackgroundMode::kTransparent;
  else if (background == "original")
    o->background = BackgroundMode::kOriginal;
  else if (std::regex_match(background, cm, kColour)) {
    o->background = BackgroundMode::kColour;
    o->colour = cv::Scalar(std::stoi(cm[3], nullptr, 16), std::stoi(cm[2], nullptr, 16),
                           std::stoi(cm[1], nullptr, 16));
  } else {
    throw InputError("--background", "expected inpaint, smooth, transparent, original or #RRGGBB");
  }
}

}  // namespace

AnimateRequest ParseAnimateFlags(const py::dict& given, const std::vector<std::string>& skip) {
  AnimateRequest r;
  std::string start = "0";
  bool flags[6] = {false, false, false, false, false, false};
  CLI::App app("", "cmotion animate");
  AddAnimateFlags(app, &r, &start, flags);
  ParseFlagWords(app, FlagWords(given, {skip.begin(), skip.end()}));
  AnimateOptions& o = r.options;
  o.use_manifold = flags[0];
  o.synthesis.scale = !flags[1];
  o.carve = !flags[2];
  o.carve_fill_holes = !flags[3];
  o.carve_from_start = !flags[4];
  o.loop = !flags[5];
  o.synthesis.method = SynthesisByName(r.synthesis);
  if (r.canvas != "photo" && r.canvas != "fit")
    throw InputError("--canvas", "expected photo or fit, got '" + r.canvas + "'");
  o.canvas_fit = r.canvas == "fit";
  o.perspective = r.perspective == "auto";
  o.chain = r.chain == "anchored" ? ChainMode::kAnchored
            : r.chain == "own"    ? ChainMode::kOwnSamples
                                  : ChainMode::kTracked;
  o.start = ParseStart(start);
  if (o.points < 8 || o.points > 5000) throw InputError("--points", "must be 8..5000");
  ApplyBackground(r.background, &o);
  return r;
}

cv::Mat PhotoPersonMask(const cv::Mat& image, const std::string& image_name, const cv::Mat& mask,
                        const std::string& bbox, nlohmann::json* how) {
  if (!mask.empty()) {
    CheckSameSize(mask, image.size(), "mask");
    *how = {{"from", "mask"}};
    return mask;
  }
  const cv::Mat bgr = AsBgr(image);
  if (!bbox.empty()) {
    static const std::regex kBox(R"((\d+),(\d+),(\d+),(\d+))");
    std::smatch m;
    if (!std::regex_match(bbox, m, kBox)) throw InputError("--bbox", "expected X,Y,W,H");
    const cv::Rect r(std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4]));
    if (r.width < 8 || r.height < 8 || (r & cv::Rect(0, 0, image.cols, image.rows)) != r)
      throw InputError("--bbox", "must lie inside the image and be at least 8x8");
    const PersonCut cut = CutPerson(bgr, r);
    if (cut.mask.empty())
      throw InputError("--bbox", cut.problem +
                                     "; draw the box around the whole person with a margin of "
                                     "background, or give --mask");
    *how = {{"from", "bbox"},
            {"box", {r.x, r.y, r.width, r.height}},
            {"grabcut_iterations", cut.iterations},
            {"box_share", cut.box_share}};
    return cut.mask;
  }
  if (image.channels() == 4) {
    *how = {{"from", "alpha"}};
    return MaskFromImage(image);
  }
  const std::vector<PersonDetection> people = DetectPeople(bgr);
  if (people.empty())
    throw InputError(image_name,
                     "nobody found (HOG people, full-body, upper-body and face detectors); give "
                     "--bbox X,Y,W,H around the person, or --mask");
  std::string problems;
  for (const PersonDetection& p : people) {  // the largest whose cut-out is plausible
    const PersonCut cut = CutPerson(bgr, p.box);
    if (cut.mask.empty()) {
      problems += (problems.empty() ? "" : "; ") + p.detector + ": " + cut.problem;
      continue;
    }
    nlohmann::json found = nlohmann::json::array();
    for (const PersonDetection& q : people)
      found.push_back(
          {{"detector", q.detector}, {"box", {q.box.x, q.box.y, q.box.width, q.box.height}}});
    *how = {{"from", "detected"},
            {"detector", p.detector},
            {"box", {p.box.x, p.box.y, p.box.width, p.box.height}},
            {"people_found", people.size()},
            {"found", found},
            {"grabcut_iterations", cut.iterations},
            {"box_share", cut.box_share}};
    return cut.mask;
  }
  throw InputError(image_name, "found " + std::to_string(people.size()) +
                                   " people but could not cut one out (" + problems +
                                   "); give --bbox X,Y,W,H around the person, or --mask");
}

}  // namespace cmotion::py_module

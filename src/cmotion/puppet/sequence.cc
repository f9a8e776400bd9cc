#include "cmotion/puppet/sequence.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"

namespace cmotion::puppet {
namespace {

using Vec2 = Eigen::Vector2d;

// Root of `body` at frame t by ground contact: travel along x, soles on the
// ground line, plus the motion's lift.
Vec2 GroundedRoot(const Body& body, const MotionSpec& motion, const SequenceOptions& o, double t) {
  const double S = o.StaturePx(body);
  const double phase = o.timing.PhaseAt(t);
  const JointAngles q = EvaluateMotion(motion, phase);
  const double leg = (body.upper_leg + body.lower_leg) * S;
  const double cycles = o.timing.speed * t / o.timing.period_frames;
  const double start_x = o.start_x >= 0                ? o.start_x
                         : motion.travel_per_cycle > 0 ? 0.22 * o.render.size.width
                                                       : 0.5 * o.render.size.width;
  const double x = start_x + o.timing.travel * motion.travel_per_cycle * leg * cycles;
  const Pose probe = BuildPose(body, motion.view, q, Vec2(x, 0), S);
  const double ground = o.ground_y > 0 ? o.ground_y : 0.95 * o.render.size.height;
  const double y = ground - probe.LowestY() - MotionLift(motion, phase) * S;
  return {x, y};
}

nlohmann::json Xy(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }

nlohmann::json BodyJson(const Body& b) {
  return {{"name", b.name},
          {"stature", b.stature},
          {"ankle_height", b.ankle_height},
          {"lower_leg", b.lower_leg},
          {"upper_leg", b.upper_leg},
          {"torso", b.torso},
          {"neck", b.neck},
          {"head", b.head},
          {"upper_arm", b.upper_arm},
          {"lower_arm", b.lower_arm},
          {"shoulder_half_width", b.shoulder_half_width},
          {"hip_half_width", b.hip_half_width},
          {"chest_radius", b.chest_radius},
          {"waist_radius", b.waist_radius},
          {"pelvis_radius", b.pelvis_radius},
          {"neck_radius", b.neck_radius},
          {"upper_arm_radius", b.upper_arm_radius},
          {"lower_arm_radius", b.lower_arm_radius},
          {"hand_radius", b.hand_radius},
          {"upper_leg_radius", b.upper_leg_radius},
          {"lower_leg_radius", b.lower_leg_radius},
          {"foot_length", b.foot_length},
          {"foot_radius", b.foot_radius}};
}

nlohmann::json AnglesJson(const JointAngles& q) {
  auto pair = [](const std::array<double, 2>& v) { return nlohmann::json::array({v[0], v[1]}); };
  return {{"lean", q.lean},         {"neck", q.neck},     {"shoulder", pair(q.shoulder)},
          {"elbow", pair(q.elbow)}, {"hip", pair(q.hip)}, {"knee", pair(q.knee)},
          {"ankle", pair(q.ankle)}};
}

}  // namespace

void SequenceOptions::Check() const {
  body.Check();
  if (root_from) root_from->Check();
  timing.Check();
  render.Check();
  CMOTION_CHECK(frames >= 1 && frames <= 100000) << "SequenceOptions.frames = " << frames;
  CMOTION_CHECK(adult_stature_px >= 0) << "SequenceOptions.adult_stature_px";
  CMOTION_CHECK(ground_y >= 0) << "SequenceOptions.ground_y";
}

double SequenceOptions::StaturePx(const Body& b) const {
  const double adult = adult_stature_px > 0 ? adult_stature_px : 0.66 * render.size.height;
  return adult * b.stature;
}

Sequence GenerateSequence(const SequenceOptions& options) {
  options.Check();
  Sequence seq;
  seq.motion = MotionByName(options.motion);
  const double S = options.StaturePx(options.body);
  const Vec2 own_start = GroundedRoot(options.body, seq.motion, options, 0);
  Vec2 donor_start = own_start;
  double donor_scale = 1;
  if (options.root_from) {
    donor_start = GroundedRoot(*options.root_from, seq.motion, options, 0);
    donor_scale = options.body.stature / options.root_from->stature;
  }
  for (int t = 0; t < options.frames; ++t) {
    const JointAngles q = EvaluateMotion(seq.motion, options.timing.PhaseAt(t));
    Vec2 root;
    if (options.root_from) {
      const Vec2 donor = GroundedRoot(*options.root_from, seq.motion, options, t);
      root = own_start + donor_scale * (donor - donor_start);
    } else {
      root = GroundedRoot(options.body, seq.motion, options, t);
    }
    seq.angles.push_back(q);
    seq.poses.push_back(BuildPose(options.body, seq.motion.view, q, root, S));
  }
  return seq;
}

nlohmann::json SequenceMeta(const Sequence& sequence, const SequenceOptions& o) {
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t t = 0; t < sequence.poses.size(); ++t) {
    const Pose& pose = sequence.poses[t];
    nlohmann::json joints = nlohmann::json::object();
    for (const auto& [name, p] : pose.joints) joints[name] = Xy(p);
    nlohmann::json parts = nlohmann::json::object();
    for (int k = 0; k < kPartCount; ++k) {
      const Capsule& c = pose.parts[k];
      parts[PartName(k)] = {{"a", Xy(c.a)}, {"b", Xy(c.b)}, {"ra", c.ra}, {"rb", c.rb}};
    }
    frames.push_back({{"index", static_cast<int>(t)},
                      {"phase", o.timing.PhaseAt(static_cast<double>(t))},
                      {"root", Xy(pose.root)},
                      {"joints", joints},
                      {"parts", parts},
                      {"angles", AnglesJson(sequence.angles[t])}});
  }
  nlohmann::json order = nlohmann::json::array();
  if (!sequence.poses.empty()) {
    for (int part : sequence.poses.front().back_to_front) order.push_back(PartName(part));
  }
  return {{"format", "cmotion-puppet/1"},
          {"motion", sequence.motion.name},
          {"view", sequence.motion.view == View::kSide ? "side" : "front"},
          {"timing",
           {{"period_frames", o.timing.period_frames},
            {"speed", o.timing.speed},
            {"phase", o.timing.phase},
            {"travel", o.timing.travel}}},
          {"body", BodyJson(o.body)},
          {"root_from", o.root_from ? nlohmann::json(o.root_from->name) : nlohmann::json()},
          {"stature_px", o.StaturePx(o.body)},
          {"size", {o.render.size.width, o.render.size.height}},
          {"back_to_front", order},
          {"frames", frames}};
}

void ValidateSequenceMeta(const nlohmann::json& meta, const std::string& source) {
  auto fail = [&source](const std::string& what) { throw InputError(source, what); };
  auto require = [&](const nlohmann::json& obj, const char* key, nlohmann::json::value_t type,
                     const std::string& where) {
    if (!obj.is_object() || !obj.contains(key)) fail(where + ": missing '" + key + "'");
    const auto& v = obj.at(key);
    bool ok = v.type() == type;
    if (type == nlohmann::json::value_t::number_float) ok = v.is_number();
    if (type == nlohmann::json::value_t::number_integer) ok = v.is_number_integer();
    if (!ok) fail(where + ": '" + key + "' has the wrong type");
    return v;
  };
  using vt = nlohmann::json::value_t;
  auto require_xy = [&](const nlohmann::json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      fail(where + ": expected [x, y]");
    }
  };
  if (!meta.is_object()) fail("is not a JSON object");
  if (require(meta, "format", vt::string, "meta") != "cmotion-puppet/1") {
    fail("unknown format " + meta["format"].dump());
  }
  MotionByName(require(meta, "motion", vt::string, "meta").get<std::string>());
  require(meta, "view", vt::string, "meta");
  require(meta, "timing", vt::object, "meta");
  const auto& body = require(meta, "body", vt::object, "meta");
  const nlohmann::json body_fields = BodyJson(Body{});
  for (const auto& [key, value] : body_fields.items()) {
    if (!body.contains(key)) fail("body: missing '" + key + "'");
    if (key != "name" && !body[key].is_number()) fail("body: '" + key + "' is not a number");
  }
  require(meta, "stature_px", vt::number_float, "meta");
  const auto& size = require(meta, "size", vt::array, "meta");
  if (size.size() != 2 || !size[0].is_number_integer() || !size[1].is_number_integer()) {
    fail("size: expected [width, height]");
  }
  const auto& frames = require(meta, "frames", vt::array, "meta");
  if (frames.empty()) fail("frames: empty");
  for (std::size_t t = 0; t < frames.size(); ++t) {
    const std::string where = "frames[" + std::to_string(t) + "]";
    const auto& f = frames[t];
    if (require(f, "index", vt::number_integer, where).get<long>() != static_cast<long>(t)) {
      fail(where + ": index is not " + std::to_string(t));
    }
    require_xy(require(f, "root", vt::array, where), where + ".root");
    const auto& joints = require(f, "joints", vt::object, where);
    for (const char* j : {"pelvis", "neck_base", "head", "shoulder_0", "elbow_0", "wrist_0",
                          "hip_0", "knee_0", "ankle_0", "toe_0", "shoulder_1", "elbow_1", "wrist_1",
                          "hip_1", "knee_1", "ankle_1", "toe_1"}) {
      if (!joints.contains(j)) fail(where + ".joints: missing '" + j + "'");
      require_xy(joints[j], where + ".joints." + j);
    }
    const auto& parts = require(f, "parts", vt::object, where);
    if (parts.size() != kPartCount) fail(where + ".parts: expected 16 parts");
    require(f, "angles", vt::object, where);
  }
}

RenderedSequence RenderSequence(const SequenceOptions& options, bool bgr) {
  const Sequence sequence = GenerateSequence(options);
  RenderedSequence out;
  out.images.resize(sequence.poses.size());
  out.masks.resize(sequence.poses.size());
  out.parts.resize(sequence.poses.size());
  for (std::size_t t = 0; t < sequence.poses.size(); ++t) {
    RenderPose(sequence.poses[t], options.render, &out.images[t], &out.masks[t], &out.parts[t]);
    if (bgr && out.images[t].channels() == 4) {
      cv::cvtColor(out.images[t], out.images[t], cv::COLOR_BGRA2BGR);
    }
  }
  return out;
}

std::string PartsName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "parts_%04d.png", index);
  return buf;
}

void WriteSequenceFolder(const Sequence& sequence, const SequenceOptions& options,
                         const std::filesystem::path& output, bool force) {
  OutputFolder out(output, {}, force);
  cv::Mat image, mask, parts;
  for (std::size_t t = 0; t < sequence.poses.size(); ++t) {
    RenderPose(sequence.poses[t], options.render, &image, &mask, &parts);
    WritePng(out / FrameName(static_cast<int>(t)), image);
    WritePng(out / MaskName(static_cast<int>(t)), mask);
    WritePng(out / PartsName(static_cast<int>(t)), parts);
  }
  const std::string text = SequenceMeta(sequence, options).dump(1) + "\n";
  WriteFileAtomically(out / "meta.json", text.data(), text.size());
  out.Commit();
}

}  // namespace cmotion::puppet

// cmotion.correspond (Fig. 4's matching), cmotion.manifold (Fig. 5's
// embedding) and cmotion.evaluate (`cmotion eval`'s scores) on arrays.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bindings.h"
#include "cmotion/contour/contour.h"
#include "cmotion/core/error.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/io/image_io.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/trajectories.h"
#include "inputs.h"

namespace cmotion::py_module {
namespace {

void CheckPoints(int points) {
  if (points < 8 || points > 5000) throw InputError("--points", "must be 8..5000");
}

// As `cmotion correspond A B --json` (with --colours when both frames are given).
py::dict CorrespondMasks(const py::handle& a_value, const py::handle& b_value, int points,
                         const py::handle& frame_a_value, const py::handle& frame_b_value) {
  CheckPoints(points);
  const cv::Mat mask_a = MaskArg(a_value, "mask_a"), mask_b = MaskArg(b_value, "mask_b");
  const bool colours = !frame_a_value.is_none() || !frame_b_value.is_none();
  if (colours && (frame_a_value.is_none() || frame_b_value.is_none()))
    throw InputError("--colours", "give both frames or neither");
  cv::Mat frame_a, frame_b;
  if (colours) {
    frame_a = ImageArg(frame_a_value, "frame_a"), frame_b = ImageArg(frame_b_value, "frame_b");
    CheckSameSize(mask_a, frame_a.size(), "mask_a");
    CheckSameSize(mask_b, frame_b.size(), "mask_b");
  }
  Contour a, b;
  Correspondence c;
  {
    py::gil_scoped_release release;
    ContourOptions contour_options;
    contour_options.points = points;
    a = ExtractContour(mask_a, contour_options, "mask_a");
    b = ExtractContour(mask_b, contour_options, "mask_b");
    DescribedContour da = Describe(a), db = Describe(b);
    if (colours) {
      da.appearance = ContourAppearance(a, frame_a);
      db.appearance = ContourAppearance(b, frame_b);
    }
    c = Correspond(da, db);
  }
  std::vector<int> errors, swapped;
  for (int i = 0; i < a.cols(); ++i) {
    if (c.error_match[i]) errors.push_back(i);
    if (c.swapped[i]) swapped.push_back(i);
  }
  py::dict out;
  out["contour_a"] = PointsArray(a);
  out["contour_b"] = PointsArray(b);
  out["targets"] = PointsArray(c.target_points);
  out["target_arc"] = MatrixArray(c.target_arc);
  out["assignment"] = py::array_t<int>(c.assignment.size(), c.assignment.data());
  out["corrected"] = py::array_t<int>(c.corrected.size(), c.corrected.data());
  out["error_matches"] = py::array_t<int>(errors.size(), errors.data());
  out["swapped"] = py::array_t<int>(swapped.size(), swapped.data());
  return out;
}

// As `cmotion manifold --json`: the masks' trajectories (chained on their
// own samples), their OLPP embedding and the back-projected postures.
py::dict Manifold(const py::handle& masks_value, int points, int dims, const std::string& feature) {
  CheckPoints(points);
  if (dims < 1 || dims > 64) throw InputError("--dims", "must be 1..64");
  if (feature != "window" && feature != "literal")
    throw InputError("--feature", "expected window or literal, got '" + feature + "'");
  const std::vector<cv::Mat> masks = ImagesFromSequence(masks_value, "masks", true);
  if (masks.size() < 2) throw InputError("masks", "needs at least two masks");
  std::optional<ContourManifold> manifold;
  std::vector<Points2> traj;
  {
    py::gil_scoped_release release;
    ContourOptions co;
    co.points = points;
    std::vector<Contour> contours;
    for (std::size_t k = 0; k < masks.size(); ++k)
      contours.push_back(ExtractContour(masks[k], co, "masks[" + std::to_string(k) + "]"));
    traj = ChainTrajectories(contours, {}, ChainMode::kOwnSamples);
    ContourManifoldOptions mo;
    mo.dims = dims;
    mo.feature = feature == "literal" ? FeatureMap::kLiteral : FeatureMap::kWindow;
    manifold.emplace(traj, mo);
  }
  const auto stack = [](const std::vector<Points2>& frames) {
    py::array_t<double> a(
        std::vector<py::ssize_t>{static_cast<py::ssize_t>(frames.size()), frames[0].cols(), 2});
    auto at = a.mutable_unchecked<3>();
    for (std::size_t t = 0; t < frames.size(); ++t)
      for (Eigen::Index i = 0; i < frames[t].cols(); ++i)
        at(t, i, 0) = frames[t](0, i), at(t, i, 1) = frames[t](1, i);
    return a;
  };
  py::dict out;
  out["frames"] = manifold->frames();
  out["points"] = manifold->points();
  out["kappa"] = manifold->kappa();
  out["objective"] = MatrixArray(manifold->olpp().objective);
  out["embedding"] = MatrixArray(manifold->embedding());
  out["trajectories"] = stack(traj);
  out["back_projected"] = stack(manifold->back_projected());
  return out;
}

py::dict ScoresDict(const MaskScores& s) {
  py::dict d;
  d["iou"] = s.iou, d["dice"] = s.dice, d["accuracy"] = s.accuracy;
  d["boundary_f"] = s.boundary_f, d["truth_area"] = s.truth_area, d["pred_area"] = s.pred_area;
  return d;
}

// As `cmotion eval --json`: per frame and mean scores of `pred` against
// `truth` (and the texture error where both frames are given), the frames
// numbered from 0.
py::dict Evaluate(const py::handle& pred_value, const py::handle& truth_value,
                  const py::handle& pred_frames_value, const py::handle& truth_frames_value,
                  double tolerance) {
  if (!(tolerance >= 0 && tolerance < 1000)) throw InputError("--tolerance", "must be >= 0");
  const std::vector<cv::Mat> pred = ImagesFromSequence(pred_value, "pred_masks", true);
  const std::vector<cv::Mat> truth = ImagesFromSequence(truth_value, "truth_masks", true);
  if (pred.size() != truth.size()) throw InputError("pred_masks", "expected one per truth mask");
  if (truth.empty()) throw InputError("truth_masks", "has no frame to score");
  std::vector<cv::Mat> pred_frames, truth_frames;
  if (!pred_frames_value.is_none() && !truth_frames_value.is_none()) {
    pred_frames = ImagesFromSequence(pred_frames_value, "pred_frames", false);
    truth_frames = ImagesFromSequence(truth_frames_value, "truth_frames", false);
    if (pred_frames.size() != pred.size() || truth_frames.size() != truth.size())
      throw InputError("pred_frames", "expected one frame per mask");
  }
  std::vector<FrameEvaluation> frames(truth.size());
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const std::string where = "pred_masks[" + std::to_string(k) + "]";
      CheckSameSize(pred[k], truth[k].size(), where);
      frames[k].index = static_cast<int>(k);
      frames[k].scores = CompareMasks(pred[k], truth[k], tolerance);
      if (pred_frames.empty()) continue;
      CheckSameSize(pred_frames[k], truth_frames[k].size(), where);
      frames[k].texture_error = TextureError(pred_frames[k], truth_frames[k], pred[k], truth[k]);
    }
  }
  // The mean as EvaluateFolders takes it: scores averaged, areas summed,
  // the texture error averaged over the frames that have one.
  MaskScores mean;
  double texture_sum = 0;
  int texture_count = 0, worst = 0;
  py::list per_frame;
  for (const FrameEvaluation& f : frames) {
    mean.iou += f.scores.iou, mean.dice += f.scores.dice, mean.accuracy += f.scores.accuracy;
    mean.boundary_f += f.scores.boundary_f;
    mean.truth_area += f.scores.truth_area, mean.pred_area += f.scores.pred_area;
    if (f.texture_error) texture_sum += *f.texture_error, ++texture_count;
    if (f.scores.iou < frames[worst].scores.iou) worst = f.index;
    py::dict d = ScoresDict(f.scores);
    d["index"] = f.index;
    d["texture_error"] = f.texture_error ? py::cast(*f.texture_error) : py::none();
    per_frame.append(d);
  }
  const double n = static_cast<double>(frames.size());
  mean.iou /= n, mean.dice /= n, mean.accuracy /= n, mean.boundary_f /= n;
  py::dict mean_dict = ScoresDict(mean);
  mean_dict["texture_error"] = texture_count ? py::cast(texture_sum / texture_count) : py::none();
  py::dict worst_dict;
  worst_dict["index"] = worst, worst_dict["iou"] = frames[worst].scores.iou;
  py::dict out;
  out["frames"] = per_frame, out["mean"] = mean_dict, out["worst"] = worst_dict;
  return out;
}

}  // namespace

void BindAnalysis(py::module_& m) {
  m.def("correspond", &CorrespondMasks, py::arg("mask_a"), py::arg("mask_b"),
        py::arg("points") = 200, py::arg("frame_a") = py::none(), py::arg("frame_b") = py::none());
  m.def("manifold", &Manifold, py::arg("masks"), py::arg("points") = 200, py::arg("dims") = 6,
        py::arg("feature") = "window");
  m.def("evaluate", &Evaluate, py::arg("pred_masks"), py::arg("truth_masks"),
        py::arg("pred_frames") = py::none(), py::arg("truth_frames") = py::none(),
        py::arg("tolerance") = 2.0);
}

}  // namespace cmotion::py_module

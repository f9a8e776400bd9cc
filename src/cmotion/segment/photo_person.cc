#include "cmotion/segment/photo_person.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion {
namespace {

cv::Rect Scaled(const cv::Rect& r, double s) {
  return cv::Rect(static_cast<int>(std::lround(r.x * s)), static_cast<int>(std::lround(r.y * s)),
                  static_cast<int>(std::lround(r.width * s)),
                  static_cast<int>(std::lround(r.height * s)));
}

// The body's box from a part of it, by the proportions of an upright adult:
// the face is about an eighth of the height (the body reaching 7.5 faces
// below the face's top), the head and shoulders of the upper-body cascade
// about a third; the width allows for arms held out.
cv::Rect BodyFromFace(const cv::Rect& f) {
  const double cx = f.x + f.width / 2.0;
  const double w = 4.0 * f.width, h = 7.8 * f.height;
  return cv::Rect(static_cast<int>(cx - w / 2), static_cast<int>(f.y - 0.4 * f.height),
                  static_cast<int>(w), static_cast<int>(h));
}

cv::Rect BodyFromUpper(const cv::Rect& u) {
  const double cx = u.x + u.width / 2.0;
  const double w = 1.6 * u.width, h = 3.3 * u.height;
  return cv::Rect(static_cast<int>(cx - w / 2), u.y, static_cast<int>(w), static_cast<int>(h));
}

// How much of `a` lies inside `b`.
double Inside(const cv::Rect& a, const cv::Rect& b) {
  return a.area() > 0 ? static_cast<double>((a & b).area()) / a.area() : 0;
}

cv::CascadeClassifier LoadCascade(const std::filesystem::path& folder, const std::string& name) {
  const std::filesystem::path file = folder / name;
  cv::CascadeClassifier c;
  if (!std::filesystem::exists(file) || !c.load(file.string())) {
    throw InputError("--cascades", "cannot read " + file.string() +
                                       " (Debian's opencv-data package installs it)");
  }
  return c;
}

}  // namespace

std::filesystem::path DefaultCascadeFolder() { return "/usr/share/opencv4/haarcascades"; }

void DetectOptions::Check() const {
  CMOTION_CHECK_GE(max_side, 64) << "DetectOptions.max_side";
  for (const std::string& d : detectors) {
    CMOTION_CHECK(d == "hog" || d == "fullbody" || d == "upperbody" || d == "face")
        << "DetectOptions: unknown detector " << d;
  }
}

std::vector<PersonDetection> DetectPeople(const cv::Mat& bgr, const DetectOptions& options) {
  options.Check();
  CMOTION_CHECK(bgr.type() == CV_8UC3 && !bgr.empty());
  // Working scale: the longer side at most max_side, and at least 256 pixels
  // of height (a person filling the photo then spans HOG's 128-pixel window
  // twice over).
  double s = std::min(1.0, static_cast<double>(options.max_side) / std::max(bgr.cols, bgr.rows));
  if (bgr.rows * s < 256) s = 256.0 / bgr.rows;
  cv::Mat work, gray;
  cv::resize(bgr, work, cv::Size(), s, s, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::cvtColor(work, gray, cv::COLOR_BGR2GRAY);
  cv::equalizeHist(gray, gray);
  const cv::Rect photo(0, 0, bgr.cols, bgr.rows);
  std::vector<PersonDetection> out;
  const auto add = [&](const cv::Rect& body_work, const cv::Rect& found_work,
                       const std::string& detector) {
    const cv::Rect body = Scaled(body_work, 1 / s) & photo;
    if (body.width < 8 || body.height < 16) return;
    // A body already found by a more trusted detector is not found twice.
    for (const PersonDetection& d : out) {
      if (Inside(body, d.box) > 0.5 || Inside(d.box, body) > 0.5) return;
    }
    out.push_back({body, detector, Scaled(found_work, 1 / s) & photo});
  };
  for (const std::string& d : options.detectors) {
    std::vector<cv::Rect> found;
    if (d == "hog") {
      cv::HOGDescriptor hog;
      hog.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
      std::vector<double> weights;
      hog.detectMultiScale(work, found, weights, 0, cv::Size(8, 8), cv::Size(16, 16), 1.05, 2);
      // HOG's window pads the person by about a tenth on each side.
      for (const cv::Rect& r : found) add(r, r, d);
    } else if (d == "fullbody") {
      LoadCascade(options.cascades, "haarcascade_fullbody.xml")
          .detectMultiScale(gray, found, 1.05, 3, 0, cv::Size(24, 48));
      for (const cv::Rect& r : found) add(r, r, d);
    } else if (d == "upperbody") {
      LoadCascade(options.cascades, "haarcascade_upperbody.xml")
          .detectMultiScale(gray, found, 1.05, 4, 0, cv::Size(40, 40));
      for (const cv::Rect& r : found) add(BodyFromUpper(r), r, d);
    } else {
      LoadCascade(options.cascades, "haarcascade_frontalface_default.xml")
          .detectMultiScale(gray, found, 1.1, 5, 0, cv::Size(20, 20));
      for (const cv::Rect& r : found) add(BodyFromFace(r), r, d);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PersonDetection& a, const PersonDetection& b) {
    return a.box.area() > b.box.area();
  });
  return out;
}

namespace {

// GrabCut at the working scale, iterated: its labels and models, and the
// foreground bit of the labels after the last iteration.
struct GrabCutState {
  cv::Mat work;
  cv::Rect r;
  cv::Mat labels, bg_model, fg_model;
  cv::Mat previous;
};

// One GrabCut iteration after another, at most `most`, until few pixels
// change.
void Iterate(GrabCutState* g, int most, const CutOptions& options, PersonCut* cut) {
  for (int k = 0; k < most; ++k) {
    cv::grabCut(g->work, g->labels, g->r, g->bg_model, g->fg_model, 1, cv::GC_EVAL);
    ++cut->iterations;
    const cv::Mat now = (g->labels & 1);
    const double changed = cv::countNonZero(now != g->previous);
    g->previous = now;
    if (changed < options.stable * g->r.area()) break;
  }
}

// Where the box runs along the photo's edge GrabCut has seen no
// background beyond it, and the scene there (a wall, the grass) leaks
// into the person. A strip along that edge is background, and the cut is
// iterated again: a person is rarely cut by the frame exactly there.
void CutEdgeStrips(GrabCutState* g, const CutOptions& options, PersonCut* cut) {
  const cv::Rect& r = g->r;
  const int sx = std::max(2, r.width / 25), sy = std::max(2, r.height / 40);
  std::vector<cv::Rect> strips;
  if (r.x <= 1) strips.emplace_back(r.x, r.y, sx, r.height);
  if (r.br().x >= g->work.cols - 1) strips.emplace_back(r.br().x - sx, r.y, sx, r.height);
  if (r.y <= 1) strips.emplace_back(r.x, r.y, r.width, sy);
  if (r.br().y >= g->work.rows - 1) strips.emplace_back(r.x, r.br().y - sy, r.width, sy);
  if (strips.empty()) return;
  const cv::Mat before = g->previous.clone();
  for (const cv::Rect& strip : strips) g->labels(strip).setTo(cv::GC_BGD);
  Iterate(g, options.max_iterations, options, cut);
  cut->edge_strips = static_cast<int>(strips.size());
  // The person gone with the strip (clothes of the leak's colours, a grey
  // photo): the cut before it is kept.
  if (cv::countNonZero(g->previous) < 0.25 * cv::countNonZero(before)) {
    g->previous = before;
    cut->edge_strips = 0;
  }
}

// The component of `fg` touching the box's middle (its centre column, the
// middle half of its height), the largest if several, holes filled; empty
// with *problem set when there is none.
cv::Mat MiddleComponent(const cv::Mat& fg, const cv::Rect& box, std::string* problem) {
  cv::Mat comp_labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(fg, comp_labels, stats, centroids, 8);
  std::vector<int> touching(n, 0);
  const int cx = box.x + box.width / 2;
  for (int y = box.y + box.height / 4; y < box.y + 3 * box.height / 4; ++y) {
    for (int x = std::max(box.x, cx - box.width / 10);
         x <= std::min(box.br().x - 1, cx + box.width / 10); ++x) {
      ++touching[comp_labels.at<int>(y, x)];
    }
  }
  int best = 0;
  for (int c = 1; c < n; ++c) {
    if (touching[c] > 0 &&
        (best == 0 || stats.at<int>(c, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)))
      best = c;
  }
  if (best == 0) {
    *problem = n > 1 ? "GrabCut's person does not touch the box's middle"
                     : "GrabCut found nothing in the box";
    return cv::Mat();
  }
  cv::Mat mask = comp_labels == best;
  std::vector<std::vector<cv::Point>> outer;
  cv::findContours(mask.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(mask, outer, -1, cv::Scalar(255), cv::FILLED);
  return mask;
}

}  // namespace

PersonCut CutPerson(const cv::Mat& bgr, cv::Rect box, const CutOptions& options) {
  CMOTION_CHECK(bgr.type() == CV_8UC3 && !bgr.empty());
  PersonCut cut;
  box &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (box.width < 8 || box.height < 8) {
    cut.problem = "the box is smaller than 8x8 inside the photo";
    return cut;
  }
  const double s =
      std::min(1.0, static_cast<double>(options.max_side) / std::max(bgr.cols, bgr.rows));
  GrabCutState g;
  if (s < 1)
    cv::resize(bgr, g.work, cv::Size(), s, s, cv::INTER_AREA);
  else
    g.work = bgr;
  g.r = Scaled(box, s) & cv::Rect(0, 0, g.work.cols, g.work.rows);
  // A box that touches the photo's edge leaves GrabCut no background on
  // that side; it still has the rest.
  cv::grabCut(g.work, g.labels, g.r, g.bg_model, g.fg_model, 1, cv::GC_INIT_WITH_RECT);
  cut.iterations = 1;
  g.previous = (g.labels & 1);
  Iterate(&g, options.max_iterations - 1, options, &cut);
  CutEdgeStrips(&g, options, &cut);
  cv::Mat fg = g.previous * 255;  // GC_FGD (1) and GC_PR_FGD (3) have bit 0 set
  if (s < 1) {
    cv::resize(fg, fg, bgr.size(), 0, 0, cv::INTER_LINEAR);
    fg = fg > 127;
  }
  const cv::Mat mask = MiddleComponent(fg, box, &cut.problem);
  if (mask.empty()) return cut;
  cut.box_share = static_cast<double>(cv::countNonZero(mask(box))) / box.area();
  if (cut.box_share < options.least) {
    cut.problem = "GrabCut's person covers only " +
                  std::to_string(static_cast<int>(std::lround(100 * cut.box_share))) +
                  "% of the box";
    return cut;
  }
  if (cut.box_share > options.most) {
    cut.problem = "GrabCut took the whole box (the person is not told apart from the background)";
    return cut;
  }
  cut.mask = mask;
  return cut;
}

}  // namespace cmotion

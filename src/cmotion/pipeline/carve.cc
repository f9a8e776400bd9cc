#include "cmotion/pipeline/carve.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "cmotion/match/tps.h"
#include "cmotion/pipeline/self_check.h"

namespace cmotion {

cv::Mat CarryReferenceMask(const cv::Mat& ref_mask, const Points2& synthesized,
                           const Points2& partners, const cv::Rect& box, cv::Size size, int step) {
  const int count = std::min<int>(100, static_cast<int>(synthesized.cols()));
  Points2 src(2, count), dst(2, count);
  for (int k = 0; k < count; ++k) {
    const int i = static_cast<int>(static_cast<long>(k) * synthesized.cols() / count);
    src.col(k) = synthesized.col(i);
    dst.col(k) = partners.col(i);
  }
  const ThinPlateSpline tps(src, dst, 0.1);
  const int gw = box.width / step + 2, gh = box.height / step + 2;
  Points2 grid(2, gw * gh);
  for (int gy = 0; gy < gh; ++gy) {
    for (int gx = 0; gx < gw; ++gx) {
      grid.col(gy * gw + gx) << box.x + gx * step, box.y + gy * step;
    }
  }
  const Points2 mapped = tps.Apply(grid);
  cv::Mat out = cv::Mat::zeros(size, CV_8UC1);
  // Per row, the grid's two rows around it blended once; per pixel, the
  // two grid columns around it.
  std::vector<double> row_x(gw), row_y(gw);
  for (int y = box.y; y < box.y + box.height; ++y) {
    const double fy = static_cast<double>(y - box.y) / step;
    const int gy = std::min(gh - 2, static_cast<int>(fy));
    const double wy = fy - gy;
    for (int gx = 0; gx < gw; ++gx) {
      const int above = gy * gw + gx, below = above + gw;
      row_x[gx] = (1 - wy) * mapped(0, above) + wy * mapped(0, below);
      row_y[gx] = (1 - wy) * mapped(1, above) + wy * mapped(1, below);
    }
    uchar* o = out.ptr<uchar>(y);
    for (int x = box.x; x < box.x + box.width; ++x) {
      const double fx = static_cast<double>(x - box.x) / step;
      const int gx = std::min(gw - 2, static_cast<int>(fx));
      const double wx = fx - gx;
      const int rx = static_cast<int>(std::lround((1 - wx) * row_x[gx] + wx * row_x[gx + 1]));
      const int ry = static_cast<int>(std::lround((1 - wx) * row_y[gx] + wx * row_y[gx + 1]));
      if (rx >= 0 && ry >= 0 && rx < ref_mask.cols && ry < ref_mask.rows &&
          ref_mask.at<uchar>(ry, rx)) {
        o[x] = 255;
      }
    }
  }
  return out;
}

double SideWidthDifference(const Contour& photo, const cv::Mat& photo_mask,
                           const Contour& reference, const cv::Mat& reference_mask,
                           const Eigen::VectorXd& partner, double ratio) {
  const Eigen::VectorXd wp = InwardWidths(photo, photo_mask);
  const Eigen::VectorXd wr = InwardWidths(reference, reference_mask);
  const double limb = ContourHeight(photo) / 6;
  const int n_ref = static_cast<int>(reference.cols());
  std::vector<double> side;
  for (Eigen::Index i = 0; i < photo.cols(); ++i) {
    const int j = static_cast<int>(std::lround(partner(i))) % n_ref;
    if (wp(i) > 0 && wp(i) < limb && wr(j) > 0) side.push_back((wp(i) - ratio * wr(j)) / 2);
  }
  if (side.empty()) return 0;
  std::nth_element(side.begin(), side.begin() + side.size() / 2, side.end());
  return side[side.size() / 2];
}

cv::Mat CarveKeep(const cv::Mat& carried, const cv::Mat& alpha, const cv::Rect& roi, double outer,
                  double inner, int band) {
  cv::Mat to_carried;
  cv::distanceTransform(~carried(roi), to_carried, cv::DIST_L2, cv::DIST_MASK_5);
  cv::Mat keep = cv::Mat::zeros(carried.size(), CV_8UC1);
  if (inner >= outer) {
    keep(roi).setTo(255, to_carried <= inner);
    return keep;
  }
  const cv::Mat near_carried = to_carried <= outer;
  const cv::Mat covered = alpha(roi) > 127;
  cv::Mat core;
  cv::erode(covered, core,
            cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * band + 1, 2 * band + 1)));
  const cv::Mat deep_cut = covered & ~near_carried & core;
  cv::Mat to_cut;
  cv::distanceTransform(~deep_cut, to_cut, cv::DIST_L2, cv::DIST_MASK_5);
  keep(roi).setTo(255, near_carried & ~(to_cut <= outer - inner));
  return keep;
}

namespace {

// The labels (CV_32S) of `binary`'s 8-connected pieces of at least `least`
// px, 1, 2, …; the smaller pieces 0.
cv::Mat PieceLabels(const cv::Mat& binary, int least) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  std::vector<int> relabel(n, 0);
  int count = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= least) relabel[i] = ++count;
  }
  for (int y = 0; y < labels.rows; ++y) {
    int* row = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) row[x] = relabel[row[x]];
  }
  return labels;
}

// 255 in `out` (CV_8UC1, `labels`' size) wherever `labels` (CV_32S) holds a
// label that `chosen` picks.
void MarkChosen(const cv::Mat& labels, const std::vector<bool>& chosen, cv::Mat out) {
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* o = out.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (chosen[l[x]]) o[x] = 255;
    }
  }
}

}  // namespace

cv::Mat KeepInOnePiece(cv::Mat keep, const cv::Mat& carried, const cv::Mat& alpha,
                       const cv::Rect& roi) {
  const cv::Mat covered = alpha(roi) > 127;
  const int least = LeastPiece(cv::countNonZero(covered));
  const cv::Mat kept = covered & (keep(roi) > 127);
  const int kept_pieces = CountPieces(kept, 8, least, false);
  if (kept_pieces <= 1 || kept_pieces <= CountPieces(carried(roi) > 127, 8, least, false))
    return keep;
  const cv::Mat labels = PieceLabels(kept, least);
  // Each cut region, and the kept pieces its edge touches.
  cv::Mat cut_labels;
  const cv::Mat cut = covered & ~kept;
  const int cuts = cv::connectedComponents(cut, cut_labels, 8, CV_32S);
  std::vector<int> first(cuts, 0);
  std::vector<bool> joins(cuts, false);
  for (int y = 0; y < cut_labels.rows; ++y) {
    const int* c = cut_labels.ptr<int>(y);
    for (int x = 0; x < cut_labels.cols; ++x) {
      if (c[x] == 0 || joins[c[x]]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= labels.rows) continue;
        const int* l = labels.ptr<int>(yy);
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= labels.cols || l[xx] == 0) continue;
          if (first[c[x]] == 0)
            first[c[x]] = l[xx];
          else if (first[c[x]] != l[xx])
            joins[c[x]] = true;
        }
      }
    }
  }
  MarkChosen(cut_labels, joins, keep(roi));
  return keep;
}

cv::Mat HolesTheReferenceCovers(const cv::Mat& alpha, const cv::Mat& carried, const cv::Rect& roi) {
  const cv::Mat uncovered = alpha(roi) <= 127;
  const int most = cv::countNonZero(~uncovered) / 10;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(uncovered, labels, stats, centroids, 4, CV_32S);
  std::vector<int> covered(n, 0);
  std::vector<bool> fill(n, false);
  bool any = false;
  for (int i = 1; i < n; ++i) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    fill[i] = x > 0 && y > 0 && x + w < roi.width && y + h < roi.height &&
              stats.at<int>(i, cv::CC_STAT_AREA) <= most;
    any = any || fill[i];
  }
  if (!any) return {};
  const cv::Mat ref = carried(roi);
  for (int y = 0; y < roi.height; ++y) {
    const int* l = labels.ptr<int>(y);
    const uchar* r = ref.ptr<uchar>(y);
    for (int x = 0; x < roi.width; ++x) {
      if (fill[l[x]] && r[x] > 127) ++covered[l[x]];
    }
  }
  any = false;
  for (int i = 1; i < n; ++i) {
    fill[i] = fill[i] && 2 * covered[i] >= stats.at<int>(i, cv::CC_STAT_AREA);
    any = any || fill[i];
  }
  if (!any) return {};
  cv::Mat out = cv::Mat::zeros(alpha.size(), CV_8UC1);
  MarkChosen(labels, fill, out(roi));
  return out;
}

}  // namespace cmotion

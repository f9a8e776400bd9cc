#include "cmotion/render/texture.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

cv::Vec4f Bilinear(const cv::Mat& photo, double x, double y) {
  // Pixel centres at (i + 0.5, j + 0.5).
  const double fx = std::clamp(x - 0.5, 0.0, photo.cols - 1.0);
  const double fy = std::clamp(y - 0.5, 0.0, photo.rows - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, photo.cols - 1), y1 = std::min(y0 + 1, photo.rows - 1);
  const double ax = fx - x0, ay = fy - y0;
  cv::Vec4f out(0, 0, 0, 0);
  const int ch = photo.channels();
  auto px = [&](int xx, int yy) {
    const uchar* p = photo.ptr<uchar>(yy) + xx * ch;
    return cv::Vec4f(p[0], p[1], p[2], ch == 4 ? p[3] : 255.0f);
  };
  out += static_cast<float>((1 - ax) * (1 - ay)) * px(x0, y0);
  out += static_cast<float>(ax * (1 - ay)) * px(x1, y0);
  out += static_cast<float>((1 - ax) * ay) * px(x0, y1);
  out += static_cast<float>(ax * ay) * px(x1, y1);
  return out;
}

float BilinearGrey(const cv::Mat& image, double x, double y) {
  const double fx = std::clamp(x - 0.5, 0.0, image.cols - 1.0);
  const double fy = std::clamp(y - 0.5, 0.0, image.rows - 1.0);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, image.cols - 1), y1 = std::min(y0 + 1, image.rows - 1);
  const double ax = fx - x0, ay = fy - y0;
  const uchar* r0 = image.ptr<uchar>(y0);
  const uchar* r1 = image.ptr<uchar>(y1);
  return static_cast<float>((1 - ay) * ((1 - ax) * r0[x0] + ax * r0[x1]) +
                            ay * ((1 - ax) * r1[x0] + ax * r1[x1]));
}

// The supersampled z-buffer over the deformed mesh's bounding box (in
// canvas pixels, from (bx0, by0)): per sample, the depth (the rest distance
// from the rest centroid) and the front triangle.
struct SampleGrid {
  int bx0 = 0, by0 = 0, ss = 1;
  cv::Size box;
  int w = 0, h = 0;  // in samples
  cv::Mat zbuf, front;
};

// The grid over the deformed mesh's bounding box within the canvas; false
// when the mesh lies outside it.
bool StartGrid(const Points2& deformed, const cv::Size& canvas, int ss, SampleGrid* g) {
  const Eigen::Vector2d lo = deformed.rowwise().minCoeff(), hi = deformed.rowwise().maxCoeff();
  g->bx0 = std::max(0, static_cast<int>(std::floor(lo.x())));
  g->by0 = std::max(0, static_cast<int>(std::floor(lo.y())));
  const int bx1 = std::min(canvas.width, static_cast<int>(std::ceil(hi.x())) + 1);
  const int by1 = std::min(canvas.height, static_cast<int>(std::ceil(hi.y())) + 1);
  if (bx1 <= g->bx0 || by1 <= g->by0) return false;
  g->ss = ss;
  g->box = cv::Size(bx1 - g->bx0, by1 - g->by0);
  g->w = g->box.width * ss, g->h = g->box.height * ss;
  g->zbuf = cv::Mat(g->h, g->w, CV_32F, cv::Scalar(-1.0f));
  g->front = cv::Mat(g->h, g->w, CV_32S, cv::Scalar(-1));
  return true;
}

// Triangle f of the deformed mesh into the grid, where it is in front.
void RasterizeTriangle(Eigen::Index f, const TriangleMesh& rest, const Points2& deformed,
                       const Eigen::VectorXd& depth, SampleGrid* g) {
  const int ss = g->ss, w = g->w, h = g->h;
  const Eigen::Vector2d offset(g->bx0, g->by0);
  const int ia = rest.triangles(0, f), ib = rest.triangles(1, f), ic = rest.triangles(2, f);
  // Deformed corners in supersample pixel units.
  const Eigen::Vector2d a = (deformed.col(ia) - offset) * ss, b = (deformed.col(ib) - offset) * ss,
                        c = (deformed.col(ic) - offset) * ss;
  const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (std::abs(area2) < 1e-12) return;  // collapsed
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
  const int x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
  const int y1 = std::min(h - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
  // Eq. 15: barycentric coordinates in the deformed triangle, linear in
  // the sample position, so stepped along each row.
  const double l1_dx = (b - c).y() / area2, l1_dy = (c - b).x() / area2;
  const double l2_dx = (c - a).y() / area2, l2_dy = (a - c).x() / area2;
  const Eigen::Vector2d p0(x0 + 0.5, y0 + 0.5);
  const double l1_0 = ((b - p0).x() * (c - p0).y() - (b - p0).y() * (c - p0).x()) / area2;
  const double l2_0 = ((c - p0).x() * (a - p0).y() - (c - p0).y() * (a - p0).x()) / area2;
  const double da = depth(ia), db = depth(ib), dc = depth(ic);
  constexpr double kEdge = -1e-9;  // shared edges belong to both sides
  // Where along a row a barycentric coordinate (`at` at x0, changing by
  // `dx` a sample) is inside: [*first, *last], widened by a sample each
  // way (the test below decides; this only skips what is surely outside).
  const double span = x1 - x0 + 2;
  const auto narrow = [&](double at, double dx, int* first, int* last) {
    // (Clamped before the conversion: a tiny dx gives a huge bound.)
    if (dx > 0) {
      const double from = std::clamp(std::floor((kEdge - at) / dx) - 1, -1.0, span);
      *first = std::max(*first, x0 + static_cast<int>(from));
    } else if (dx < 0) {
      const double to = std::clamp(std::ceil((kEdge - at) / dx) + 1, -1.0, span);
      *last = std::min(*last, x0 + static_cast<int>(to));
    } else if (at < kEdge - 1e-12) {
      *last = *first - 1;
    }
  };
  for (int y = y0; y <= y1; ++y) {
    float* z = g->zbuf.ptr<float>(y);
    int* tri = g->front.ptr<int>(y);
    const double l1_row = l1_0 + (y - y0) * l1_dy, l2_row = l2_0 + (y - y0) * l2_dy;
    int first = x0, last = x1;
    narrow(l1_row, l1_dx, &first, &last);
    narrow(l2_row, l2_dx, &first, &last);
    narrow(1 - l1_row - l2_row, -l1_dx - l2_dx, &first, &last);
    first = std::max(first, x0);
    if (first > last) continue;
    double l1 = l1_row + (first - x0) * l1_dx, l2 = l2_row + (first - x0) * l2_dx;
    for (int x = first; x <= last; ++x, l1 += l1_dx, l2 += l2_dx) {
      const double l3 = 1 - l1 - l2;
      if (l1 < kEdge || l2 < kEdge || l3 < kEdge) continue;
      const float d = static_cast<float>(l1 * da + l2 * db + l3 * dc);
      if (d <= z[x]) continue;
      z[x] = d;
      tri[x] = static_cast<int>(f);
    }
  }
}

// Pixel (x, y) of the grid's box: how many of its samples are inside the
// mesh, and the front-most triangle (the one of its deepest sample).
int PixelCoverage(const SampleGrid& g, int x, int y, int* tri) {
  const int ss = g.ss;
  int covered = 0;
  float best = -1;
  *tri = -1;
  for (int sy = 0; sy < ss; ++sy) {
    const float* z = g.zbuf.ptr<float>(y * ss + sy) + x * ss;
    const int* t = g.front.ptr<int>(y * ss + sy) + x * ss;
    for (int sx = 0; sx < ss; ++sx) {
      if (t[sx] < 0) continue;
      ++covered;
      if (z[sx] > best) best = z[sx], *tri = t[sx];
    }
  }
  return covered;
}

// Eq. 14 at canvas point p in deformed triangle `tri`: the rest (photo)
// point with the same barycentric coordinates.
Eigen::Vector2d RestPoint(const TriangleMesh& rest, const Points2& deformed, int tri,
                          const Eigen::Vector2d& p) {
  const int ia = rest.triangles(0, tri), ib = rest.triangles(1, tri), ic = rest.triangles(2, tri);
  const Eigen::Vector2d a = deformed.col(ia), b = deformed.col(ib), c = deformed.col(ic);
  const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  const double l1 = ((b - p).x() * (c - p).y() - (b - p).y() * (c - p).x()) / area2;
  const double l2 = ((c - p).x() * (a - p).y() - (c - p).y() * (a - p).x()) / area2;
  return l1 * rest.vertices.col(ia) + l2 * rest.vertices.col(ib) +
         (1 - l1 - l2) * rest.vertices.col(ic);
}

}  // namespace

void TextureOptions::Check() const {
  CMOTION_CHECK(supersample >= 1 && supersample <= 8) << "TextureOptions.supersample";
}

cv::Mat RenderTexture(const cv::Mat& photo, const TriangleMesh& rest, const Points2& deformed,
                      const cv::Size& canvas, const TextureOptions& options) {
  return RenderTexture(photo, rest, deformed, canvas, options, cv::Mat(), nullptr);
}

cv::Mat RenderTexture(const cv::Mat& photo, const TriangleMesh& rest, const Points2& deformed,
                      const cv::Size& canvas, const TextureOptions& options, const cv::Mat& carried,
                      cv::Mat* carried_out) {
  options.Check();
  const bool carry = carried_out != nullptr;
  CMOTION_CHECK(!carry || (carried.type() == CV_8UC1 && carried.size() == photo.size()))
      << "RenderTexture: the carried image is CV_8UC1, the photo's size";
  if (carry) *carried_out = cv::Mat::zeros(canvas, CV_8UC1);
  CMOTION_CHECK(photo.type() == CV_8UC3 || photo.type() == CV_8UC4);
  CMOTION_CHECK_EQ(deformed.cols(), rest.vertices.cols());
  const int ss = options.supersample;
  cv::Mat out(canvas, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  // Work only inside the deformed mesh's bounding box (in canvas pixels).
  SampleGrid g;
  if (!StartGrid(deformed, canvas, ss, &g)) return out;
  // Depth: rest distance from the rest centroid.
  const Eigen::Vector2d centroid = rest.vertices.rowwise().mean();
  const Eigen::VectorXd depth = (rest.vertices.colwise() - centroid).colwise().norm().transpose();
  for (Eigen::Index f = 0; f < rest.triangles.cols(); ++f) {
    RasterizeTriangle(f, rest, deformed, depth, &g);
  }
  // Resolve each pixel: coverage = the fraction of its samples inside the
  // mesh; colour = eq. 14 at the pixel centre in its front-most triangle,
  // sampled once from the photo; alpha = coverage × the photo's alpha there.
  for (int y = 0; y < g.box.height; ++y) {
    cv::Vec4b* o = out.ptr<cv::Vec4b>(y + g.by0) + g.bx0;
    for (int x = 0; x < g.box.width; ++x) {
      int tri = -1;
      const int covered = PixelCoverage(g, x, y, &tri);
      if (covered == 0) continue;
      const Eigen::Vector2d src =
          RestPoint(rest, deformed, tri, Eigen::Vector2d(g.bx0 + x + 0.5, g.by0 + y + 0.5));
      const cv::Vec4f colour = Bilinear(photo, src.x(), src.y());
      for (int k = 0; k < 3; ++k) o[x][k] = cv::saturate_cast<uchar>(colour[k]);
      o[x][3] = cv::saturate_cast<uchar>(colour[3] * covered / (ss * ss));
      if (carry) {
        carried_out->at<uchar>(g.by0 + y, g.bx0 + x) =
            cv::saturate_cast<uchar>(BilinearGrey(carried, src.x(), src.y()));
      }
    }
  }
  return out;
}

}  // namespace cmotion

#include "cmotion/pipeline/repair/flow.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace cmotion::repair {
namespace {

// Where each pixel at time `w` (0: M_s, 1: M_e) came from: x - w F_se(x) in
// M_s and x - (1 - w) F_es(x) in M_e (the flow taken as locally constant).
void FlowMaps(const cv::Mat& fse, const cv::Mat& fes, double w, cv::Mat* map_s, cv::Mat* map_e) {
  *map_s = cv::Mat(fse.size(), CV_32FC2);
  *map_e = cv::Mat(fse.size(), CV_32FC2);
  for (int y = 0; y < map_s->rows; ++y) {
    const cv::Vec2f* a = fse.ptr<cv::Vec2f>(y);
    const cv::Vec2f* b = fes.ptr<cv::Vec2f>(y);
    cv::Vec2f* pa = map_s->ptr<cv::Vec2f>(y);
    cv::Vec2f* pb = map_e->ptr<cv::Vec2f>(y);
    for (int x = 0; x < map_s->cols; ++x) {
      pa[x] = cv::Vec2f(static_cast<float>(x - w * static_cast<double>(a[x][0])),
                        static_cast<float>(y - w * static_cast<double>(a[x][1])));
      pb[x] = cv::Vec2f(static_cast<float>(x - (1 - w) * static_cast<double>(b[x][0])),
                        static_cast<float>(y - (1 - w) * static_cast<double>(b[x][1])));
    }
  }
}

}  // namespace

void FillByFlow(const ClipFrame& s, const ClipFrame& e, GapResult* result) {
  cv::Mat gs, ge, fse, fes;
  cv::cvtColor(s.image, gs, cv::COLOR_BGR2GRAY);
  cv::cvtColor(e.image, ge, cv::COLOR_BGR2GRAY);
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
  dis->calc(gs, ge, fse);
  dis->calc(ge, gs, fes);
  const int count = result->gap.length();
  cv::Mat ms, me;
  s.mask.convertTo(ms, CV_32F);
  e.mask.convertTo(me, CV_32F);
  for (int k = 1; k <= count; ++k) {
    const double w = static_cast<double>(k) / (count + 1);
    cv::Mat map_s, map_e;
    FlowMaps(fse, fes, w, &map_s, &map_e);
    cv::Mat is, ie, wms, wme, frame, mask;
    cv::remap(s.image, is, map_s, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::remap(e.image, ie, map_e, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    cv::remap(ms, wms, map_s, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::remap(me, wme, map_e, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::addWeighted(is, 1 - w, ie, w, 0, frame);
    cv::addWeighted(wms, 1 - w, wme, w, 0, mask);
    result->frames.push_back(frame);
    result->masks.push_back(mask > 127);
  }
}

}  // namespace cmotion::repair

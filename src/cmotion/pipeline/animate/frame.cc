#include "cmotion/pipeline/animate/frame.h"

#include <ctime>

#include <opencv2/imgproc.hpp>

#include "cmotion/pipeline/animate/check.h"
#include "cmotion/pipeline/animate/texture.h"

namespace cmotion {
namespace {

// The calling thread's processor time: the frames' parts are timed by it,
// so that threads sharing a core do not count each other's work.
double ThreadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Times the parts of one frame, each from the end of the last.
class PartTimer {
 public:
  PartTimer() : from_(ThreadSeconds()) {}
  // The seconds since the last call (or since the timer was made).
  double Lap() {
    const double now = ThreadSeconds();
    const double lap = now - from_;
    from_ = now;
    return lap;
  }

 private:
  double from_;
};

}  // namespace

MadeFrame MakeFrame(const FrameInputs& in, int t) {
  MadeFrame made;
  PartTimer timer;
  const Points2 targets = SynthesizeFrame(in.match, in.timeline, t);
  made.seconds.synthesis = timer.Lap();
  const Points2 vertices = in.mesh.Deform(t, targets);
  made.seconds.arap_solve = timer.Lap();
  made.outside = ShareOutside(vertices, in.photo.size());
  timer.Lap();
  TexturedPerson render = RenderPerson(in.photo.bgr, in.mesh.mesh(), vertices, in.photo.size(),
                                       in.options.supersample, in.carver.start_excess());
  made.seconds.texture = timer.Lap();
  // Outside the render's box the frame is the background: the carving and
  // the composite work inside it alone (filters on a part of an image read
  // its neighbours, so the box's pixels are as for the whole frame).
  const cv::Rect box = cv::boundingRect(render.alpha);
  in.carver.Carve(t, targets, box, render.carried_excess, &render.person, &render.alpha);
  made.seconds.carve = timer.Lap();
  made.mask = render.alpha > 127;
  made.check = CheckFrame(made.mask, in.reference_figures[in.timeline.nearest[t]]);
  made.seconds.check = timer.Lap();
  made.frame = Composite(render.person, box, in.backdrop, in.options);
  if (in.options.mesh_overlay) DrawMesh(in.mesh.mesh(), vertices, &made.frame);
  made.seconds.composite = timer.Lap();
  return made;
}

}  // namespace cmotion

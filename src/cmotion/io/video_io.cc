#include "cmotion/io/video_io.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/h264_writer.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/output_mark.h"

namespace cmotion {
namespace fs = std::filesystem;
namespace {

// FFmpeg prints container warnings ("moov atom not found") straight to
// stderr; cmotion reports such failures itself, in one line. A user's own
// OPENCV_FFMPEG_LOGLEVEL wins.
void QuietFfmpegOnce() {
  static const bool done = [] {
    setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", /*overwrite=*/0);
    return true;
  }();
  (void)done;
}

std::string LowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

cv::Mat ToBgr(const cv::Mat& frame, const cv::Scalar& matte) {
  CMOTION_CHECK_EQ(frame.depth(), CV_8U);
  if (frame.channels() == 3) return frame;
  cv::Mat bgr;
  if (frame.channels() == 1) {
    cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
    return bgr;
  }
  CMOTION_CHECK_EQ(frame.channels(), 4);
  // An opaque frame (a person composited over a background) needs no matte.
  cv::Mat alpha;
  cv::extractChannel(frame, alpha, 3);
  double lowest = 0;
  cv::minMaxLoc(alpha, &lowest);
  if (lowest == 255) {
    cv::cvtColor(frame, bgr, cv::COLOR_BGRA2BGR);
    return bgr;
  }
  return CompositeOver(frame, cv::Mat(frame.size(), CV_8UC3, matte));
}

// An animated GIF streamed frame by frame with a local 255-colour palette per
// frame; palette index 255 is the transparent colour.
class GifStream {
 public:
  GifStream(const fs::path& path, const fs::path& target, double fps) : target_(target) {
    // Opened here rather than by EGifOpenFileName, which creates the file
    // readable by its owner alone: the GIF gets the mode every other output
    // gets (0666 less the umask).
    int error = 0;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      throw InputError(target.string(), std::string("cannot be written: ") + std::strerror(errno));
    }
    gif_ = EGifOpenFileHandle(fd, &error);  // owns fd from here on
    if (gif_ == nullptr) {
      ::close(fd);
      throw InputError(target.string(), std::string("cannot be written: ") + GifErrorString(error));
    }
    EGifSetGifVersion(gif_, true);
    delay_cs_ = std::max(2, static_cast<int>(std::lround(100.0 / std::max(fps, 1.0))));
  }
  ~GifStream() {
    if (gif_ != nullptr) {
      int error = 0;
      EGifCloseFile(gif_, &error);
    }
  }

  void Write(const cv::Mat& frame) {
    CMOTION_CHECK_EQ(frame.depth(), CV_8U);
    if (!started_) {
      size_ = frame.size();
      Check(EGifPutScreenDesc(gif_, size_.width, size_.height, 8, 0, nullptr));
      // NETSCAPE2.0 application extension: loop forever.
      const unsigned char app[] = "NETSCAPE2.0";
      const unsigned char loop[] = {1, 0, 0};
      Check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE));
      Check(EGifPutExtensionBlock(gif_, 11, app));
      Check(EGifPutExtensionBlock(gif_, 3, loop));
      Check(EGifPutExtensionTrailer(gif_));
      Check(EGifPutComment(gif_, kMarkText));  // cmotion's mark (GifMarkExtension)
      started_ = true;
    }
    CMOTION_CHECK(frame.size() == size_) << "GIF frames must share one size";
    const int n = size_.width * size_.height;
    std::vector<GifByteType> r(n), g(n), b(n), index(n);
    std::vector<bool> transparent(n, false);
    for (int y = 0; y < size_.height; ++y) {
      for (int x = 0; x < size_.width; ++x) {
        const int i = y * size_.width + x;
        if (frame.channels() == 4) {
          const cv::Vec4b p = frame.at<cv::Vec4b>(y, x);
          b[i] = p[0], g[i] = p[1], r[i] = p[2];
          transparent[i] = p[3] < 128;
        } else if (frame.channels() == 3) {
          const cv::Vec3b p = frame.at<cv::Vec3b>(y, x);
          b[i] = p[0], g[i] = p[1], r[i] = p[2];
        } else {
          b[i] = g[i] = r[i] = frame.at<uchar>(y, x);
        }
      }
    }
    int colors = 255;
    std::vector<GifColorType> palette(256, GifColorType{0, 0, 0});
    if (GifQuantizeBuffer(size_.width, size_.height, &colors, r.data(), g.data(), b.data(),
                          index.data(), palette.data()) == GIF_ERROR) {
      throw InputError(target_.string(), "GIF colour quantization failed");
    }
    bool any_transparent = false;
    for (int i = 0; i < n; ++i) {
      if (transparent[i]) {
        index[i] = 255;
        any_transparent = true;
      }
    }
    GraphicsControlBlock gcb;
    gcb.DisposalMode = any_transparent ? DISPOSE_BACKGROUND : DISPOSE_DO_NOT;
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay_cs_;
    gcb.TransparentColor = any_transparent ? 255 : NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    Check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, ext));
    ColorMapObject* map = GifMakeMapObject(256, palette.data());
    CMOTION_CHECK(map != nullptr);
    const int rc = EGifPutImageDesc(gif_, 0, 0, size_.width, size_.height, false, map);
    GifFreeMapObject(map);
    Check(rc);
    for (int y = 0; y < size_.height; ++y) {
      Check(EGifPutLine(gif_, index.data() + y * size_.width, size_.width));
    }
  }

  void Close() {
    int error = 0;
    const int rc = EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    if (rc == GIF_ERROR) {
      throw InputError(target_.string(),
                       std::string("cannot be written: ") + GifErrorString(error));
    }
  }

 private:
  void Check(int rc) {
    if (rc == GIF_ERROR) {
      throw InputError(target_.string(),
                       std::string("GIF write failed: ") + GifErrorString(gif_->Error));
    }
  }

  GifFileType* gif_ = nullptr;
  fs::path target_;
  cv::Size size_;
  bool started_ = false;
  int delay_cs_ = 10;
};

}  // namespace

bool IsVideoPath(const fs::path& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".mp4" || ext == ".avi" || ext == ".mov" || ext == ".mkv" || ext == ".webm" ||
         ext == ".m4v" || ext == ".mpg" || ext == ".mpeg" || ext == ".gif" || ext == ".wmv";
}

struct VideoReader::Impl {
  cv::VideoCapture capture;
};

VideoReader::VideoReader(const fs::path& path) : impl_(std::make_unique<Impl>()), path_(path) {
  QuietFfmpegOnce();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string(), "no such file");
  if (!fs::is_regular_file(path, ec)) {
    throw InputError(path.string(), "is not a video file");
  }
  if (!impl_->capture.open(path.string(), cv::CAP_FFMPEG)) {
    throw InputError(path.string(), "cannot be opened as a video");
  }
  fps_ = impl_->capture.get(cv::CAP_PROP_FPS);
  if (!(fps_ > 0 && fps_ < 1000)) fps_ = 25;
  frame_count_hint_ = std::max(0, static_cast<int>(impl_->capture.get(cv::CAP_PROP_FRAME_COUNT)));
  size_ = cv::Size(static_cast<int>(impl_->capture.get(cv::CAP_PROP_FRAME_WIDTH)),
                   static_cast<int>(impl_->capture.get(cv::CAP_PROP_FRAME_HEIGHT)));
}

VideoReader::~VideoReader() = default;

bool VideoReader::Read(cv::Mat* frame) {
  cv::Mat raw;
  if (!impl_->capture.read(raw) || raw.empty()) return false;
  if (raw.type() == CV_8UC3) {
    *frame = raw;
  } else if (raw.channels() == 1) {
    cv::cvtColor(raw, *frame, cv::COLOR_GRAY2BGR);
  } else if (raw.channels() == 4) {
    cv::cvtColor(raw, *frame, cv::COLOR_BGRA2BGR);
  } else {
    throw InputError(path_.string(), "has frames of an unsupported pixel format");
  }
  return true;
}

std::vector<cv::Mat> ReadVideo(const fs::path& path, int max_frames, double* fps) {
  VideoReader reader(path);
  std::vector<cv::Mat> frames;
  cv::Mat frame;
  while ((max_frames < 0 || static_cast<int>(frames.size()) < max_frames) && reader.Read(&frame)) {
    frames.push_back(frame.clone());
  }
  if (frames.empty()) throw InputError(path.string(), "has no decodable frame");
  if (fps != nullptr) *fps = reader.fps();
  return frames;
}

struct VideoWriter::Impl {
  Impl(const fs::path& target, const std::vector<fs::path>& inputs, bool force)
      : file(target, inputs, force) {}
  OutputFile file;
  double fps = 10;
  cv::Scalar matte;
  bool gif = false;
  std::unique_ptr<GifStream> gif_stream;
  cv::VideoWriter cv_writer;
  std::unique_ptr<H264Writer> h264;  // an .mp4 where FFmpeg has libx264
  cv::Size size;
};

VideoWriter::VideoWriter(const fs::path& target, double fps, const std::vector<fs::path>& inputs,
                         bool force, cv::Scalar matte)
    : impl_(std::make_unique<Impl>(target, inputs, force)) {
  QuietFfmpegOnce();
  const std::string ext = LowerExtension(target);
  if (ext != ".mp4" && ext != ".avi" && ext != ".gif") {
    throw InputError(target.string(),
                     "unsupported video extension '" + ext + "' (use .mp4, .avi or .gif)");
  }
  if (!(fps > 0)) throw InputError(target.string(), "frame rate must be > 0");
  impl_->fps = fps;
  impl_->matte = matte;
  impl_->gif = ext == ".gif";
  if (impl_->gif) {
    impl_->gif_stream = std::make_unique<GifStream>(impl_->file.staging(), target, fps);
  }
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::Write(const cv::Mat& frame) {
  CMOTION_CHECK(!frame.empty());
  if (impl_->gif) {
    impl_->gif_stream->Write(frame);
    ++frames_written_;
    return;
  }
  if (!impl_->cv_writer.isOpened() && !impl_->h264) {
    impl_->size = frame.size();
    const fs::path& staging = impl_->file.staging();
    const bool mp4 = LowerExtension(staging) == ".mp4";
    if (mp4) {
      try {
        H264Options h264;
        h264.comment = kMarkText;
        impl_->h264 = H264Writer::Open(staging, impl_->size, impl_->fps, h264);
      } catch (const std::runtime_error& e) {
        throw InputError(impl_->file.target().string(),
                         std::string("cannot be written: ") + e.what());
      }
    }
  }
  if (!impl_->cv_writer.isOpened() && !impl_->h264) {
    const fs::path& staging = impl_->file.staging();
    const bool mp4 = LowerExtension(staging) == ".mp4";
    // H.264 where the FFmpeg build has an encoder for it, MPEG-4 part 2 else.
    const std::vector<int> codecs =
        mp4 ? std::vector<int>{cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                               cv::VideoWriter::fourcc('m', 'p', '4', 'v')}
            : std::vector<int>{cv::VideoWriter::fourcc('M', 'J', 'P', 'G')};
    for (int codec : codecs) {
      if (impl_->cv_writer.open(staging.string(), cv::CAP_FFMPEG, codec, impl_->fps, impl_->size,
                                true)) {
        break;
      }
    }
    if (!impl_->cv_writer.isOpened()) {
      throw InputError(impl_->file.target().string(),
                       "cannot be written: no video encoder available");
    }
  }
  CMOTION_CHECK(frame.size() == impl_->size) << "video frames must share one size";
  if (impl_->h264) {
    try {
      impl_->h264->Write(ToBgr(frame, impl_->matte));
    } catch (const std::runtime_error& e) {
      throw InputError(impl_->file.target().string(),
                       std::string("cannot be written: ") + e.what());
    }
  } else {
    impl_->cv_writer.write(ToBgr(frame, impl_->matte));
  }
  ++frames_written_;
}

void VideoWriter::Finish() {
  if (frames_written_ == 0) {
    throw InputError(impl_->file.target().string(), "no frame to write");
  }
  if (impl_->gif) {
    impl_->gif_stream->Close();
  } else if (impl_->h264) {
    try {
      impl_->h264->Finish();
    } catch (const std::runtime_error& e) {
      throw InputError(impl_->file.target().string(),
                       std::string("cannot be written: ") + e.what());
    }
  } else {
    impl_->cv_writer.release();
    // (OpenCV's writer takes no metadata: an .avi's software tag is marked
    // after; an .mp4 of the fallback encoder stays unmarked.)
    if (LowerExtension(impl_->file.staging()) == ".avi") MarkAviSoftware(impl_->file.staging());
  }
  impl_->file.Commit();
}

}  // namespace cmotion

#include "cmotion/io/h264_writer.h"

#include <stdexcept>
#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <opencv2/core.hpp>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, text, sizeof(text));
  return text;
}

void Require(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error(what + ": " + AvError(code));
}

}  // namespace

struct H264Writer::Impl {
  ~Impl() {
    if (scaler != nullptr) sws_freeContext(scaler);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (opened && format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
  // Sends `f` (null: the end) and writes every packet the encoder has.
  void Encode(const AVFrame* f) {
    Require(avcodec_send_frame(codec, f), "H.264 encoder");
    for (;;) {
      const int got = avcodec_receive_packet(codec, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      Require(got, "H.264 encoder");
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      Require(av_interleaved_write_frame(format, packet), "writing the .mp4");
    }
  }
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scaler = nullptr;
  cv::Size size, coded;
  bool opened = false, finished = false;
  int64_t next_pts = 0;
};

H264Writer::H264Writer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

H264Writer::~H264Writer() = default;

std::unique_ptr<H264Writer> H264Writer::Open(const std::filesystem::path& path, cv::Size size,
                                             double fps, const H264Options& options) {
  CMOTION_CHECK(size.width > 0 && size.height > 0 && fps > 0);
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (encoder == nullptr) return nullptr;
  av_log_set_level(AV_LOG_ERROR);  // (x264 reports its statistics at INFO)
  auto impl = std::make_unique<Impl>();
  Impl& w = *impl;
  w.size = size;
  w.coded = cv::Size(size.width + size.width % 2, size.height + size.height % 2);
  Require(avformat_alloc_output_context2(&w.format, nullptr, "mp4", path.c_str()),
          "the .mp4 muxer");
  w.stream = avformat_new_stream(w.format, nullptr);
  w.codec = avcodec_alloc_context3(encoder);
  w.frame = av_frame_alloc();
  w.packet = av_packet_alloc();
  if (w.stream == nullptr || w.codec == nullptr || w.frame == nullptr || w.packet == nullptr) {
    throw std::runtime_error("out of memory for the H.264 encoder");
  }
  const AVRational rate = av_d2q(fps, 100000);
  w.codec->width = w.coded.width;
  w.codec->height = w.coded.height;
  w.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  w.codec->time_base = av_inv_q(rate);
  w.codec->framerate = rate;
  if ((w.format->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
    w.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  AVDictionary* settings = nullptr;
  av_dict_set(&settings, "preset", options.preset, 0);
  av_dict_set(&settings, "crf", std::to_string(options.crf).c_str(), 0);
  const int opened = avcodec_open2(w.codec, encoder, &settings);
  av_dict_free(&settings);
  Require(opened, "opening libx264");
  Require(avcodec_parameters_from_context(w.stream->codecpar, w.codec), "the .mp4 stream");
  w.stream->time_base = w.codec->time_base;
  w.stream->avg_frame_rate = rate;
  if (options.comment != nullptr) av_dict_set(&w.format->metadata, "comment", options.comment, 0);
  Require(avio_open(&w.format->pb, path.c_str(), AVIO_FLAG_WRITE), "opening " + path.string());
  w.opened = true;
  Require(avformat_write_header(w.format, nullptr), "writing the .mp4 header");
  w.frame->format = AV_PIX_FMT_YUV420P;
  w.frame->width = w.coded.width;
  w.frame->height = w.coded.height;
  Require(av_frame_get_buffer(w.frame, 0), "the H.264 frame");
  w.scaler =
      sws_getContext(w.coded.width, w.coded.height, AV_PIX_FMT_BGR24, w.coded.width, w.coded.height,
                     AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (w.scaler == nullptr) throw std::runtime_error("no BGR to YUV 4:2:0 conversion");
  return std::unique_ptr<H264Writer>(new H264Writer(std::move(impl)));
}

void H264Writer::Write(const cv::Mat& bgr) {
  Impl& w = *impl_;
  CMOTION_CHECK(!w.finished);
  CMOTION_CHECK(bgr.type() == CV_8UC3 && bgr.size() == w.size) << "H264Writer: BGR frames of "
                                                                  "one size";
  cv::Mat even = bgr;
  if (w.coded != w.size) {
    cv::copyMakeBorder(bgr, even, 0, w.coded.height - w.size.height, 0,
                       w.coded.width - w.size.width, cv::BORDER_REPLICATE);
  } else if (!bgr.isContinuous()) {
    even = bgr.clone();
  }
  Require(av_frame_make_writable(w.frame), "the H.264 frame");
  const uint8_t* planes[1] = {even.data};
  const int strides[1] = {static_cast<int>(even.step[0])};
  sws_scale(w.scaler, planes, strides, 0, w.coded.height, w.frame->data, w.frame->linesize);
  w.frame->pts = w.next_pts++;
  w.Encode(w.frame);
}

void H264Writer::Finish() {
  Impl& w = *impl_;
  if (w.finished) return;
  w.finished = true;
  w.Encode(nullptr);
  Require(av_write_trailer(w.format), "writing the .mp4 trailer");
  Require(avio_closep(&w.format->pb), "closing the .mp4");
}

}  // namespace cmotion

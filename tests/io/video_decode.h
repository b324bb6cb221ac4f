#pragma once
// Decoding videos back with FFmpeg's libavformat/libavcodec for tests: frame count, size,
// frame rate and the frames as RGBA (BT.709, limited range, as the writer encodes them).

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <string>
#include <vector>

#include "figure/image.h"

namespace gyrophase::testing {
using figure::Image;

struct Decoded {
  int width = 0, height = 0, frames = 0;
  double fps = 0.0;
  std::vector<Image> images;  // RGBA
};

inline Decoded Decode(const std::string& path) {
  Decoded d;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(format, nullptr);
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  AVStream* stream = format->streams[index];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(ctx, stream->codecpar);
  avcodec_open2(ctx, codec, nullptr);
  d.width = ctx->width;
  d.height = ctx->height;
  d.fps = av_q2d(stream->avg_frame_rate.num ? stream->avg_frame_rate : stream->r_frame_rate);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      Image im{d.width, d.height,
               std::vector<std::uint8_t>(static_cast<size_t>(4 * d.width * d.height))};
      SwsContext* sws = sws_getContext(d.width, d.height, static_cast<AVPixelFormat>(frame->format),
                                       d.width, d.height, AV_PIX_FMT_RGBA,
                                       SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
      const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
      sws_setColorspaceDetails(sws, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
      uint8_t* dst[] = {im.rgba.data()};
      const int stride[] = {4 * d.width};
      sws_scale(sws, frame->data, frame->linesize, 0, d.height, dst, stride);
      sws_freeContext(sws);
      d.images.push_back(std::move(im));
      ++d.frames;
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      avcodec_send_packet(ctx, packet);
      receive();
    }
    av_packet_unref(packet);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&ctx);
  avformat_close_input(&format);
  return d;
}

// PSNR over R, G, B (alpha is not coded), dB.
inline double Psnr(const Image& a, const Image& b) {
  double se = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha is not coded
    const double e = double(a.rgba[i]) - double(b.rgba[i]);
    se += e * e;
    ++n;
  }
  return 10.0 * std::log10(255.0 * 255.0 / (se / n));
}

}  // namespace gyrophase::testing

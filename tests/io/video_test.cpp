// The video writer: MP4 (H.264) and GIF decode back with FFmpeg to the right count, size and
// frame rate, and a decoded frame matches the encoded one within the codec's tolerance.

#include "io/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "model/error.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using figure::Image;

// A smooth test pattern with a moving disc: frame k.
Image Pattern(int width, int height, int k) {
  Image im{width, height, std::vector<std::uint8_t>(static_cast<size_t>(4 * width * height))};
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = im.rgba.data() + 4 * (y * width + x);
      const double dx = x - (20.0 + 3.0 * k), dy = y - height / 2.0;
      const bool disc = dx * dx + dy * dy < 15.0 * 15.0;
      p[0] = disc ? 220 : static_cast<std::uint8_t>(255 * x / width);
      p[1] = disc ? 40 : static_cast<std::uint8_t>(255 * y / height);
      p[2] = disc ? 40 : 128;
      p[3] = 255;
    }
  return im;
}

struct Decoded {
  int width = 0, height = 0, frames = 0;
  double fps = 0.0;
  std::vector<Image> images;  // RGBA
};

Decoded Decode(const std::string& path) {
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

double Psnr(const Image& a, const Image& b) {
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

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gyrophase_video_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(VideoTest, Mp4DecodesToTheRightCountSizeRateAndPixels) {
  const std::string path = (dir_ / "clip.mp4").string();
  VideoWriter w(path, {VideoFormat::kMp4, 160, 96, 25, 18});
  for (int k = 0; k < 30; ++k) w.AddFrame(Pattern(160, 96, k));
  EXPECT_FALSE(fs::exists(path)) << "the file appears only when finished";
  w.Finish();
  const Decoded d = Decode(path);
  EXPECT_EQ(d.frames, 30);
  EXPECT_EQ(d.width, 160);
  EXPECT_EQ(d.height, 96);
  EXPECT_DOUBLE_EQ(d.fps, 25.0);
  ASSERT_EQ(d.images.size(), 30u);
  // Metric: PSNR over R, G, B of frame 17 against its source. H.264 at CRF 18 with 4:2:0
  // chroma is "visually lossless" — typically 40+ dB on smooth content; the sharp red disc
  // edge loses chroma resolution, so require 32 dB (a wrong colour matrix or a shifted frame
  // gives < 25 dB).
  EXPECT_GT(Psnr(d.images[17], Pattern(160, 96, 17)), 32.0);
  EXPECT_LT(Psnr(d.images[17], Pattern(160, 96, 12)), Psnr(d.images[17], Pattern(160, 96, 17)));
}

TEST_F(VideoTest, GifDecodesToTheRightCountAndSize) {
  const std::string path = (dir_ / "clip.gif").string();
  VideoWriter w(path, {VideoFormat::kGif, 121, 75, 10, 18});
  for (int k = 0; k < 12; ++k) w.AddFrame(Pattern(121, 75, k));
  w.Finish();
  const Decoded d = Decode(path);
  EXPECT_EQ(d.frames, 12);
  EXPECT_EQ(d.width, 121);
  EXPECT_EQ(d.height, 75);
  ASSERT_EQ(d.images.size(), 12u);
  // A 256-colour palette with dithering on a smooth gradient: 28 dB is the expected quality
  // floor of palettegen/paletteuse; a broken palette gives < 15 dB.
  EXPECT_GT(Psnr(d.images[5], Pattern(121, 75, 5)), 28.0);
}

TEST_F(VideoTest, UnfinishedWriterLeavesNoFile) {
  {
    VideoWriter w((dir_ / "partial.mp4").string(), {VideoFormat::kMp4, 64, 64, 30, 18});
    w.AddFrame(Pattern(64, 64, 0));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VideoTest, BadOptionsAreInputErrors) {
  const std::string path = (dir_ / "x.mp4").string();
  EXPECT_THROW(VideoWriter(path, {VideoFormat::kMp4, 64, 64, 0, 18}), InputError);
  EXPECT_THROW(VideoWriter(path, {VideoFormat::kMp4, 63, 64, 30, 18}), InputError);
  EXPECT_THROW(VideoWriter((dir_ / "no" / "x.mp4").string(), {VideoFormat::kMp4, 64, 64, 30, 18}),
               InputError);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VideoTest, SameFramesGiveTheSameBytes) {
  auto encode = [&](const std::string& name) {
    VideoWriter w((dir_ / name).string(), {VideoFormat::kMp4, 96, 64, 30, 18});
    for (int k = 0; k < 10; ++k) w.AddFrame(Pattern(96, 64, k));
    w.Finish();
    return fs::file_size(dir_ / name);
  };
  EXPECT_EQ(encode("a.mp4"), encode("b.mp4"));
  std::ifstream a(dir_ / "a.mp4", std::ios::binary), b(dir_ / "b.mp4", std::ios::binary);
  EXPECT_TRUE(std::equal(std::istreambuf_iterator<char>(a), {}, std::istreambuf_iterator<char>(b)));
}

}  // namespace
}  // namespace gyrophase

// The video writer: MP4 (H.264) and GIF decode back with FFmpeg to the right count, size and
// frame rate, and a decoded frame matches the encoded one within the codec's tolerance.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/frame_output.h"
#include "io/video_writer.h"
#include "model/error.h"
#include "video_decode.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using figure::Image;
using testing::Decode;
using testing::Decoded;
using testing::Psnr;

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
  VideoWriter w(path, {VideoFormat::kMp4, 160, 96, 25, 18, ""});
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
  VideoWriter w(path, {VideoFormat::kGif, 121, 75, 10, 18, ""});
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
    VideoWriter w((dir_ / "partial.mp4").string(), {VideoFormat::kMp4, 64, 64, 30, 18, ""});
    w.AddFrame(Pattern(64, 64, 0));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

// frames.txt's \animategraphics line names the frames from the folder that holds the frame
// directory (the document's folder), so that it works when pasted as it is.
TEST_F(VideoTest, FramesTxtGivesTheLineThatWorksFromTheDocumentsFolder) {
  const fs::path target = dir_ / "anim";
  FrameOutput out(target.string(), 8, 8, 30, {});
  figure::Image frame{8, 8, std::vector<std::uint8_t>(4 * 64, 255)};
  out.Add(frame);
  out.Add(frame);
  out.Finish();
  std::ifstream in(target / "frames.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(
      text.find(
          "\\animategraphics[autoplay,loop,width=\\linewidth]{30}{anim/frame_}{00000}{00001}"),
      std::string::npos)
      << text;
  EXPECT_TRUE(fs::exists(target / "frame_00001.png"));
}

TEST_F(VideoTest, BadOptionsAreInputErrors) {
  const std::string path = (dir_ / "x.mp4").string();
  EXPECT_THROW(VideoWriter(path, {VideoFormat::kMp4, 64, 64, 0, 18, ""}), InputError);
  EXPECT_THROW(VideoWriter(path, {VideoFormat::kMp4, 63, 64, 30, 18, ""}), InputError);
  EXPECT_THROW(
      VideoWriter((dir_ / "no" / "x.mp4").string(), {VideoFormat::kMp4, 64, 64, 30, 18, ""}),
      InputError);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(VideoTest, SameFramesGiveTheSameBytes) {
  auto encode = [&](const std::string& name) {
    VideoWriter w((dir_ / name).string(), {VideoFormat::kMp4, 96, 64, 30, 18, ""});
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

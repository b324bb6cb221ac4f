#include "pipeline/animation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_test.h"
#include "figure/demo_figure.h"
#include "figure/layout_audit.h"
#include "io/png.h"
#include "io/scene_file.h"
#include "model/error.h"
#include "pipeline/scene_suspension.h"
#include "render/renderer.h"
#include "video_decode.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

class AnimateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gyrophase_anim_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  testing::RunResult Animate(const std::string& args) {
    return RunGyrophase("animate " + args, dir_.string());
  }
  size_t Entries() const {
    return static_cast<size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

// Small and short: 320 × 180 px at 50 dpi (the layout of a 6.4 × 3.6 in page), 3 frames.
const char* kSmall = "--width 320 --height 180 --dpi 50 --fps 10 --duration 0.3";

class FramesAreStills : public AnimateCli, public ::testing::WithParamInterface<const char*> {};

TEST_P(FramesAreStills, FrameKHasThePixelsOfTheStill) {
  const std::string view = GetParam();
  auto r = Animate(std::string("--view ") + view + " " + kSmall + " -o frames/");
  ASSERT_EQ(r.status, 0) << r.output;
  for (int k : {0, 2}) {
    const std::string still = "still" + std::to_string(k) + ".png";
    r = Animate(std::string("--view ") + view + " " + kSmall + " --still " + std::to_string(k) +
                " -o " + still);
    ASSERT_EQ(r.status, 0) << r.output;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    const auto frame = io::ReadPng((dir_ / "frames" / name).string());
    const auto single = io::ReadPng((dir_ / still).string());
    EXPECT_EQ(frame.image.width, 320);
    EXPECT_EQ(frame.image.height, 180);
    EXPECT_TRUE(frame.image == single.image) << view << " frame " << k;
  }
  // Successive frames differ: the state moves.
  const auto f0 = io::ReadPng((dir_ / "frames/frame_00000.png").string());
  const auto f2 = io::ReadPng((dir_ / "frames/frame_00002.png").string());
  EXPECT_FALSE(f0.image == f2.image);
}

INSTANTIATE_TEST_SUITE_P(Views, FramesAreStills,
                         ::testing::Values("nutation", "drift", "compare", "spinup"));

TEST_F(AnimateCli, FrameDirectoryHasItsListFile) {
  const auto r = Animate(std::string("--view drift ") + kSmall + " -o seq");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream list(dir_ / "seq" / "frames.txt");
  std::stringstream text;
  text << list.rdbuf();
  EXPECT_NE(text.str().find("fps = 10\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("frames = 3\n"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find(
                "\\animategraphics[autoplay,loop,width=\\linewidth]{10}{seq/frame_}{00000}{00002}"),
            std::string::npos)
      << text.str();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "seq"), fs::directory_iterator()), 4);
  EXPECT_EQ(Entries(), 1u) << "no temporary directory left behind";
}

TEST_F(AnimateCli, Mp4DecodesToTheFramesThatWereRendered) {
  const std::string size = "--width 320 --height 180 --dpi 50 --fps 12 --duration 1";
  auto r = Animate("--view nutation " + size + " -o clip.mp4");
  ASSERT_EQ(r.status, 0) << r.output;
  r = Animate("--view nutation " + size + " --still 7 -o still.png");
  ASSERT_EQ(r.status, 0) << r.output;
  const testing::Decoded d = testing::Decode((dir_ / "clip.mp4").string());
  EXPECT_EQ(d.frames, 12);
  EXPECT_EQ(d.width, 320);
  EXPECT_EQ(d.height, 180);
  EXPECT_DOUBLE_EQ(d.fps, 12.0);
  ASSERT_EQ(d.images.size(), 12u);
  // Metric: PSNR over R, G, B between decoded frame 7 and the still of frame 7. H.264 at
  // CRF 18 with 4:2:0 chroma keeps thin coloured lines to ~30 dB at this small size; a frame
  // off by one (the marker elsewhere) or a wrong colour matrix drops it well below, so the
  // decoded frame must also match frame 7 better than its neighbours.
  const auto still = io::ReadPng((dir_ / "still.png").string()).image;
  const double psnr = testing::Psnr(d.images[7], still);
  EXPECT_GT(psnr, 28.0);
  EXPECT_GT(psnr, testing::Psnr(d.images[2], still));
  // The container carries the provenance (the PNG frames' text chunks) as its comment.
  std::ifstream in(dir_ / "clip.mp4", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(bytes.find("Software: gyrophase "), std::string::npos);
  EXPECT_NE(bytes.find("gyrophase scene sha256: "), std::string::npos);
}

TEST_F(AnimateCli, GifDecodesWithTheRightCountAndSize) {
  const auto r = Animate(std::string("--view compare ") + kSmall + " -o clip.gif");
  ASSERT_EQ(r.status, 0) << r.output;
  const testing::Decoded d = testing::Decode((dir_ / "clip.gif").string());
  EXPECT_EQ(d.frames, 3);
  EXPECT_EQ(d.width, 320);
  EXPECT_EQ(d.height, 180);
  // The provenance in a Comment Extension (0x21 0xFE) just before the trailer.
  std::ifstream in(dir_ / "clip.gif", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::size_t comment = bytes.rfind("\x21\xFE");
  ASSERT_NE(comment, std::string::npos);
  EXPECT_NE(bytes.find("Software: gyrophase ", comment), std::string::npos);
  EXPECT_EQ(bytes.back(), '\x3B');
}

struct BadAnimate {
  const char* what;
  const char* args;
  const char* expected;  // in the message
};

class BadAnimateOptions : public AnimateCli, public ::testing::WithParamInterface<BadAnimate> {};

TEST_P(BadAnimateOptions, ExitTwoAndLeaveNothing) {
  const BadAnimate& c = GetParam();
  const auto r = Animate(c.args);
  EXPECT_EQ(r.status, 2) << c.what << ": " << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.what << ": " << r.output;
  EXPECT_EQ(Entries(), 0u) << c.what << ": partial output left";
}

INSTANTIATE_TEST_SUITE_P(
    Options, BadAnimateOptions,
    ::testing::Values(
        BadAnimate{"fps zero", "--fps 0 -o a.mp4", "fps"},
        BadAnimate{"fps negative", "--fps -3 -o a.mp4", "fps"},
        BadAnimate{"zero duration", "--duration 0 -o a.mp4", "duration"},
        BadAnimate{"unknown extension", "-o a.avi", "unknown extension '.avi'"},
        BadAnimate{"unwritable path", "-o /nonexistent/dir/a.mp4", "/nonexistent/dir"},
        BadAnimate{"too many frames", "--fps 1000 --duration 1000 -o a.mp4", "at most 100000"},
        BadAnimate{"odd MP4 size", "--width 321 --height 180 --duration 0.2 -o a.mp4", "even"},
        BadAnimate{"unknown view", "--view spin -o a.mp4", "nutation, drift, spinup, compare"},
        BadAnimate{"still out of range", "--duration 0.2 --fps 10 --still 5 -o s.png", "--still 5"},
        BadAnimate{"no output", "--view drift", "-o OUT is required"},
        // Hostile sizes (issue 11 §2): refused in double, before any conversion or integration.
        BadAnimate{"absurd duration", "--duration 1e308 -o a.mp4", "inf frames"},
        BadAnimate{"absurd periods", "--periods 1e6 -o a.mp4", "--periods 1e+06: allowed"},
        BadAnimate{"absurd spin-up span", "--view spinup --t-end 1e308 -o a.mp4",
                   "--t-end 1e+308: allowed"}));

TEST_F(AnimateCli, AbsurdDurationIsNotANegativeFrameCount) {
  const auto r = Animate("--duration 1e308 -o a.mp4");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output.find("-9223372036854775808"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--duration 1e+308 s"), std::string::npos) << r.output;
}

// A spin-up span within the time limit but far beyond the step budget stops at once (the mean
// step of the first 10^4 steps projects the span's cost), as an input error about the span.
TEST(Animation, SpinUpSpanBeyondTheStepBudgetIsAnInputError) {
  AnimationOptions o;
  o.view = AnimationView::kSpinUp;
  o.t_end = 1e7;
  o.fps = 1;
  o.duration_s = 2;
  try {
    MakeAnimation(LoadScene(std::nullopt), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("spinup view over 1e+07 s"), std::string::npos) << message;
    EXPECT_NE(message.find("allowed: at most 10000000 steps"), std::string::npos) << message;
  }
}

TEST(Animation, FramesSampleUniformPhysicalTimes) {
  AnimationOptions o;
  o.view = AnimationView::kDrift;
  o.fps = 10;
  o.duration_s = 1.0;
  o.periods = 1.5;
  const Animation a = MakeAnimation(LoadScene(std::nullopt), o);
  ASSERT_EQ(a.FrameCount(), 10);
  const double dt = a.FrameTime(9) / 9.0;
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(a.FrameTime(k), k * dt, 1e-12 * a.FrameTime(9));
}

// Every view puts what does not move first and the animation keys it (figure.h StaticLayer):
// the renderer reuses that layer from the second frame on, and every reused frame has exactly
// the pixels a second renderer draws for it from scratch (each view's frames have their own
// key, so `fresh` never holds the layer it is asked for). The reuse restores only the samples
// under the moving items of a frame and of the one before (static_layer_cache.h): a sequence of
// 20 frames checks that nothing a moving item drew is left behind.
TEST(Animation, EveryViewsFramesShareAStaticLayerTheRendererReuses) {
  const auto context = render::MakeContext(render::Backend::kOsmesa);
  render::Renderer animator(*context), fresh(*context);
  const figure::FontSet fonts;
  for (AnimationView view : {AnimationView::kNutation, AnimationView::kDrift,
                             AnimationView::kCompare, AnimationView::kSpinUp}) {
    AnimationOptions o;
    o.view = view;
    o.fps = 10;
    o.duration_s = 2.0;
    o.figure.width_in = 320.0 / 50.0;
    o.figure.height_in = 180.0 / 50.0;
    o.figure.dpi = 50.0;
    const Animation a = MakeAnimation(LoadScene(std::nullopt), o);
    ASSERT_EQ(a.FrameCount(), 20);
    const figure::Figure first = a.Frame(0, fonts), last = a.Frame(2, fonts);
    const std::string name = ToString(view);
    EXPECT_NE(first.static_layer.key, 0u) << name;
    EXPECT_EQ(first.static_layer.key, last.static_layer.key) << name;
    EXPECT_EQ(first.static_layer.items, last.static_layer.items) << name;
    EXPECT_GT(first.static_layer.items, 0u) << name;
    EXPECT_LT(last.static_layer.items, last.items.size()) << name;  // something moves
    render::RenderTimings timings;
    animator.Render(first, {}, &timings);
    EXPECT_FALSE(timings.static_layer_reused) << name;
    for (int k = 1; k < a.FrameCount(); ++k) {
      const figure::Figure frame = a.Frame(k, fonts);
      const figure::Image reused = animator.Render(frame, {}, &timings);
      EXPECT_TRUE(timings.static_layer_reused) << name << " frame " << k;
      // A figure without a layer in between: `fresh` drops its kept layer (same page size, so
      // its framebuffers stay).
      fresh.Render(figure::DemoFigure(o.figure.width_in, o.figure.height_in, o.figure.dpi), {});
      EXPECT_TRUE(fresh.Render(frame, {}, &timings) == reused) << name << " frame " << k;
      EXPECT_FALSE(timings.static_layer_reused) << name;
    }
  }
}

TEST(Animation, CompareNeedsSeamOrbitsOrStartPoints) {
  AnimationOptions o;
  o.view = AnimationView::kCompare;
  o.duration_s = 0.2;
  const Scene major =
      LoadScene(std::string(GYROPHASE_SOURCE_DIR) + "/assets/scenes/major_axis.toml");
  EXPECT_THROW(MakeAnimation(major, o), InputError);  // d along the major axis: no seam family
  o.from = Eigen::Vector3d(0.3, 0.1, 0.95);
  o.from2 = Eigen::Vector3d(0.95, 0.1, 0.3);
  EXPECT_NO_THROW(MakeAnimation(major, o));
}

// Layout from the frame size (issue 12 §5): every view's last frame at 640 × 360, 1280 × 720
// and 1920 × 1080 px at a fixed 200 dpi (3.2 × 1.8 to 9.6 × 5.4 in: the layout changes with the
// frame; without --dpi the command keeps 6.4 in across, the middle case) has nothing off the
// page and no text over text — tick labels, titles, legends and readouts alike — by the layout
// audit of --layout-report. The physics is computed once per view (the frames do not depend on
// the page size).
TEST(Animation, EveryViewsLayoutFitsTheFrameAtThreeSizes) {
  const figure::FontSet fonts;
  const Scene scene = LoadScene(std::nullopt);
  constexpr std::pair<int, int> kFrames[] = {{640, 360}, {1280, 720}, {1920, 1080}};
  for (AnimationView view : {AnimationView::kNutation, AnimationView::kDrift,
                             AnimationView::kCompare, AnimationView::kSpinUp}) {
    AnimationOptions o;
    o.view = view;
    o.fps = 10;
    o.duration_s = 2.0;
    const Animation a = MakeAnimation(scene, o);
    for (const auto& [w, h] : kFrames) {
      AnimationOptions sized = o;
      sized.figure.width_in = w / 200.0;
      sized.figure.height_in = h / 200.0;
      sized.figure.dpi = 200.0;
      const figure::Figure f = a.WithFigureOptions(sized.figure).Frame(2, fonts);
      const figure::LayoutAudit audit = figure::AuditLayout(f, fonts);
      const std::string where =
          std::string(ToString(view)) + " " + std::to_string(w) + "x" + std::to_string(h);
      EXPECT_EQ(audit.outside_page, 0) << where;
      EXPECT_EQ(audit.text_overlaps, 0) << where;
      std::cout << where << ": " << audit.entries.size() << " items, " << audit.outside_page
                << " outside, " << audit.text_overlaps << " text overlaps, "
                << audit.label_curve_overlaps << " label-curve\n";
    }
  }
}

// The spin-up view of the default scene: [spin] omega = 50 lies within 10 % of the stable
// speed 50.14, so the run starts at the middle of the band below it, (25.68 + 50.14)/2, and
// within the default span (the approach and five time constants) arrives: its last Ω is within
// 1 % of the way from the start (e^−5 ≈ 0.7 % left after the approach's 5 %, plus the h
// variation of the nutation that the 1-D estimate leaves out).
TEST(Animation, SpinUpViewStartsAwayFromTheStationarySpeedAndArrives) {
  AnimationOptions o;
  o.view = AnimationView::kSpinUp;
  o.fps = 10;
  o.duration_s = 1.0;
  const Scene scene = LoadScene(std::nullopt);
  const Animation a = MakeAnimation(scene, o);
  const SpinUpAnalysis analysis =
      AnalyzeSpinUp(MakeSuspension(scene), {scene.spin.rho, scene.spin.sigma});
  ASSERT_EQ(analysis.speeds.size(), 3u);
  const double below = analysis.speeds[0].omega, target = analysis.speeds[1].omega;
  const std::vector<double>& omegas = a.Omegas();
  // CVODE's first row is the initial state: exact.
  EXPECT_DOUBLE_EQ(omegas.front(), 0.5 * (below + target));
  EXPECT_NEAR(omegas.back(), target, 0.01 * (target - omegas.front()));
  EXPECT_GT(omegas.back(), omegas.front());
}

// Scenes without [spin] n (static_regulator.toml, astatic_regulator.toml) animate their
// spin-up with the default n ⊥ d; the astatic regulator's stable speed (time constant ~3e6 s)
// is out of the step budget, so the view shows the departure from its unstable speed instead.
TEST(Animation, SpinUpViewNeedsNoSpinDirection) {
  const Eigen::Vector3d d = Eigen::Vector3d(0.08, 1.0, 0.05).normalized();
  const Eigen::Vector3d n = DefaultSpinUpDirection(d);
  EXPECT_NEAR(n.norm(), 1.0, 1e-15);
  EXPECT_NEAR(n.dot(d), 0.0, 1e-15);
  EXPECT_GT(n.z(), 0.9);  // the direction ⊥ d nearest z
  EXPECT_NEAR(DefaultSpinUpDirection(Eigen::Vector3d::UnitZ()).dot(Eigen::Vector3d::UnitX()), 1.0,
              1e-15);
  AnimationOptions o;
  o.view = AnimationView::kSpinUp;
  o.fps = 10;
  o.duration_s = 0.3;
  for (const char* name : {"static_regulator.toml", "astatic_regulator.toml"}) {
    const Scene scene = LoadScene(std::string(GYROPHASE_SOURCE_DIR) + "/assets/scenes/" + name);
    ASSERT_FALSE(scene.spin.n) << name;
    const Animation a = MakeAnimation(scene, o);
    const std::vector<double>& omegas = a.Omegas();
    // The marker visibly moves: Ω changes by more than 10 % of its start over the run.
    EXPECT_GT(std::abs(omegas.back() - omegas.front()), 0.1 * omegas.front()) << name;
  }
}

}  // namespace
}  // namespace gyrophase

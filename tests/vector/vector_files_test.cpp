// Vector figures (vector/vector_writer.h) of every shipped scene's portrait, the spin-up figure
// and a still of every animation view, checked with the tools a journal's pipeline uses: poppler (pdffonts, pdftoppm),
// xmllint and rsvg-convert for SVG, Ghostscript for EPS. The rasterised PDF is compared with
// the GL renderer's PNG of the same figure.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "figure/image.h"
#include "io/scene_file.h"
#include "pipeline/figure_request.h"
#include "pipeline/scene_figures.h"
#include "regress/pdf_raster.h"
#include "regress/perceptual_hash.h"
#include "render/context.h"
#include "render/renderer.h"
#include "vector/vector_writer.h"

namespace gyrophase::vector {
namespace {
namespace fs = std::filesystem;

const fs::path& Dir() {
  static const fs::path dir = [] {
    // One folder per test process: ctest runs the cases of this binary side by side.
    fs::path d = fs::temp_directory_path() / ("gyrophase_vector_test_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The folder goes when every test of the process passed; it stays for inspection otherwise.
class RemoveDirWhenPassed : public ::testing::Environment {
 public:
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(Dir());
  }
};
const bool kRemoveDirRegistered =
    (::testing::AddGlobalTestEnvironment(new RemoveDirWhenPassed), true);

std::string Shell(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return "popen failed";
  char buffer[4096];
  while (const std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = pclose(pipe);
  return status == 0 ? out : "FAILED(" + std::to_string(status) + "): " + out;
}

void Save(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

const figure::FontSet& Fonts() {
  static const figure::FontSet fonts;
  return fonts;
}

// One figure as `gyrophase COMMAND SCENE OPTIONS -o FILE` draws it.
struct FigureCase {
  const char* name;
  FigureCommand command;
  const char* scene;  // in assets/scenes
  std::vector<RequestOption> options;
};

// For gtest's and ctest's test names ("GetParam() = portrait default.toml").
void PrintTo(const FigureCase& c, std::ostream* os) { *os << ToString(c.command) << " " << c.name; }

figure::Figure FigureOf(const FigureCase& c, double dpi) {
  std::vector<RequestOption> options = c.options;
  options.push_back({"dpi", std::to_string(dpi)});
  const RequestSource source{c.name, false};
  const FigureRequest request = ParseFigureRequest(c.command, options, source);
  const Scene s = LoadScene(std::string(GYROPHASE_SOURCE_DIR) + "/assets/scenes/" + c.scene);
  return SceneFigure(s, request, Fonts(), source);
}

// Every shipped scene's portrait, the spin-up figure and a still of each animation view (at the
// golden set's 640 × 360 px page, frame 36 of a 2 s video).
std::vector<FigureCase> ShippedFigures() {
  std::vector<FigureCase> cases;
  for (const char* scene :
       {"default.toml", "free_body.toml", "major_axis.toml", "middle_axis.toml", "anisotropic.toml",
        "astatic_regulator.toml", "static_regulator.toml", "filter_stationary.toml"})
    cases.push_back({scene, FigureCommand::kPortrait, scene, {}});
  cases.push_back({"figure", FigureCommand::kSpinUp, "default.toml", {}});
  for (const char* view : {"nutation", "drift", "spinup", "compare"})
    cases.push_back({view,
                     FigureCommand::kAnimate,
                     "default.toml",
                     {{"view", view},
                      {"width", "640"},
                      {"height", "360"},
                      {"duration", "2"},
                      {"still", "36"}}});
  return cases;
}

// "portrait_free_body", "animate_compare": [A-Za-z0-9_] for gtest.
std::string CaseName(const ::testing::TestParamInfo<FigureCase>& info) {
  std::string name =
      std::string(ToString(info.param.command)) + "_" + fs::path(info.param.name).stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

const VectorMetadata kMetadata{"gyrophase portrait: test", "gyrophase test", "sha256 0"};

// Fraction of pixels whose largest channel difference exceeds `threshold` (of 255).
double DifferingFraction(const figure::Image& a, const figure::Image& b, int threshold) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.width != b.width || a.height != b.height) return 1.0;
  long differing = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto p = a.Pixel(x, y), q = b.Pixel(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
      differing += d > threshold;
    }
  return static_cast<double>(differing) / (static_cast<double>(a.width) * a.height);
}

class ShippedFigure : public ::testing::TestWithParam<FigureCase> {};

// As PDF (fonts embedded as subsets), SVG (valid XML that rsvg-convert renders) and EPS (a
// BoundingBox of the page, ceil'ed to whole points, and Ghostscript reads it).
TEST_P(ShippedFigure, AsPdfSvgEpsIsValidAndEmbedsItsFonts) {
  const figure::Figure f = FigureOf(GetParam(), 100.0);
  const fs::path base = Dir() / CaseName({GetParam(), 0});
  const std::string pdf = WriteVector(f, VectorFormat::kPdf, kMetadata, Fonts());
  Save(base.string() + ".pdf", pdf);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_LT(pdf.size(), 500u * 1024u);  // the bound for the default portrait
  const std::string fonts = Shell("pdffonts " + base.string() + ".pdf");
  EXPECT_EQ(fonts.find("FAILED"), std::string::npos) << fonts;
  // Every font row ends "emb sub uni object ID": emb and sub are "yes".
  std::istringstream rows(fonts);
  std::string row;
  int font_rows = 0;
  while (std::getline(rows, row)) {
    if (row.find("DejaVu") == std::string::npos) continue;
    ++font_rows;
    EXPECT_NE(row.find("yes yes"), std::string::npos) << row;
  }
  EXPECT_GE(font_rows, 1) << fonts;
  Save(base.string() + ".svg", WriteVector(f, VectorFormat::kSvg, kMetadata, Fonts()));
  EXPECT_EQ(Shell("xmllint --noout " + base.string() + ".svg"), "");
  EXPECT_EQ(Shell("rsvg-convert -o " + base.string() + "-svg.png " + base.string() + ".svg"), "");
  const std::string eps = WriteVector(f, VectorFormat::kEps, kMetadata, Fonts());
  Save(base.string() + ".eps", eps);
  const std::string box =
      "%%BoundingBox: 0 0 " + std::to_string(static_cast<int>(std::ceil(f.page.WidthPt() - 1e-9))) +
      " " + std::to_string(static_cast<int>(std::ceil(f.page.HeightPt() - 1e-9)));
  EXPECT_NE(eps.find(box + "\n"), std::string::npos) << box;
  EXPECT_EQ(Shell("gs -q -dSAFER -dNOPAUSE -dBATCH -sDEVICE=nullpage " + base.string() + ".eps")
                .find("FAILED"),
            std::string::npos);
}

// Both images box-filtered over 3 × 3 pixels: the two rasterisers anti-alias edges differently
// (poppler's exact coverage with stroke adjustment, which widens lines under a pixel to a full
// pixel, against the renderer's 4× multisampling and its glyphs on whole pixels), which moves
// edge intensity by a pixel, not shapes.
figure::Image Blurred(const figure::Image& in) {
  figure::Image out = in;
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0, n = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= in.width || yy >= in.height) continue;
            sum += in.Pixel(xx, yy)[c];
            ++n;
          }
        out.rgba[(static_cast<std::size_t>(y) * in.width + x) * 4 + c] =
            static_cast<std::uint8_t>(sum / n);
      }
  return out;
}

// Every shipped figure as a PDF rasterised by poppler at the PNG's resolution (200 dpi) looks
// like the PNG: after the box filter at most 1 % of the pixels differ by more than a quarter of
// the range, and the perceptual hashes (regress/perceptual_hash.h) are within 24 of 256 bits,
// the distance `check` accepts between environments. A figure without its sphere (the
// spin-up figure: without its curves) breaks the first bound (checked below): it can fail.
TEST_P(ShippedFigure, RasterisedPdfLooksLikeThePng) {
  const figure::Figure f = FigureOf(GetParam(), 200.0);
  const auto rasterised = [&](const figure::Figure& figure, const std::string& name) {
    return regress::RasterisePdf(WriteVector(figure, VectorFormat::kPdf, kMetadata, Fonts()), 200.0,
                                 name);
  };
  const auto context = render::MakeContext(render::Backend::kOsmesa);
  render::Renderer renderer(*context);
  const figure::Image gl = renderer.Render(f);
  const std::string name = CaseName({GetParam(), 0});
  const figure::Image poppler = rasterised(f, name + "-compare");
  const double fraction = DifferingFraction(Blurred(poppler), Blurred(gl), 64);
  const int distance = regress::HammingDistance(regress::ComputePerceptualHash(poppler).luma,
                                                regress::ComputePerceptualHash(gl).luma);
  std::cout << name << ": after a 3x3 box filter, pixels differing by more than 64/255: "
            << 100.0 * fraction << " %; perceptual distance " << distance << " bits\n";
  EXPECT_LT(fraction, 0.01);
  EXPECT_LE(distance, 24);
  figure::Figure missing = f;
  const bool has_sphere = std::any_of(f.items.begin(), f.items.end(), [](const auto& item) {
    return std::holds_alternative<figure::Sphere>(item);
  });
  std::erase_if(missing.items, [&](const figure::Item& item) {
    return has_sphere ? std::holds_alternative<figure::Sphere>(item)
                      : std::holds_alternative<figure::Polyline>(item);
  });
  const figure::Image broken = rasterised(missing, name + "-missing");
  EXPECT_GT(DifferingFraction(Blurred(broken), Blurred(gl), 64), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Figures, ShippedFigure, ::testing::ValuesIn(ShippedFigures()), CaseName);

// In one process (Cairo's SVG surface numbers its glyph ids across surfaces, so SVG is checked
// run after run through the CLI, tests/cli/figure_cli_test.cpp).
TEST(VectorFiles, TheSameFigureTwiceGivesTheSameBytes) {
  const figure::Figure f = FigureOf(ShippedFigures().front(), 100.0);
  for (VectorFormat format : {VectorFormat::kPdf, VectorFormat::kEps, VectorFormat::kPs}) {
    EXPECT_EQ(WriteVector(f, format, kMetadata, Fonts()),
              WriteVector(f, format, kMetadata, Fonts()));
  }
}

TEST(VectorFiles, FormatsFromTheExtension) {
  EXPECT_EQ(VectorFormatOfFile("a/b.PDF"), VectorFormat::kPdf);
  EXPECT_EQ(VectorFormatOfFile("b.svg"), VectorFormat::kSvg);
  EXPECT_EQ(VectorFormatOfFile("b.eps"), VectorFormat::kEps);
  EXPECT_EQ(VectorFormatOfFile("b.ps"), VectorFormat::kPs);
  EXPECT_EQ(VectorFormatOfFile("b.png"), std::nullopt);
  EXPECT_EQ(VectorFormatOfFile("noextension"), std::nullopt);
}

}  // namespace
}  // namespace gyrophase::vector

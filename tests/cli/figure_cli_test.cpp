// End-to-end tests of the figure options (src/cli/figure_options.h) through `gyrophase spinup
// -o` and, where the command has them, `gyrophase portrait`: good figures decode to the asked
// size with provenance; bad options exit 2 with a clear message and leave no file behind (no
// partial target, no temporary file, an existing target untouched).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "cli_test.h"
#include "io/png.h"

namespace gyrophase {
namespace {
namespace fs = std::filesystem;
using testing::RunGyrophase;

class FigureCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gyrophase_figure_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> Files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  static std::string Text(const io::DecodedPng& png, const std::string& key) {
    for (const io::PngText& t : png.text)
      if (t.key == key) return t.value;
    return "";
  }
  fs::path dir_;
};

TEST_F(FigureCli, SpinupWritesAPngOfTheAskedSizeWithProvenance) {
  auto r = RunGyrophase("spinup -o plot.png --style color", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Files(), std::vector<std::string>{"plot.png"});  // no temporary file left
  io::DecodedPng png = io::ReadPng((dir_ / "plot.png").string());
  EXPECT_EQ(png.image.width, 1050);  // 3.5 in × 2.6 in at 300 dpi
  EXPECT_EQ(png.image.height, 780);
  EXPECT_EQ(Text(png, "Software").rfind("gyrophase ", 0), 0u);
  EXPECT_EQ(Text(png, "gyrophase scene"), "default");
  EXPECT_EQ(Text(png, "gyrophase scene sha256").size(), 64u);
  EXPECT_NE(Text(png, "gyrophase figure").find("style=color"), std::string::npos);
  EXPECT_NE(Text(png, "gyrophase render").find("msaa=4"), std::string::npos);
  for (const io::PngText& t : png.text) EXPECT_EQ(t.key.find("ime"), std::string::npos) << t.key;

  // Pixel sizes keep the layout: 700 px wide is the 3.5 in page at 200 dpi.
  r = RunGyrophase("spinup -o small.png --width 700 --log-omega", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  png = io::ReadPng((dir_ / "small.png").string());
  EXPECT_EQ(png.image.width, 700);
  EXPECT_EQ(png.image.height, 520);
  r = RunGyrophase("spinup -o mm.png --size 89x60mm --dpi 150", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  png = io::ReadPng((dir_ / "mm.png").string());
  EXPECT_EQ(png.image.width, 526);  // 89 mm = 3.504 in
  EXPECT_EQ(png.image.height, 354);
}

// The pHYs chunk's pixels per metre, read from the file's bytes (not through libpng): 0 if none.
std::uint32_t PixelsPerMetre(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = bytes.find("pHYs");
  if (at == std::string::npos || at + 13 > bytes.size() || bytes[at + 12] != 1) return 0;
  std::uint32_t x = 0;
  for (int i = 0; i < 4; ++i) x = x << 8 | static_cast<unsigned char>(bytes[at + 4 + i]);
  return x;
}

// A figure carries its resolution, so that LaTeX and journals read its size in inches:
// dpi / 0.0254 m, rounded to whole pixels per metre as the PNG specification stores it.
TEST_F(FigureCli, FiguresCarryTheirResolution) {
  ASSERT_EQ(RunGyrophase("spinup -o a.png", dir_.string()).status, 0);
  EXPECT_EQ(PixelsPerMetre(dir_ / "a.png"), 11811u);  // 300 dpi
  ASSERT_EQ(RunGyrophase("spinup -o b.png --size 89x60mm --dpi 150", dir_.string()).status, 0);
  EXPECT_EQ(PixelsPerMetre(dir_ / "b.png"), 5906u);  // 150 / 0.0254 = 5905.51
  ASSERT_EQ(RunGyrophase("portrait -o c.png --width 700", dir_.string()).status, 0);
  EXPECT_EQ(PixelsPerMetre(dir_ / "c.png"), 7874u);  // 700 px on the 3.5 in page: 200 dpi
  EXPECT_NEAR(io::ReadPng((dir_ / "c.png").string()).dpi, 200.0, 0.0254 / 2);
}

// Vector figures (vector/vector_writer.h): the format from the extension, on every command that
// writes a figure; run after run the same bytes (no timestamp, across processes); the page in
// points is the figure's size in inches × 72. An unknown extension is exit 2 naming the allowed
// ones, and writes nothing.
TEST_F(FigureCli, VectorFiguresFollowTheExtensionAndAreTheSameRunAfterRun) {
  const auto bytes = [&](const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const std::string ext : {"pdf", "svg", "eps", "ps"}) {
    ASSERT_EQ(RunGyrophase("portrait -o a." + ext, dir_.string()).status, 0) << ext;
    ASSERT_EQ(RunGyrophase("portrait -o b." + ext, dir_.string()).status, 0) << ext;
    EXPECT_FALSE(bytes("a." + ext).empty()) << ext;
    EXPECT_EQ(bytes("a." + ext), bytes("b." + ext)) << ext;
  }
  EXPECT_EQ(bytes("a.pdf").rfind("%PDF-", 0), 0u);
  EXPECT_NE(bytes("a.pdf").find("/MediaBox [ 0 0 252 252 ]"), std::string::npos);
  EXPECT_NE(bytes("a.svg").find("width=\"252pt\" height=\"252pt\""), std::string::npos);
  EXPECT_NE(bytes("a.eps").find("%%BoundingBox: 0 0 252 252"), std::string::npos);
  EXPECT_NE(bytes("a.pdf").find("gyrophase portrait: default"), std::string::npos);  // Title
  ASSERT_EQ(RunGyrophase("spinup -o s.pdf", dir_.string()).status, 0);
  EXPECT_NE(bytes("s.pdf").find("/MediaBox [ 0 0 252 187.2 ]"), std::string::npos);
  ASSERT_EQ(RunGyrophase("animate -o f.svg --still 3", dir_.string()).status, 0);
  EXPECT_FALSE(bytes("f.svg").empty());
  const auto r = RunGyrophase("portrait -o x.tiff", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("allowed: a file name ending in .png, .pdf, .svg, .eps or .ps"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.tiff"));
}

// --text latex: the PDF without its labels and FILE.pdf_tex, an overlay that a minimal document
// \input's; pdflatex compiles it and the page's text (pdftotext) holds every label. Skipped
// where TeX (Debian's texlive-latex-base) is absent; scripts/setup.sh installs it.
TEST_F(FigureCli, LatexOverlayCompilesAndShowsEveryLabel) {
  if (std::system("command -v pdflatex >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "pdflatex is not installed";
  ASSERT_EQ(RunGyrophase("portrait -o p.pdf --text latex", dir_.string()).status, 0);
  ASSERT_TRUE(std::filesystem::exists(dir_ / "p.pdf_tex"));
  std::ofstream(dir_ / "doc.tex")
      << "\\documentclass{article}\\usepackage{graphicx}\\usepackage{color}\n"
         "\\begin{document}\\def\\svgwidth{0.8\\textwidth}\\input{p.pdf_tex}\\end{document}\n";
  const std::string dir = dir_.string();
  ASSERT_EQ(std::system(("cd '" + dir + "' && pdflatex -interaction=nonstopmode -halt-on-error " +
                         "doc.tex >latex.log 2>&1 && pdftotext doc.pdf doc.txt")
                            .c_str()),
            0);
  std::ifstream in(dir_ / "doc.txt");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const char* label : {"separatrix (1)", "about a centre (2)", "seam orbit (3)",
                            "minimum of U2", "saddle", "direction of motion"})
    EXPECT_NE(text.find(label), std::string::npos) << label << " in:\n" << text;
  // The labels are in the overlay only: the PDF itself has no text.
  std::ifstream pdf(dir_ / "p.pdf", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(pdf)), {});
  EXPECT_EQ(bytes.find("/FontFile"), std::string::npos);
  // Only with a PDF.
  const auto r = RunGyrophase("portrait -o p.svg --text latex", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("allowed only with -o FILE.pdf"), std::string::npos) << r.output;
}

TEST_F(FigureCli, BadFigureOptionsExitTwoAndLeaveNoFile) {
  std::ofstream(dir_ / "keep.png") << "old";
  std::ofstream(dir_ / "plain_file") << "x";
  const struct {
    const char* args;
    const char* message;  // a part of the error message
  } cases[] = {
      {"--size 0in -o keep.png", "--size 0in: allowed: a page size"},
      {"--width 0 -o keep.png", "--width 0"},
      {"--dpi -3 -o keep.png", "--dpi"},
      {"--size 12in --dpi 1200 -o keep.png", "--max-framebuffer-mib"},
      {"--size 20in --dpi 1200 -o keep.png", "24000 x 24000 px; allowed: 1 to 16384 px"},
      {"--dpi 1e9 -o keep.png", "3500000000 x 2600000000 px; allowed: 1 to 16384 px"},
      {"--style neon -o keep.png", "--style neon: allowed: paper, color"},
      {"--backend vulkan -o keep.png", "vulkan"},
      {"-o missing_dir/out.png", "does not exist"},
      {"-o plain_file/out.png", "does not exist"},
      {"-o out.jpg", ".png"},
      {"--size 3in --width 300 -o keep.png", "not together with --size"},
      {"--dpi 100", "--dpi 100: allowed: only with -o FILE.png"},
      // Passes every check before the analysis, fails in the figure builder after it.
      {"--omega-min 50 --omega-max 10 -o keep.png", "axis range"},
  };
  for (const auto& c : cases) {
    const auto r = RunGyrophase(std::string("spinup ") + c.args, dir_.string());
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(Files(), (std::vector<std::string>{"keep.png", "plain_file"})) << c.args;
    std::ifstream in(dir_ / "keep.png");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "old") << c.args;
  }
  // The framebuffer limit is the option's: raising it accepts a figure the default refuses.
  const auto r = RunGyrophase("spinup --size 7in --dpi 600 --max-framebuffer-mib 1 -o keep.png",
                              dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("limit of 1 MiB"), std::string::npos) << r.output;
}

// `gyrophase portrait` with no arguments writes portrait.png.
TEST_F(FigureCli, PortraitWithoutArgumentsWritesPortraitPng) {
  auto r = RunGyrophase("portrait", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Files(), std::vector<std::string>{"portrait.png"});
  EXPECT_NE(r.output.find("Figure: portrait.png (1050 x 1050 px, 3.5 x 3.5 in at 300 dpi)"),
            std::string::npos)
      << r.output;
  const io::DecodedPng png = io::ReadPng((dir_ / "portrait.png").string());
  EXPECT_EQ(png.image.width, 1050);
  EXPECT_EQ(png.image.height, 1050);
  EXPECT_EQ(Text(png, "gyrophase command"), "portrait");
  r = RunGyrophase("portrait --camera 10,95 -o v.png", dir_.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--camera 10,95: allowed: AZ,EL"), std::string::npos) << r.output;
  r = RunGyrophase("portrait --view 10,20 -o v.png", dir_.string());  // the camera is --camera
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--view"), std::string::npos) << r.output;
  r = RunGyrophase("portrait --json p.json", dir_.string());  // --json alone: no figure
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(Files(), (std::vector<std::string>{"p.json", "portrait.png"}));
}

// A page too small for the legend beside the sphere (1.5 in: portrait_figure.h) still gives the
// figure, without the legend, and says so on stderr; --no-legend asks for that and says nothing.
// The provenance records the switches.
TEST_F(FigureCli, PortraitLegendLeftOutOnATinyPageIsReported) {
  auto r = RunGyrophase("portrait --size 1.5in -o tiny.png", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("gyrophase: note: the legend does not fit"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("1.5 x 1.5 in"), std::string::npos) << r.output;
  r = RunGyrophase("portrait --size 1.5in --no-legend --no-labels -o bare.png", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("note:"), std::string::npos) << r.output;
  const std::string figure = Text(io::ReadPng((dir_ / "bare.png").string()), "gyrophase figure");
  EXPECT_NE(figure.find("legend=off labels=off"), std::string::npos) << figure;
  // The default page keeps its legend: no note. Without the labels its pixels differ (on a
  // 1.5 in page no class label finds a place that no other curve crosses, class_labels.h).
  r = RunGyrophase("portrait -o default.png", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("note:"), std::string::npos) << r.output;
  r = RunGyrophase("portrait --no-labels -o unlabelled.png", dir_.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(io::ReadPng((dir_ / "unlabelled.png").string()).image ==
               io::ReadPng((dir_ / "default.png").string()).image);
}

}  // namespace
}  // namespace gyrophase

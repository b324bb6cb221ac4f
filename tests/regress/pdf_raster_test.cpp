// The golden set's PDF cases are hashed as poppler rasterises them (regress/pdf_raster.h).
// Oracle: a PDF written by hand here (not by Cairo), one page of 72 × 72 pt with a red
// rectangle from (18, 18) to (36, 54) pt; at 100 dpi the page is 100 × 100 px and the
// rectangle covers x 25..50, y 25..75 px from the top (PDF's y axis points up).

#include "regress/pdf_raster.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "model/error.h"

namespace gyrophase::regress {
namespace {

// A minimal PDF 1.4 with a correct cross-reference table (offsets counted as it is written).
std::string HandWrittenPdf() {
  const std::string content = "1 0 0 rg 18 18 18 36 re f";
  const std::vector<std::string> objects = {
      "<< /Type /Catalog /Pages 2 0 R >>",
      "<< /Type /Pages /Kids [3 0 R] /Count 1 >>",
      "<< /Type /Page /Parent 2 0 R /MediaBox [0 0 72 72] /Contents 4 0 R >>",
      "<< /Length " + std::to_string(content.size()) + " >>\nstream\n" + content + "\nendstream",
  };
  std::string pdf = "%PDF-1.4\n";
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    offsets.push_back(pdf.size());
    pdf += std::to_string(i + 1) + " 0 obj\n" + objects[i] + "\nendobj\n";
  }
  const std::size_t xref = pdf.size();
  pdf += "xref\n0 " + std::to_string(objects.size() + 1) + "\n0000000000 65535 f \n";
  for (std::size_t offset : offsets) {
    char line[32];
    std::snprintf(line, sizeof line, "%010zu 00000 n \n", offset);
    pdf += line;
  }
  pdf += "trailer\n<< /Size " + std::to_string(objects.size() + 1) +
         " /Root 1 0 R >>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  return pdf;
}

TEST(PdfRaster, PopplerVersionIsReported) {
  EXPECT_TRUE(std::regex_match(PopplerVersion(), std::regex(R"(\d+\.\d+\.\d+)")))
      << PopplerVersion();
}

TEST(PdfRaster, TheRectangleLandsOnItsPixels) {
  const figure::Image image = RasterisePdf(HandWrittenPdf(), 100.0, "test");
  ASSERT_EQ(image.width, 100);
  ASSERT_EQ(image.height, 100);
  auto expect_colour = [&](int x, int y, int r, int g, int b) {
    const auto p = image.Pixel(x, y);
    EXPECT_EQ(int(p[0]), r) << x << "," << y;
    EXPECT_EQ(int(p[1]), g) << x << "," << y;
    EXPECT_EQ(int(p[2]), b) << x << "," << y;
  };
  expect_colour(37, 50, 255, 0, 0);      // inside
  expect_colour(26, 26, 255, 0, 0);      // just inside the top-left corner
  expect_colour(49, 74, 255, 0, 0);      // just inside the bottom-right corner
  expect_colour(23, 50, 255, 255, 255);  // left of it
  expect_colour(52, 50, 255, 255, 255);  // right of it
  expect_colour(37, 23, 255, 255, 255);  // above
  expect_colour(37, 77, 255, 255, 255);  // below
}

TEST(PdfRaster, NotAPdfIsReportedWithTheCase) {
  try {
    RasterisePdf("not a pdf", 100.0, "set.toml:3:1: case 'x'");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("set.toml:3:1: case 'x': pdftoppm failed"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gyrophase::regress

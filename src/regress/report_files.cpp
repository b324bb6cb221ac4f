#include "regress/report_files.h"

#include <cstdint>
#include <string>

#include "io/atomic_output.h"
#include "io/contained_path.h"
#include "io/png.h"
#include "model/error.h"
#include "regress/check_summary.h"
#include "regress/html_report.h"

namespace gyrophase::regress {
namespace {

void WriteBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  WriteFileAtomically(path.string(), {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

// Encodes `image` and writes it as dir/name; returns the encoded bytes for the page.
std::vector<std::uint8_t> Store(const std::filesystem::path& dir, const std::string& name,
                                const figure::Image& image) {
  std::vector<std::uint8_t> png = io::EncodePng(image, {});
  WriteBytes(dir / name, png);
  return png;
}

ReportCase WriteCaseFiles(const std::filesystem::path& report_dir, const EvaluatedCase& ec) {
  const std::filesystem::path dir = report_dir / ec.c->name;
  if (!IsInside(report_dir, dir))  // case names are [A-Za-z0-9_-]+; a symbolic link may lead out
    throw InputError("--report " + report_dir.string() + ": " + dir.string() +
                     " leads outside the report directory; allowed: a folder inside it");
  CreateDirectories(dir);
  ReportCase entry;
  entry.outcome = &ec.outcome;
  ReportImages& im = entry.images;
  im.fresh = Store(dir, "new.png", ec.image);
  if (ec.golden && ec.outcome.comparison) im.golden = Store(dir, "golden.png", *ec.golden);
  // No diff image when the extents cross (image_comparison.h: the pixels were not compared).
  if (ec.golden && ec.outcome.comparison && ec.outcome.comparison->pixels_compared) {
    const ImageComparison& cmp = *ec.outcome.comparison;
    const figure::Image diff = DiffImage(ec.image, *ec.golden, cmp);
    im.diff = Store(dir, "diff.png", diff);
    const Zoom zoom = ZoomOnChange(cmp);
    if (zoom.factor > 1) {
      im.zoom_factor = zoom.factor;
      im.zoom_box = zoom.box;
      im.zoom_fresh = Store(dir, "zoom-new.png", CropAndMagnify(ec.image, zoom.box, zoom.factor));
      im.zoom_golden =
          Store(dir, "zoom-golden.png", CropAndMagnify(*ec.golden, zoom.box, zoom.factor));
      im.zoom_diff = Store(dir, "zoom-diff.png", CropAndMagnify(diff, zoom.box, zoom.factor));
    }
  }
  WriteTextOutput((dir / "metrics.txt").string(), Details(ec.outcome));
  return entry;
}

}  // namespace

void WriteReport(const std::filesystem::path& report_dir, const std::vector<EvaluatedCase>& cases,
                 CheckResult& r) {
  CreateDirectories(report_dir);
  std::vector<ReportCase> failing;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (r.cases[i].status != CaseStatus::kMatch) {
      failing.push_back(WriteCaseFiles(report_dir, cases[i]));
      failing.back().outcome = &r.cases[i];
    }
  r.report_index = report_dir / "index.html";
  WriteTextOutput(r.report_index->string(), FormatHtmlReport(r, failing));
}

}  // namespace gyrophase::regress

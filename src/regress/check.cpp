#include "regress/check.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "io/atomic_output.h"
#include "io/png.h"
#include "model/error.h"
#include "regress/html_report.h"
#include "regress/perceptual_hash.h"
#include "regress/pixel_hash.h"

namespace gyrophase::regress {
namespace {

// Hashes are shown shortened in one-line summaries; reports show them whole.
constexpr std::size_t kShortHashDigits = 12;

std::string Short(const std::string& hash) { return hash.substr(0, kShortHashDigits) + "…"; }

std::vector<const Case*> SelectCases(const Manifest& m, const std::vector<std::string>& names) {
  std::vector<const Case*> selected;
  for (const Case& c : m.cases)
    if (names.empty() || std::find(names.begin(), names.end(), c.name) != names.end())
      selected.push_back(&c);
  for (const std::string& name : names) {
    const bool known =
        std::any_of(m.cases.begin(), m.cases.end(), [&](const Case& c) { return c.name == name; });
    if (known) continue;
    std::string list;
    for (const Case& c : m.cases) list += (list.empty() ? "" : ", ") + c.name;
    throw InputError(m.path.string() + ": --case " + name + ": no case of that name; allowed: " +
                     (list.empty() ? "(the manifest has no cases)" : list));
  }
  return selected;
}

void FindNearestEnvironment(const Manifest& m, CheckResult& r) {
  for (const Case& c : m.cases)
    r.environment_recorded = r.environment_recorded || c.FindBaseline(r.environment.key);
  if (r.environment_recorded) return;
  for (const Environment& e : m.environments) {
    auto differing = DifferingComponents(r.environment, e);
    if (!r.nearest_environment || differing.size() < r.differing_components.size()) {
      r.nearest_environment = e.key;
      r.differing_components = std::move(differing);
    }
  }
}

// The baseline a new render is compared with: this environment's, or for an environment
// without one, the nearest recorded environment's (or the case's first).
const Baseline* ReferenceBaseline(const Case& c, const CheckResult& r) {
  if (const Baseline* b = c.FindBaseline(r.environment.key)) return b;
  if (r.nearest_environment)
    if (const Baseline* b = c.FindBaseline(*r.nearest_environment)) return b;
  return c.baselines.empty() ? nullptr : &c.baselines.front();
}

struct Rendered {
  const Case* c = nullptr;
  std::size_t index = 0;  // of the case in the manifest
  figure::Image image;
  std::optional<figure::Image> golden;
  CaseOutcome outcome;
};

Rendered CheckCase(const Manifest& m, const Case& c, CaseRenderer& renderer, const CheckResult& r) {
  Rendered out;
  out.c = &c;
  out.index = static_cast<std::size_t>(&c - m.cases.data());
  std::optional<std::filesystem::path> scene;
  if (c.scene) scene = m.Resolve(*c.scene);
  out.image = renderer.Render(c, scene);
  ValidateImage(out.image, "the render of case '" + c.name + "'");
  CaseOutcome& o = out.outcome;
  o.name = c.name;
  o.kind = c.kind;
  o.pixel_hash = PixelHash(out.image);
  const PerceptualHash perceptual = ComputePerceptualHash(out.image);
  o.perceptual_hash = ToHex(perceptual.luma);
  const Baseline* own = c.FindBaseline(r.environment.key);
  if (own) o.accepted = own->pixel_hashes;
  const bool accepted = own && std::find(own->pixel_hashes.begin(), own->pixel_hashes.end(),
                                         o.pixel_hash) != own->pixel_hashes.end();
  o.status = accepted ? CaseStatus::kMatch : own ? CaseStatus::kMismatch : CaseStatus::kNoBaseline;
  if (accepted) return out;

  for (const Baseline& b : c.baselines)
    if (&b != own && std::find(b.pixel_hashes.begin(), b.pixel_hashes.end(), o.pixel_hash) !=
                         b.pixel_hashes.end())
      o.notes.push_back("these pixels are accepted for environment " + b.environment);
  const Baseline* reference = ReferenceBaseline(c, r);
  if (reference == nullptr) {
    o.notes.push_back("the case has no baseline in any environment");
    return out;
  }
  if (reference != own)
    o.notes.push_back("compared with the baseline of environment " + reference->environment);
  if (!reference->perceptual_hash.empty())
    o.stored_perceptual_distance = HammingDistance(
        perceptual.luma, ParseDctHash(reference->perceptual_hash, c.name + " perceptual_hash"));
  if (!reference->golden) {
    o.notes.push_back("the manifest keeps no golden image, so only hashes can be compared");
    return out;
  }
  const std::filesystem::path golden_path = m.Resolve(*reference->golden);
  if (!std::filesystem::exists(golden_path)) {
    o.notes.push_back("the golden image " + golden_path.string() + " is missing");
    return out;
  }
  out.golden = io::ReadPng(golden_path.string()).image;
  o.comparison = CompareImages(out.image, *out.golden, {m.threshold});
  const auto& listed = reference->pixel_hashes;
  if (std::find(listed.begin(), listed.end(), o.comparison->golden_pixel_hash) == listed.end())
    o.notes.push_back("the golden image's pixel hash " + Short(o.comparison->golden_pixel_hash) +
                      " is not among the accepted hashes of its baseline");
  return out;
}

void WriteBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  AtomicFile file(path.string());
  {
    std::ofstream out(file.TemporaryPath(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw InputError(path.string() + ": cannot write the file");
  }
  file.Commit();
}

void CreateDirectories(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw InputError(directory.string() + ": cannot create the directory: " + error.message());
}

// Encodes `image` and writes it as dir/name; returns the encoded bytes for the page.
std::vector<std::uint8_t> Store(const std::filesystem::path& dir, const std::string& name,
                                const figure::Image& image) {
  std::vector<std::uint8_t> png = io::EncodePng(image, {});
  WriteBytes(dir / name, png);
  return png;
}

ReportCase WriteCaseFiles(const std::filesystem::path& report_dir, const Rendered& rc) {
  const std::filesystem::path dir = report_dir / rc.c->name;
  CreateDirectories(dir);
  ReportCase entry;
  entry.outcome = &rc.outcome;
  ReportImages& im = entry.images;
  im.fresh = Store(dir, "new.png", rc.image);
  if (rc.golden && rc.outcome.comparison) {
    const ImageComparison& cmp = *rc.outcome.comparison;
    im.golden = Store(dir, "golden.png", *rc.golden);
    const figure::Image diff = DiffImage(rc.image, *rc.golden, cmp);
    im.diff = Store(dir, "diff.png", diff);
    const Zoom zoom = ZoomOnChange(cmp);
    if (zoom.factor > 1) {
      im.zoom_factor = zoom.factor;
      im.zoom_box = zoom.box;
      im.zoom_fresh = Store(dir, "zoom-new.png", CropAndMagnify(rc.image, zoom.box, zoom.factor));
      im.zoom_golden =
          Store(dir, "zoom-golden.png", CropAndMagnify(*rc.golden, zoom.box, zoom.factor));
      im.zoom_diff = Store(dir, "zoom-diff.png", CropAndMagnify(diff, zoom.box, zoom.factor));
    }
  }
  WriteTextOutput((dir / "metrics.txt").string(), Details(rc.outcome));
  return entry;
}

void WriteReport(const std::filesystem::path& report_dir, const std::vector<Rendered>& renders,
                 CheckResult& r) {
  CreateDirectories(report_dir);
  std::vector<ReportCase> failing;
  for (std::size_t i = 0; i < renders.size(); ++i)
    if (r.cases[i].status != CaseStatus::kMatch) {
      failing.push_back(WriteCaseFiles(report_dir, renders[i]));
      failing.back().outcome = &r.cases[i];
    }
  r.report_index = report_dir / "index.html";
  WriteTextOutput(r.report_index->string(), FormatHtmlReport(r, failing));
}

void Update(Manifest& m, const std::vector<Rendered>& renders, bool keep_accepted, CheckResult& r) {
  bool changed = false;
  for (std::size_t i = 0; i < renders.size(); ++i) {
    Case& c = m.cases[renders[i].index];
    CaseOutcome& o = r.cases[i];
    Baseline* b = c.FindBaseline(r.environment.key);
    if (b == nullptr) {
      c.baselines.push_back({r.environment.key, {}, "", std::nullopt});
      b = &c.baselines.back();
    }
    const Baseline before = *b;
    const bool listed = std::find(b->pixel_hashes.begin(), b->pixel_hashes.end(), o.pixel_hash) !=
                        b->pixel_hashes.end();
    if (!keep_accepted)
      b->pixel_hashes = {o.pixel_hash};
    else if (!listed)
      b->pixel_hashes.push_back(o.pixel_hash);
    b->perceptual_hash = o.perceptual_hash;
    if (m.golden_dir) {
      const std::string relative =
          (std::filesystem::path(*m.golden_dir) / r.environment.key / (c.name + ".png"))
              .generic_string();
      const std::filesystem::path file = m.Resolve(relative);
      if (!listed || !std::filesystem::exists(file) || before.golden != relative) {
        CreateDirectories(file.parent_path());
        io::WritePng(file.string(), renders[i].image, {});
        o.updated = true;
      }
      b->golden = relative;
    }
    o.updated = o.updated || before.pixel_hashes != b->pixel_hashes ||
                before.perceptual_hash != b->perceptual_hash || before.golden != b->golden;
    changed = changed || o.updated;
  }
  auto recorded = std::find_if(m.environments.begin(), m.environments.end(),
                               [&](const Environment& e) { return e.key == r.environment.key; });
  if (recorded == m.environments.end()) {
    m.environments.push_back(r.environment);
    changed = true;
  } else if (*recorded != r.environment) {
    *recorded = r.environment;
    changed = true;
  }
  if (changed) WriteManifest(m);
}

}  // namespace

const char* ToString(CaseStatus status) {
  switch (status) {
    case CaseStatus::kMatch:
      return "match";
    case CaseStatus::kMismatch:
      return "mismatch";
    case CaseStatus::kNoBaseline:
      return "no baseline";
  }
  return "?";
}

bool CheckResult::Fails(const CaseOutcome& c) const {
  if (update) return false;
  return c.status == CaseStatus::kMismatch ||
         (c.status == CaseStatus::kNoBaseline && !allow_new_environment);
}

std::size_t CheckResult::Failures() const {
  return static_cast<std::size_t>(
      std::count_if(cases.begin(), cases.end(), [&](const CaseOutcome& c) { return Fails(c); }));
}

CheckResult RunCheck(const std::filesystem::path& manifest_path, CaseRenderer& renderer,
                     const CheckOptions& options) {
  Manifest m = ReadManifest(manifest_path);
  const std::vector<const Case*> selected = SelectCases(m, options.case_names);
  CheckResult r;
  r.manifest = manifest_path;
  r.update = options.update;
  r.allow_new_environment = options.allow_new_environment;
  r.environment = DeriveEnvironment(renderer.Environment());
  FindNearestEnvironment(m, r);
  std::vector<Rendered> renders;
  for (const Case* c : selected) renders.push_back(CheckCase(m, *c, renderer, r));
  for (const Rendered& rc : renders) r.cases.push_back(rc.outcome);
  if (options.report_dir) WriteReport(*options.report_dir, renders, r);
  if (options.update) Update(m, renders, options.keep_accepted, r);
  return r;
}

std::string CountOfFailures(std::size_t failed, std::size_t total) {
  if (total == 1) return failed == 0 ? "the case passes" : "the case fails";
  if (failed == 0) return "all " + std::to_string(total) + " cases pass";
  return std::to_string(failed) + " of " + std::to_string(total) + " cases " +
         (failed == 1 ? "fails" : "fail");
}

std::string Details(const CaseOutcome& o) {
  std::ostringstream out;
  out << "case: " << o.name << " (" << o.kind << ")\nstatus: " << ToString(o.status) << "\n";
  out << "pixel hash: " << o.pixel_hash << "\n";
  if (o.accepted.empty()) out << "accepted for this environment: none (no baseline)\n";
  for (const auto& a : o.accepted) out << "accepted for this environment: " << a << "\n";
  out << "perceptual hash: " << o.perceptual_hash << "\n";
  if (o.stored_perceptual_distance >= 0)
    out << "perceptual distance to the stored hash: " << o.stored_perceptual_distance
        << " of 256\n";
  if (o.comparison) out << "comparison with the golden image:\n" << Describe(*o.comparison);
  for (const auto& note : o.notes) out << "note: " << note << "\n";
  return out.str();
}

std::string Summary(const CheckResult& r) {
  std::ostringstream out;
  out << "gyrophase check " << r.manifest.string() << "\nenvironment: " << r.environment.key;
  if (!r.environment_recorded) {
    out << " (NO BASELINE in the manifest";
    if (r.nearest_environment) {
      out << "; nearest recorded: " << *r.nearest_environment << ", differing in:";
      for (const auto& name : r.differing_components) out << " " << name;
    }
    out << ")";
  }
  out << "\n";
  const std::size_t failed = r.Failures();
  for (const CaseOutcome& c : r.cases) {
    const char* tag = c.status == CaseStatus::kMatch        ? "PASS"
                      : c.status == CaseStatus::kNoBaseline ? "NEW "
                                                            : "FAIL";
    out << "  " << tag << "  " << c.name;
    if (c.status == CaseStatus::kMismatch)
      out << ": pixel hash " << Short(c.pixel_hash) << " is not accepted";
    if (c.status == CaseStatus::kNoBaseline)
      out << ": no baseline for this environment" << (r.allow_new_environment ? " (allowed)" : "");
    if (c.comparison && c.comparison->pixels_equal) {
      out << "; the same pixels as the golden image";
    } else if (c.comparison) {
      const ImageComparison& cmp = *c.comparison;
      out << "; " << cmp.changed_pixels << " pixels changed (" << cmp.pixels_over_threshold
          << " by more than " << cmp.threshold << "/255, at most " << cmp.max_difference << ")";
      if (!cmp.changed_box.Empty())
        out << " in x " << cmp.changed_box.x0 << ".." << cmp.changed_box.x1 - 1 << ", y "
            << cmp.changed_box.y0 << ".." << cmp.changed_box.y1 - 1;
    } else if (c.stored_perceptual_distance >= 0 && c.status != CaseStatus::kMatch) {
      out << "; perceptual distance " << c.stored_perceptual_distance << " of 256";
    }
    if (r.update && c.updated) out << " [updated]";
    out << "\n";
  }
  if (r.update) {
    out << "updated the baselines of environment " << r.environment.key << " in "
        << r.manifest.string() << "\n";
  } else if (failed == 0) {
    out << CountOfFailures(0, r.cases.size()) << "\n";
  } else {
    out << CountOfFailures(failed, r.cases.size());
    if (!r.environment_recorded)
      out << " (this environment has no baseline; --allow-new-env accepts that)";
    out << "\nto accept the new images: gyrophase check " << r.manifest.string() << " --update\n";
  }
  if (r.report_index) out << "report: " << r.report_index->string() << "\n";
  return out.str();
}

}  // namespace gyrophase::regress

#include "regress/case_evaluation.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "io/png.h"
#include "model/error.h"
#include "regress/perceptual_hash.h"
#include "regress/pixel_hash.h"

namespace gyrophase::regress {
namespace {

// The baseline a new render is compared with: this environment's, or for an environment
// without one, the nearest recorded environment's (or the case's first).
const Baseline* ReferenceBaseline(const Case& c, const CheckResult& r) {
  if (const Baseline* b = c.FindBaseline(r.environment.key)) return b;
  if (r.nearest_environment)
    if (const Baseline* b = c.FindBaseline(*r.nearest_environment)) return b;
  return c.baselines.empty() ? nullptr : &c.baselines.front();
}

}  // namespace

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

EvaluatedCase EvaluateCase(const Manifest& m, const Case& c, CaseRenderer& renderer,
                           const CheckResult& r, std::uint64_t max_png_pixels) {
  EvaluatedCase out;
  out.c = &c;
  out.index = static_cast<std::size_t>(&c - m.cases.data());
  std::optional<std::filesystem::path> scene;
  if (c.scene) scene = m.ResolveScene(c);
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
  if (accepted) {
    o.rule = "hash";
    return out;
  }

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
  const std::filesystem::path golden_path = m.ResolveInside(*reference->golden, "golden");
  if (!std::filesystem::exists(golden_path)) {
    o.notes.push_back("the golden image " + golden_path.string() + " is missing");
    return out;
  }
  out.golden = io::ReadPng(golden_path.string(), {max_png_pixels}).image;
  o.comparison = CompareImages(out.image, *out.golden, {m.threshold});
  // The tolerance rule (manifest.h), for an environment without a baseline only.
  const std::optional<Tolerance> tolerance = c.tolerance ? c.tolerance : m.tolerance;
  if (!own && tolerance) {
    const ImageComparison& cmp = *o.comparison;
    const bool within = cmp.pixels_compared && cmp.same_size &&
                        cmp.fraction_over_threshold <= tolerance->max_fraction_over_threshold &&
                        cmp.luma_distance <= tolerance->max_perceptual_distance;
    std::ostringstream note;
    note << "tolerance rule against environment " << reference->environment << ": "
         << cmp.fraction_over_threshold << " of the pixels over " << cmp.threshold
         << "/255 (at most " << tolerance->max_fraction_over_threshold << "), perceptual distance "
         << cmp.luma_distance << " (at most " << tolerance->max_perceptual_distance
         << "): " << (within ? "within" : "outside");
    o.notes.push_back(note.str());
    if (within) o.status = CaseStatus::kWithinTolerance;
  }
  const auto& listed = reference->pixel_hashes;
  if (std::find(listed.begin(), listed.end(), o.comparison->golden_pixel_hash) == listed.end())
    o.notes.push_back("the golden image's pixel hash " +
                      ShortHash(o.comparison->golden_pixel_hash) +
                      " is not among the accepted hashes of its baseline");
  return out;
}

}  // namespace gyrophase::regress

#include "regress/baseline_update.h"

#include <algorithm>
#include <filesystem>
#include <string>

#include "io/atomic_output.h"
#include "io/png.h"

namespace gyrophase::regress {

void UpdateBaselines(Manifest& m, const std::vector<EvaluatedCase>& cases, bool keep_accepted,
                     CheckResult& r) {
  bool changed = false;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    Case& c = m.cases[cases[i].index];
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
      const std::filesystem::path file = m.ResolveInside(relative, "golden_dir");
      if (!listed || !std::filesystem::exists(file) || before.golden != relative) {
        CreateDirectories(file.parent_path());
        io::WritePng(file.string(), cases[i].image, {});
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
  if (changed) WriteUpdatedManifest(m, r.environment.key);
}

}  // namespace gyrophase::regress

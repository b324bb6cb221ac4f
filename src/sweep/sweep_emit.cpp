#include "sweep/sweep_emit.h"

#include <cctype>
#include <sstream>

namespace gyrophase::sweep {
namespace {

std::string Joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += " " + ShellQuote(w);
  return out;
}

}  // namespace

std::string ShellQuote(std::string_view word) {
  bool plain = !word.empty();
  for (char c : word)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string_view("_./:=+,@%-").find(c) != std::string_view::npos);
  if (plain) return std::string(word);
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string PartPath(const std::string& parts, std::size_t k, std::size_t n) {
  return parts + "/part-" + std::to_string(k) + "-of-" + std::to_string(n) + ".json";
}

std::string EmitScript(const EmitRequest& r) {
  const std::string n = std::to_string(r.shards);
  const std::string exe = ShellQuote(r.executable);
  const std::string sweep = exe + " sweep" + Joined(r.arguments);
  const std::string parts = ShellQuote(r.parts);
  const std::string merge =
      exe + " sweep-merge " + parts + "/part-*-of-" + n + ".json -o " + ShellQuote(r.output);
  std::ostringstream s;
  s << "#!/usr/bin/env bash\n"
    << "# gyrophase sweep, request " << r.request_hash << "\n";
  if (r.engine == EmitEngine::kParallel) {
    s << "# " << n << " shards through GNU parallel, then their merge into " << r.output << ".\n"
      << "# Rerunning it skips the shards whose part is complete.\n"
      << "set -euo pipefail\n"
      << "mkdir -p " << parts << "\n"
      << "parallel -q --halt now,fail=1 --jobs \"${GYROPHASE_PARALLEL_JOBS:-100%}\" " << sweep
      << " --jobs 1 --shard '{}/" << n << "' -o " << parts << "/part-'{}'-of-" << n
      << ".json ::: $(seq 0 " << r.shards - 1 << ")\n"
      << merge << "\n";
    return s.str();
  }
  const std::string name = "gyrophase-" + r.request_hash.substr(0, 12);
  s << "# Submits a Slurm job array of " << n << " shards and their merge into " << r.output
    << "\n# (a job that starts when every shard has succeeded). Run it with bash from the folder\n"
    << "# to work in; rerunning it skips the shards whose part is complete.\n"
    << "set -euo pipefail\n"
    << "mkdir -p " << parts << "\n"
    << "array=$(sbatch --parsable --job-name=" << name << " --array=0-" << r.shards - 1
    << " --output=" << parts << "/slurm-%A_%a.out <<'GYROPHASE_SHARD'\n"
    << "#!/usr/bin/env bash\n"
    << "set -euo pipefail\n"
    << "exec " << sweep << " --jobs \"${SLURM_CPUS_PER_TASK:-1}\" --shard \"${SLURM_ARRAY_TASK_ID}/"
    << n << "\" -o " << parts << "/part-\"${SLURM_ARRAY_TASK_ID}\"-of-" << n << ".json\n"
    << "GYROPHASE_SHARD\n"
    << ")\n"
    << "merge=$(sbatch --parsable --job-name=" << name
    << "-merge --dependency=afterok:\"${array%%;*}\""
    << " --output=" << parts << "/slurm-merge-%j.out <<'GYROPHASE_MERGE'\n"
    << "#!/usr/bin/env bash\n"
    << "set -euo pipefail\n"
    << "exec " << merge << "\n"
    << "GYROPHASE_MERGE\n"
    << ")\n"
    << "echo \"submitted the array ${array%%;*} (" << n
    << " shards) and the merge ${merge%%;*}\"\n";
  return s.str();
}

}  // namespace gyrophase::sweep

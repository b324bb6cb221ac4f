#pragma once
// Scripts that run a sweep's shards on engines users already have (gyrophase sweep --emit):
//   parallel  a bash script running the N shards through GNU parallel (-q: the words reach
//             gyrophase as written; one job per core,
//             --halt now,fail=1), then sweep-merge
//   slurm     a bash script that submits a Slurm job array (sbatch --array=0-(N-1), one task
//             per shard, --jobs from SLURM_CPUS_PER_TASK) and the merge as a job that depends on
//             it (--dependency=afterok); run it with bash from the folder to work in
// Parts are written as PARTS/part-K-of-N.json; a shard whose part is already complete is
// skipped (gyrophase sweep --shard), so rerunning a script resumes it.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace gyrophase::sweep {

enum class EmitEngine { kParallel, kSlurm };

struct EmitRequest {
  EmitEngine engine = EmitEngine::kParallel;
  std::string executable;              // absolute path of gyrophase
  std::vector<std::string> arguments;  // of `gyrophase sweep` for the request, without the
                                       // shard, output and --jobs options
  std::size_t shards = 1;
  std::string parts;   // folder of the parts
  std::string output;  // the merged table (FILE.csv | FILE.json)
  std::string request_hash;
};

// A word quoted for bash: unchanged when it is only [A-Za-z0-9_./:=+,@%-], else in single
// quotes (a ' inside as '\'').
std::string ShellQuote(std::string_view word);

// The part of shard K of N in `parts`: PARTS/part-K-of-N.json.
std::string PartPath(const std::string& parts, std::size_t k, std::size_t n);

std::string EmitScript(const EmitRequest& request);

}  // namespace gyrophase::sweep

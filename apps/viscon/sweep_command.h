// `viscon sweep`: the cases of a sweep file (docs/SWEEP_FORMAT.md) planned and simulated,
// one shard of them per run; `viscon sweep merge` joins the shards into one table.
#pragma once

#include <string>

namespace viscon::app {

struct SweepArgs {
  static constexpr int kMaxShards = 100000;

  std::string spec;            ///< sweep file (YAML)
  std::string shard = "0/1";   ///< "i/N": the cases c with c mod N = i
  std::string out;             ///< folder of the shard files (created when missing)
  int threads = 0;             ///< Monte Carlo worker threads; 0: one per core
  long long print_scene = -1;  ///< >= 0: print this case's scene file and run nothing
  bool quiet = false;
};

struct SweepMergeArgs {
  std::string dir;  ///< folder of the shard files; table.csv and table.json go there
  bool quiet = false;
};

/// Runs the shard's cases that its file in `out` does not hold yet, writing the file
/// again (atomically) after each case. Returns 0 when every case of the shard is done;
/// throws InputError for bad input (exit 2). A signal ends it at once (exit 130), keeping
/// the cases finished so far.
int runSweep(const SweepArgs& args);

/// Reads every shard file in `dir` and writes table.csv and table.json. Returns 0;
/// throws InputError when a file is malformed, shards of different sweeps are mixed, or a
/// case has no result (naming the first missing cases).
int runSweepMerge(const SweepMergeArgs& args);

}  // namespace viscon::app

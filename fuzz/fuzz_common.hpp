#pragma once
// The small world every file fuzzer uses: its sizes keep each input short and each run fast.

#include <string>
#include <vector>

namespace autotelic::fuzz {

/// --set overrides of the fuzzers' config (also used to make the seed corpus).
inline std::vector<std::string> small_overrides() {
  return {"camera.width=8",   "camera.height=2", "camera.rays=16",    "camera.blob_rows=12",
          "network.hidden=4", "run.trials=3",    "record.trials=\"\""};
}

}  // namespace autotelic::fuzz

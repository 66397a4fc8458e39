#pragma once
// The default demo (`./run.sh`, `seeksim demo`):
//   1. every shipped scene rendered from each of its cameras, with its sensor
//      model and previews, into OUT/<scene>/<camera>/;
//   2. the green-box detector trained in simulation (OUT/green_box_model,
//      reused when present) and a few closed-loop ST12 search trials with
//      per-trial JSON and the ROC under OUT/green_box_run/, ending in a scorecard;
//   3. seed 000's handle-drawer and pointing-hand detection on a few seeded
//      frames with and without the target, scored against ground truth, with
//      overlays under OUT/<target>_detection/.

#include <cstdint>
#include <ostream>
#include <string>

namespace seeksim::scenarios {

struct DemoOptions {
  std::string out = "out/demo";
  std::uint64_t seed = 1;
  int trials = 6;
};

// Returns the number of frames rendered; prints progress and the scorecard to `log`.
int RunDemo(const DemoOptions& options, std::ostream& log);

}  // namespace seeksim::scenarios

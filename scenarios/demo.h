#pragma once
// The default demo (`./run.sh`, `seeksim demo`): every shipped scene rendered
// from each of its cameras, with its sensor model, into OUT/<scene>/<camera>/.
// Later issues turn it into the closed-loop runs.

#include <cstdint>
#include <ostream>
#include <string>

namespace seeksim::scenarios {

// Returns the number of frames written; prints one line per frame to `log`.
int RunDemo(const std::string& out, std::uint64_t seed, std::ostream& log);

}  // namespace seeksim::scenarios

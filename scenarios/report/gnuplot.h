#pragma once
// Plots with gnuplot (Debian's gnuplot-nox): the caller gives the plot
// commands; the PNG terminal, the temporary output and the rename into place
// are done here, so a failed plot never leaves a half-written PNG.

#include <string>

namespace seeksim::scenarios {

// Runs `commands` (everything after `set terminal` / `set output`) and writes `png` (width x height).
// Throws naming the PNG when gnuplot fails or is missing.
void RunGnuplot(const std::string& commands, const std::string& png, int width = 640, int height = 480);

}  // namespace seeksim::scenarios

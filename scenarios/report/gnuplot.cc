#include "scenarios/report/gnuplot.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {

void RunGnuplot(const std::string& commands, const std::string& png, int width, int height) {
  const std::string script = png + ".gp";
  const std::string tmp = png + ".tmp.png";
  std::ostringstream gp;
  gp << "set terminal pngcairo noenhanced size " << width << "," << height << "\nset output '" << tmp << "'\n" << commands;
  sim::WriteTextAtomically(gp.str(), script);
  const int status = std::system(("gnuplot '" + script + "' 2>&1").c_str());
  std::filesystem::remove(script);
  if (status != 0 || !std::filesystem::exists(tmp)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    SEEKSIM_THROW("gnuplot failed (status " << status << ") writing '" << png << "' (install gnuplot-nox)");
  }
  std::filesystem::rename(tmp, png);
}

}  // namespace seeksim::scenarios

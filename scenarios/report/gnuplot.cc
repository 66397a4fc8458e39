#include "scenarios/report/gnuplot.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::scenarios {

void RunGnuplot(const std::string& commands, const std::string& png, int width, int height) {
  const std::string tmp = sim::OutputTemporaryPath(png, "", ".tmp.png");
  const std::string script = tmp + ".gp", messages = tmp + ".gp.log";
  std::ostringstream gp;
  gp << "set terminal pngcairo noenhanced size " << width << "," << height << "\nset output '" << tmp << "'\n" << commands;
  sim::WriteTextAtomically(gp.str(), script);
  const int status = std::system(("gnuplot '" + script + "' >'" + messages + "' 2>&1").c_str());
  std::error_code ec;
  std::filesystem::remove(script, ec);
  std::string said;
  if (std::filesystem::is_regular_file(messages, ec)) said = sim::ReadTextFile(messages, "gnuplot's messages", 1 << 20);
  std::filesystem::remove(messages, ec);
  if (status == 0 && std::filesystem::is_regular_file(tmp, ec) && std::filesystem::file_size(tmp, ec) > 0) {
    return sim::CommitTemporaryFile(tmp, png, true);
  }
  std::filesystem::remove(tmp, ec);
  const bool installed = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  SEEKSIM_THROW_UNLESS(installed, "cannot draw '" << png << "': gnuplot is not installed (./run.sh installs gnuplot-nox)");
  // gnuplot's own last words say what it disliked (an empty or all-NaN column, a bad range).
  while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
  const size_t last_line = said.rfind('\n');
  SEEKSIM_THROW("gnuplot failed (status " << status << ") drawing '" << png << "'"
                                         << (said.empty() ? "" : ": " + said.substr(last_line == std::string::npos ? 0 : last_line + 1)));
}

}  // namespace seeksim::scenarios

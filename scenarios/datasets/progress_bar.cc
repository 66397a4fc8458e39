#include "scenarios/datasets/progress_bar.h"

#include <cstdio>

namespace seeksim::scenarios {

ProgressBar::ProgressBar(std::ostream& out, std::string what, int total, int already, bool terminal)
    : out_(out), what_(std::move(what)), total_(total), already_(already), terminal_(terminal),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::Update(int done) {
  const int tenth = total_ > 0 ? 10 * done / total_ : 10;
  if (!terminal_ && tenth == last_tenth_) return;
  last_tenth_ = tenth;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = s > 0 ? (done - already_) / s : 0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0;
  char bar[21] = {};
  for (int i = 0; i < 20; ++i) bar[i] = i < 20 * done / std::max(1, total_) ? '#' : '.';
  char line[200];
  std::snprintf(line, sizeof line, "[%s] %d/%d %s  %.1f/s  ETA %.0f s", bar, done, total_, what_.c_str(), rate, eta);
  out_ << (terminal_ ? "\r" : "") << line << (terminal_ ? "" : "\n") << std::flush;
}

void ProgressBar::Finish() {
  if (terminal_) out_ << "\n" << std::flush;
}

}  // namespace seeksim::scenarios

#include "scenarios/training/training_tables.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace seeksim::scenarios {
namespace fusion = detector::fusion;

std::string SamplesCsv(const std::vector<ScoreSample>& samples) {
  std::ostringstream os;
  os << "colour,shape,texture,texture_read,visible,present,lookalike,view_height_m\n";
  char line[160];
  for (const ScoreSample& x : samples) {
    std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%d,%.4f,%d,%d,%.4f\n", x.scores.colour, x.scores.shape, x.scores.texture,
                  x.scores.texture_read ? 1 : 0, x.scores.visible,
                  x.present ? 1 : 0, x.lookalike ? 1 : 0, x.view_height);
    os << line;
  }
  return os.str();
}

std::string FormatSensorOrder(const fusion::SensorOrder& o) {
  char line[256];
  std::snprintf(line, sizeof line, "sensor order (%s): %s; %ld of %d samples settled before their last sensor, %.3f of every sensor's time\n",
                o.policy == "greedy" ? "Algorithm 2" : o.policy.c_str(), o.Names().c_str(), o.replay.settled_early,
                o.replay.samples, o.replay.seconds / std::max(o.replay.all_seconds, 1e-12));
  return line;
}

std::string FormatScoreQuantiles(const std::vector<ScoreSample>& samples) {
  std::ostringstream os;
  char line[256];
  os << "score quantiles (10% / 50% / 90%)\n";
  for (int s = 0; s < fusion::kNumSensors; ++s) {
    for (int present = 1; present >= 0; --present) {
      std::vector<double> v;
      for (const ScoreSample& x : samples) {
        const std::optional<double> reading = x.scores.reading(s);
        if (x.present == (present == 1) && reading) v.push_back(*reading);
      }
      if (v.empty()) continue;
      std::sort(v.begin(), v.end());
      auto q = [&](double f) { return v[std::min(v.size() - 1, static_cast<size_t>(f * v.size()))]; };
      std::snprintf(line, sizeof line, "  %-8s O=%c  %.3f / %.3f / %.3f  (n=%zu)\n", fusion::kSensorNames[s],
                    present ? 'T' : 'F', q(0.1), q(0.5), q(0.9), v.size());
      os << line;
    }
  }
  return os.str();
}

namespace {

// Seed 001's Tables 1-3, rows T then F (3000 training images a row).
constexpr double kPaperCounts[3][2][4] = {{{12, 21, 74, 2893}, {2886, 78, 23, 13}},
                                          {{11, 18, 54, 2917}, {2904, 71, 19, 6}},
                                          {{7, 13, 42, 2938}, {2929, 55, 12, 4}}};

std::array<double, 4> Normalized(const std::array<double, 4>& row) {
  double total = 0;
  for (double x : row) total += x;
  std::array<double, 4> out{};
  for (int l = 0; l < 4; ++l) out[l] = total > 0 ? row[l] / total : 0.0;
  return out;
}

nlohmann::json RowsJson(const CptBesidePaper::Rows& rows) { return {{"T", rows[0]}, {"F", rows[1]}}; }

}  // namespace

std::array<CptBesidePaper, 3> CompareWithPaper(const fusion::BayesNet& cpt) {
  static_assert(fusion::kNumLevels == 4 && fusion::kNumSensors == 3);
  std::array<CptBesidePaper, 3> out;
  for (int s = 0; s < 3; ++s) {
    for (int row = 0; row < 2; ++row) {
      const int o = row == 0 ? 1 : 0;  // counts()[s][o]: o = 1 the box there
      std::array<double, 4> paper{};
      for (int l = 0; l < 4; ++l) out[s].counts[row][l] = cpt.counts()[s][o][l], paper[l] = kPaperCounts[s][row][l];
      out[s].normalized[row] = Normalized(out[s].counts[row]);
      out[s].paper[row] = Normalized(paper);
      for (int l = 0; l < 4; ++l) out[s].difference[row][l] = out[s].normalized[row][l] - out[s].paper[row][l];
    }
  }
  return out;
}

nlohmann::json CptBesidePaperJson(const fusion::BayesNet& cpt) {
  const std::array<CptBesidePaper, 3> tables = CompareWithPaper(cpt);
  nlohmann::json j;
  const char* keys[] = {"cpt_colour", "cpt_shape", "cpt_texture"};
  for (int s = 0; s < 3; ++s) {
    nlohmann::json t = RowsJson(tables[s].normalized);
    t["paper"] = RowsJson(tables[s].paper);
    t["difference"] = RowsJson(tables[s].difference);
    t["counts"] = RowsJson(tables[s].counts);
    t["levels"] = fusion::kLevelNames;
    j[keys[s]] = t;
  }
  return j;
}

std::string FormatCptTables(const fusion::BayesNet& cpt) {
  std::ostringstream os;
  const char* titles[] = {"Table 1: CPT counts for Color matching", "Table 2: CPT counts for Shape matching",
                          "Table 3: CPT counts for Texture matching"};
  const char prefix[] = {'C', 'S', 'T'};
  const std::array<CptBesidePaper, 3> tables = CompareWithPaper(cpt);
  char line[256];
  auto cells = [&](const std::array<double, 4>& row, const char* format) {
    for (double x : row) {
      std::snprintf(line, sizeof line, format, x);
      os << line;
    }
  };
  for (int s = 0; s < fusion::kNumSensors; ++s) {
    os << titles[s] << " (counts; the row normalized; the paper's row normalized; normalized - paper)\n";
    std::snprintf(line, sizeof line, "%-7s", "Object");
    os << line;
    for (int l = 0; l < fusion::kNumLevels; ++l) {
      std::snprintf(line, sizeof line, " %c_%-9s", prefix[s], fusion::kLevelNames[l]);
      os << line;
    }
    os << " | normalized              | paper                   | difference\n";
    for (int row = 0; row < 2; ++row) {
      std::snprintf(line, sizeof line, "%-7s", row == 0 ? "T" : "F");
      os << line;
      cells(tables[s].counts[row], " %11.0f");
      os << " |";
      cells(tables[s].normalized[row], " %5.3f");
      os << " |";
      cells(tables[s].paper[row], " %5.3f");
      os << " |";
      cells(tables[s].difference[row], " %+6.3f");
      os << "\n";
    }
    os << "\n";
  }
  os << "Partial views (the blob fills less of its fitted silhouette than the cut; counts T / F per level"
     << (cpt.has_partial() ? "" : "; not both classes, so judged by the tables above") << ")\n";
  for (int s = 0; s < fusion::kNumSensors; ++s) {
    std::snprintf(line, sizeof line, "  %-8s", fusion::kSensorNames[s]);
    os << line;
    for (int l = 0; l < fusion::kNumLevels; ++l) {
      std::snprintf(line, sizeof line, " %c_%s %.0f / %.0f", prefix[s], fusion::kLevelNames[l], cpt.counts(true)[s][1][l],
                    cpt.counts(true)[s][0][l]);
      os << line;
    }
    os << "\n";
  }
  os << "\n";
  return os.str();
}

}  // namespace seeksim::scenarios

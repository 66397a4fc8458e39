#include "scenarios/trials/tuning.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>
#include <tuple>

#include "scenarios/datasets/worker_processes.h"
#include "scenarios/experiments/build_info.h"
#include "sim/json_fields.h"
#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

namespace {

std::string Describe(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::ostringstream os;
  for (size_t k = 0; k < names.size(); ++k) os << (k ? " " : "") << names[k] << "=" << values[k];
  return os.str();
}

nlohmann::json PointJson(const TunePoint& p) {
  return {{"values", p.values}, {"success_rate", p.score.success_rate}, {"snapshots_mean", p.score.snapshots_mean},
          {"error_mm_median", p.score.error_mm_median}, {"trial_errors", p.score.trial_errors}, {"wall_s", p.wall_s}};
}

// A worker's point: the values, its scorecard and its time.
nlohmann::json ShardPointJson(const TunePoint& p) {
  return {{"values", p.values}, {"score", ScorecardJson(p.score)}, {"wall_s", p.wall_s}};
}

TunePoint ShardPointFromJson(const nlohmann::json& j, const std::string& source) {
  TunePoint p;
  p.values = j.at("values").get<std::vector<double>>();
  p.score = ScorecardFromJson(j.at("score"), source);
  p.wall_s = j.at("wall_s");
  return p;
}

// The grid's points that the experiment takes, in grid order; the others listed in `skipped`.
std::vector<std::pair<std::vector<double>, std::unique_ptr<Experiment>>> ValidPoints(const Experiment& base,
                                                                                    const std::vector<SweptParameter>& params,
                                                                                    const std::vector<std::string>& names,
                                                                                    std::vector<std::string>& skipped) {
  std::vector<std::pair<std::vector<double>, std::unique_ptr<Experiment>>> valid;
  for (const std::vector<double>& values : GridPoints(params)) {
    std::vector<ParameterValue> point;
    for (size_t k = 0; k < values.size(); ++k) point.push_back({params[k].name, values[k]});
    try {
      valid.emplace_back(values, base.At(point));
    } catch (const Error& e) {
      skipped.push_back(Describe(names, values) + ": " + e.what());
    }
  }
  SEEKSIM_THROW_UNLESS(!valid.empty(), "tune: no valid point in the grid (" << skipped.front() << ")");
  return valid;
}

// The points run by `workers` processes of this binary, each a shard; their points in grid order.
std::vector<TunePoint> RunInWorkers(const TuneOptions& o, int trials, size_t points) {
  const std::string dir = ScratchDirectory("seeksim_tune_");
  std::vector<std::vector<std::string>> args;
  for (int w = 0; w < o.workers; ++w) {
    std::vector<std::string> a = {"tune", "--scenario", o.scenario, "--trials", std::to_string(trials),
                                  "--shard", std::to_string(w) + "/" + std::to_string(o.workers),
                                  "--shard-out", dir + "/" + std::to_string(w) + ".json"};
    for (const auto& [flag, value] : {std::pair{"--model", o.model_dir}, std::pair{"--dataset", o.dataset}}) {
      if (value.empty()) continue;
      a.push_back(flag);
      a.push_back(value);
    }
    for (const SweptParameter& p : o.params) {
      std::ostringstream values;
      for (size_t k = 0; k < p.values.size(); ++k) values << (k ? "," : "") << std::setprecision(17) << p.values[k];
      a.push_back("--param");
      a.push_back(p.name + "=" + values.str());
    }
    args.push_back(a);
  }
  std::vector<TunePoint> result(points);
  try {
    RunWorkers(args);
    for (int w = 0; w < o.workers; ++w) {
      const std::string file = dir + "/" + std::to_string(w) + ".json";
      const nlohmann::json j = json::ReadOrderedFile(file);
      const std::vector<int> indices = j.at("indices");
      for (size_t k = 0; k < indices.size(); ++k) result.at(indices[k]) = ShardPointFromJson(j.at("points")[k], file);
    }
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
  return result;
}

}  // namespace

std::vector<std::vector<double>> GridPoints(const std::vector<SweptParameter>& params) {
  std::vector<std::vector<double>> grid = {{}};
  for (const SweptParameter& p : params) {
    SEEKSIM_THROW_UNLESS(!p.values.empty(), "--param " << p.name << ": no values");
    std::vector<std::vector<double>> next;
    for (const auto& g : grid) {
      for (double v : p.values) {
        next.push_back(g);
        next.back().push_back(v);
      }
    }
    grid = std::move(next);
  }
  return grid;
}

int ParetoAndRecommend(std::vector<TunePoint>& points) {
  // A point that found nothing has no error to speak of (its median reads 0): it counts as the worst.
  auto error = [](const TunePoint& p) { return p.score.success_rate > 0 ? p.score.error_mm_median : INFINITY; };
  auto dominates = [&](const TunePoint& a, const TunePoint& b) {
    const bool no_worse = a.score.success_rate >= b.score.success_rate && a.score.snapshots_mean <= b.score.snapshots_mean && error(a) <= error(b);
    const bool better = a.score.success_rate > b.score.success_rate || a.score.snapshots_mean < b.score.snapshots_mean || error(a) < error(b);
    return no_worse && better;
  };
  int best = -1;
  for (size_t i = 0; i < points.size(); ++i) {
    points[i].pareto = true;
    for (size_t j = 0; j < points.size() && points[i].pareto; ++j) points[i].pareto = !dominates(points[j], points[i]);
    if (!points[i].pareto) continue;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const TunePoint& b = points[best];
    const TunePoint& p = points[i];
    if (p.score.success_rate != b.score.success_rate ? p.score.success_rate > b.score.success_rate
        : p.score.snapshots_mean != b.score.snapshots_mean ? p.score.snapshots_mean < b.score.snapshots_mean
                                               : error(p) < error(b)) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

int DistinctFrontPoints(const std::vector<TunePoint>& points) {
  std::set<std::tuple<double, double, double>> scores;
  for (const TunePoint& p : points) {
    if (p.pareto) scores.emplace(p.score.success_rate, p.score.snapshots_mean, p.score.error_mm_median);
  }
  return static_cast<int>(scores.size());
}

TuneReport RunTune(Experiment& base, const TuneOptions& o, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(!o.params.empty(), "tune: give at least one --param NAME=VALUES");
  SEEKSIM_THROW_UNLESS(o.workers >= 1 && o.workers <= 64, "--workers = " << o.workers << " must be in [1, 64]");
  const auto t0 = std::chrono::steady_clock::now();
  TuneReport report;
  report.scenario = base.name();
  report.seed = base.seed();
  report.trials = base.trials();
  report.workers = o.workers;
  std::vector<std::string> canonical;
  for (const SweptParameter& p : o.params) {
    const std::string one = base.CheckParameter(p.name);
    for (size_t k = 0; k < canonical.size(); ++k) {
      SEEKSIM_THROW_UNLESS(canonical[k] != one, "tune: --param " << p.name << " and --param " << report.names[k]
                                                                 << " are the same parameter; give it once");
    }
    canonical.push_back(one);
    report.names.push_back(p.name);
  }
  base.PrepareGrid(report.names, progress);
  auto valid = ValidPoints(base, o.params, report.names, report.skipped);
  if (o.workers > 1) {
    report.points = RunInWorkers(o, base.trials(), valid.size());
  } else {
    nlohmann::json shard_points = nlohmann::json::array(), shard_indices = nlohmann::json::array();
    for (size_t i = 0; i < valid.size(); ++i) {
      if (static_cast<int>(i % o.shard_count) != o.shard_index) continue;
      const auto p0 = std::chrono::steady_clock::now();
      std::ostringstream quiet;
      TunePoint p{valid[i].first, valid[i].second->Run(quiet).score};
      p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
      progress << "  " << Describe(report.names, p.values) << ": success " << p.score.success_rate << ", snapshots "
               << p.score.snapshots_mean << ", error " << p.score.error_mm_median << " mm (" << p.wall_s << " s)\n"
               << std::flush;
      shard_points.push_back(ShardPointJson(p));
      shard_indices.push_back(i);
      report.points.push_back(p);
    }
    if (!o.shard_out.empty()) {
      sim::WriteTextAtomically(nlohmann::json{{"indices", shard_indices}, {"points", shard_points}}.dump() + "\n", o.shard_out);
    }
  }
  report.recommended = ParetoAndRecommend(report.points);
  report.front_distinct = DistinctFrontPoints(report.points);
  for (const TunePoint& p : report.points) report.points_wall_s += p.wall_s;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

std::string TuneCsv(const TuneReport& r) {
  std::ostringstream os;
  os << std::setprecision(10);
  for (const std::string& n : r.names) os << n << ",";
  os << "success_rate,snapshots_mean,error_mm_median,trial_errors,pareto\n";
  for (const TunePoint& p : r.points) {
    for (double v : p.values) os << v << ",";
    os << p.score.success_rate << "," << p.score.snapshots_mean << "," << p.score.error_mm_median << "," << p.score.trial_errors << ","
       << (p.pareto ? 1 : 0) << "\n";
  }
  return os.str();
}

std::string FormatTune(const TuneReport& r) {
  std::ostringstream os;
  os << r.scenario << ": " << r.points.size() << " points x " << r.trials << " trials (seed " << r.seed << "), "
     << r.workers << " worker(s)\n";
  for (const std::string& s : r.skipped) os << "  left out: " << s << "\n";
  os << "  Pareto front (snapshots, error, success): " << r.front_distinct << " distinct point(s)\n";
  char line[256];
  std::snprintf(line, sizeof line, "    %-48s %9s %10s %9s\n", "setting", "success", "snapshots", "error mm");
  os << line;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const TunePoint& p = r.points[i];
    if (!p.pareto) continue;
    std::snprintf(line, sizeof line, "    %-48s %9.3f %10.2f %9.2f%s\n", Describe(r.names, p.values).c_str(), p.score.success_rate,
                  p.score.snapshots_mean, p.score.error_mm_median, static_cast<int>(i) == r.recommended ? "   <- recommended" : "");
    os << line;
  }
  if (r.recommended >= 0) os << "  recommended: " << Describe(r.names, r.points[r.recommended].values) << "\n";
  std::snprintf(line, sizeof line, "  wall %.1f s; the points took %.1f s; speed-up over one worker %.2f\n", r.wall_s,
                r.points_wall_s, r.wall_s > 0 ? r.points_wall_s / r.wall_s : 0.0);
  os << line;
  return os.str();
}

nlohmann::json TuneJson(const TuneReport& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const TunePoint& p : r.points) {
    nlohmann::json j = PointJson(p);
    j["pareto"] = p.pareto;
    points.push_back(j);
  }
  nlohmann::json recommended;
  if (r.recommended >= 0) {
    for (size_t k = 0; k < r.names.size(); ++k) recommended[r.names[k]] = r.points[r.recommended].values[k];
  }
  return {{"schema_version", 1}, {"git_revision", kGitRevision}, {"scenario", r.scenario}, {"seed", r.seed},
          {"trials", r.trials}, {"workers", r.workers}, {"parameters", r.names}, {"points", points},
          {"skipped", r.skipped}, {"recommended", recommended}, {"front_distinct", r.front_distinct}, {"wall_s", r.wall_s}, {"points_wall_s", r.points_wall_s},
          {"speedup", r.wall_s > 0 ? r.points_wall_s / r.wall_s : 0.0}};
}

}  // namespace seeksim::scenarios

#include "scenarios/trials/tuning.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "detector/graph/template_graph.h"
#include "scenarios/training/dataset_training.h"
#include "scenarios/experiments/detection_scenario.h"
#include "scenarios/trials/detection_trials.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/experiments/green_box_scenario.h"
#include "scenarios/trials/green_box_trials.h"
#include "scenarios/datasets/worker_processes.h"
#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

namespace {

// The detector's discretization cut-offs: SENSOR_LEVEL, e.g. colour_found.
const char* const kSensors[] = {"colour", "shape", "texture"};
const char* const kLevels[] = {"unlikely", "likely", "found"};

// The colour test's HSV bounds: hsv_lower_h ... hsv_upper_v (OpenCV units: H 0-180, S and V 0-255).
int HsvChannel(const std::string& name) {
  for (int c = 0; c < 3; ++c) {
    for (const char* side : {"lower", "upper"}) {
      if (name == std::string("hsv_") + side + "_" + "hsv"[c]) return c;
    }
  }
  return -1;
}

bool IsDetectorParameter(const std::string& name) {
  if (HsvChannel(name) >= 0) return true;
  for (const char* s : kSensors) {
    for (const char* l : kLevels) {
      if (name == std::string(s) + "_" + l) return true;
    }
  }
  return false;
}

std::string Canonical(const std::string& name) {
  if (name == "MAXDEPTH" || name == "max_depth") return "max_depth";
  if (name == "MaxProbValue" || name == "max_prob") return "max_prob";
  if (name == "MinProbValue" || name == "min_prob") return "min_prob";
  if (name == "max_snapshots" || name == "initial_splits" || name == "margin" || IsDetectorParameter(name)) return name;
  SEEKSIM_THROW("--param " << name << ": not a tunable parameter (MAXDEPTH, MaxProbValue, MinProbValue, max_snapshots, "
                              "initial_splits, margin, a cut-off SENSOR_LEVEL: colour|shape|texture _ "
                              "unlikely|likely|found, or a colour bound hsv_lower_h ... hsv_upper_v)");
}

void ApplyDetectorParameter(detector::fusion::FusionModel& m, const std::string& name, double v) {
  if (const int c = HsvChannel(name); c >= 0) {
    (name.find("lower") != std::string::npos ? m.colour.lower : m.colour.upper)[c] = v;
    return;
  }
  detector::fusion::FusionOptions& f = m.options;
  const std::string sensor = name.substr(0, name.find('_')), level = name.substr(name.find('_') + 1);
  detector::fusion::LevelThresholds& t = sensor == "colour" ? f.colour : sensor == "shape" ? f.shape : f.texture;
  (level == "unlikely" ? t.unlikely : level == "likely" ? t.likely : t.found) = v;
}

void Apply(GreenBoxTrialOptions& o, const std::string& name, double v) {
  const std::string n = Canonical(name);
  if (IsDetectorParameter(n)) return;  // the detector's model: see RunPoint
  auto integer = [&](double x) {
    SEEKSIM_THROW_UNLESS(x == std::floor(x), "--param " << name << " = " << x << " must be an integer");
    return static_cast<int>(x);
  };
  if (n == "max_depth") o.search.max_depth = integer(v);
  if (n == "max_prob") o.search.max_prob = v;
  if (n == "min_prob") o.search.min_prob = v;
  if (n == "max_snapshots") o.search.max_snapshots = integer(v);
  if (n == "initial_splits") o.search.initial_splits = integer(v);
  if (n == "margin") o.search.margin = v;
}

// Sets NODE.TYPE.FIELD[i] of a template graph (an edge's NODE is "a-b"); throws naming the parameter
// when the node, the constraint or the field is not in the template.
void SetTemplateParameter(YAML::Node& root, const std::string& name, double value) {
  const size_t a = name.find('.'), b = name.find('.', a + 1);
  SEEKSIM_THROW_UNLESS(a != std::string::npos && b != std::string::npos,
                       "--param " << name << ": a constraint threshold is NODE.TYPE.FIELD or NODE.TYPE.FIELD[i]");
  const std::string node = name.substr(0, a), type = name.substr(a + 1, b - a - 1);
  std::string field = name.substr(b + 1);
  int index = -1;
  if (const size_t br = field.find('['); br != std::string::npos) {
    index = std::atoi(field.c_str() + br + 1);
    field = field.substr(0, br);
  }
  YAML::Node constraints;
  if (node.find('-') == std::string::npos) {
    SEEKSIM_THROW_UNLESS(root["nodes"] && root["nodes"][node], "--param " << name << ": the template has no node '" << node << "'");
    constraints = root["nodes"][node]["constraints"];
  } else {
    const std::string first = node.substr(0, node.find('-')), second = node.substr(node.find('-') + 1);
    for (YAML::Node edge : root["edges"]) {
      if (edge["nodes"][0].as<std::string>() == first && edge["nodes"][1].as<std::string>() == second) constraints = edge["constraints"];
    }
    SEEKSIM_THROW_UNLESS(constraints, "--param " << name << ": the template has no edge " << first << "-" << second);
  }
  for (YAML::Node c : constraints) {
    if (c["type"].as<std::string>() != type) continue;
    SEEKSIM_THROW_UNLESS(c[field], "--param " << name << ": constraint " << type << " of " << node << " has no field '" << field << "'");
    if (index < 0) {
      SEEKSIM_THROW_UNLESS(c[field].IsScalar(), "--param " << name << ": field '" << field << "' is a list; name an element [i]");
      c[field] = value;
    } else {
      SEEKSIM_THROW_UNLESS(c[field].IsSequence() && index < static_cast<int>(c[field].size()),
                           "--param " << name << ": field '" << field << "' has no element " << index);
      c[field][index] = value;
    }
    return;
  }
  SEEKSIM_THROW("--param " << name << ": node " << node << " has no " << type << " constraint");
}

// The template with the point's thresholds, as YAML text (parsed by TargetTemplates to validate it).
std::string TemplateFor(const std::string& target, const std::vector<SweptParameter>& params, const std::vector<double>& values) {
  YAML::Node root = YAML::LoadFile(detector::graph::ShippedTemplatePath(target));
  for (size_t k = 0; k < params.size(); ++k) SetTemplateParameter(root, params[k].name, values[k]);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

TunePoint DetectionPoint(const DetectionScenario& base, const std::vector<SweptParameter>& params,
                         const std::vector<double>& values, const std::string& dir) {
  DetectionScenario d = base;
  fs::create_directories(dir);
  d.template_file = dir + "/" + base.target + ".yaml";
  sim::WriteTextAtomically(TemplateFor(base.target, params, values), d.template_file);
  std::ostringstream quiet;
  const DetectionSummary s = RunDetectionTrials(d, quiet);
  fs::remove_all(dir);
  TunePoint p;
  p.values = values;
  p.success_rate = s.success_rate;
  p.snapshots_mean = s.views_mean;
  p.error_mm_median = s.error_mm_median;
  p.trial_errors = s.trial_errors;
  return p;
}

bool AnyDetectorParameter(const std::vector<SweptParameter>& params) {
  for (const SweptParameter& p : params) {
    if (IsDetectorParameter(p.name)) return true;
  }
  return false;
}

std::string Describe(const std::vector<std::string>& names, const std::vector<double>& values) {
  std::ostringstream os;
  for (size_t k = 0; k < names.size(); ++k) os << (k ? " " : "") << names[k] << "=" << values[k];
  return os.str();
}

nlohmann::json PointJson(const TunePoint& p) {
  return {{"values", p.values}, {"success_rate", p.success_rate}, {"snapshots_mean", p.snapshots_mean},
          {"error_mm_median", p.error_mm_median}, {"trial_errors", p.trial_errors}, {"wall_s", p.wall_s}};
}

TunePoint PointFromJson(const nlohmann::json& j) {
  TunePoint p;
  p.values = j.at("values").get<std::vector<double>>();
  p.success_rate = j.at("success_rate");
  p.snapshots_mean = j.at("snapshots_mean");
  p.error_mm_median = j.at("error_mm_median");
  p.trial_errors = j.at("trial_errors");
  p.wall_s = j.at("wall_s");
  return p;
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
  auto error = [](const TunePoint& p) { return p.success_rate > 0 ? p.error_mm_median : INFINITY; };
  auto dominates = [&](const TunePoint& a, const TunePoint& b) {
    const bool no_worse = a.success_rate >= b.success_rate && a.snapshots_mean <= b.snapshots_mean && error(a) <= error(b);
    const bool better = a.success_rate > b.success_rate || a.snapshots_mean < b.snapshots_mean || error(a) < error(b);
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
    if (p.success_rate != b.success_rate ? p.success_rate > b.success_rate
        : p.snapshots_mean != b.snapshots_mean ? p.snapshots_mean < b.snapshots_mean
                                               : error(p) < error(b)) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

TuneReport RunTune(const TuneOptions& o, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(!o.params.empty(), "tune: give at least one --param NAME=VALUES");
  SEEKSIM_THROW_UNLESS(o.workers >= 1 && o.workers <= 64, "--workers = " << o.workers << " must be in [1, 64]");
  const auto t0 = std::chrono::steady_clock::now();
  const ScenarioFile file = OpenScenario(o.scenario);
  SEEKSIM_THROW_UNLESS(file.kind == "green_box" || file.kind == "detection",
                       file.file << ": tune sweeps green_box and detection scenarios, not kind '" << file.kind << "'");
  std::optional<DetectionScenario> detection;
  GreenBoxTrialOptions base;
  TuneReport report;
  if (file.kind == "detection") {
    detection = LoadDetectionScenario(file.file);
    if (o.trials > 0) detection->trials = o.trials;
    report.scenario = detection->name;
    report.seed = detection->seed;
    report.trials = base.trials = detection->trials;
  } else {
    base = LoadGreenBoxScenario(file.file);
    if (o.trials > 0) base.trials = o.trials;
    if (!o.model_dir.empty()) base.model_dir = o.model_dir;
    base.out_dir.clear();
    report.scenario = base.scenario;
    report.seed = base.seed;
    report.trials = base.trials;
  }
  report.workers = o.workers;
  for (const SweptParameter& p : o.params) {
    if (!detection) Canonical(p.name);
    report.names.push_back(p.name);
  }
  // The valid points, in grid order.
  std::vector<std::vector<double>> valid;
  for (const std::vector<double>& values : GridPoints(o.params)) {
    if (detection) {
      // A name the template does not have is an error; thresholds it rejects leave the point out.
      const std::string yaml = TemplateFor(detection->target, o.params, values);
      try {
        detector::graph::TargetTemplates::Parse(yaml, Describe(report.names, values));
        valid.push_back(values);
      } catch (const Error& e) {
        report.skipped.push_back(Describe(report.names, values) + ": " + e.what());
      }
      continue;
    }
    GreenBoxTrialOptions t = base;
    for (size_t k = 0; k < values.size(); ++k) Apply(t, o.params[k].name, values[k]);
    try {
      t.search.Validate();
      detector::fusion::FusionModel detector_values;
      for (size_t k = 0; k < values.size(); ++k) {
        if (IsDetectorParameter(o.params[k].name)) ApplyDetectorParameter(detector_values, o.params[k].name, values[k]);
      }
      detector_values.options.Validate();
      const cv::Scalar& lo = detector_values.colour.lower;
      const cv::Scalar& hi = detector_values.colour.upper;
      for (int c = 0; c < 3; ++c) {
        SEEKSIM_THROW_UNLESS(lo[c] >= 0 && lo[c] <= hi[c] && hi[c] <= (c == 0 ? 180 : 255),
                             "the HSV bounds of channel " << "hsv"[c] << " [" << lo[c] << ", " << hi[c] << "] are not a range");
      }
      valid.push_back(values);
    } catch (const Error& e) {
      report.skipped.push_back(Describe(report.names, values) + ": " + e.what());
    }
  }
  SEEKSIM_THROW_UNLESS(!valid.empty(), "tune: no valid point in the grid (" << report.skipped.front() << ")");
  const bool detector_points = !detection && AnyDetectorParameter(o.params);
  SEEKSIM_THROW_UNLESS(!detector_points || !o.dataset.empty(),
                       "tune: the detector's cut-offs change its CPTs, which are counted again for every point: give "
                       "--dataset (a green_box dataset of seeksim generate)");

  if (o.workers > 1) {
    const std::string dir = fs::temp_directory_path() / ("seeksim_tune_" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::vector<std::vector<std::string>> args;
    for (int w = 0; w < o.workers; ++w) {
      std::vector<std::string> a = {"tune", "--scenario", o.scenario, "--trials", std::to_string(base.trials),
                                    "--model", base.model_dir, "--shard", std::to_string(w) + "/" + std::to_string(o.workers),
                                    "--shard-out", dir + "/" + std::to_string(w) + ".json"};
      if (!o.dataset.empty()) {
        a.push_back("--dataset");
        a.push_back(o.dataset);
      }
      for (const SweptParameter& p : o.params) {
        std::ostringstream values;
        for (size_t k = 0; k < p.values.size(); ++k) values << (k ? "," : "") << std::setprecision(17) << p.values[k];
        a.push_back("--param");
        a.push_back(p.name + "=" + values.str());
      }
      args.push_back(a);
    }
    try {
      RunWorkers(args);
    } catch (...) {
      fs::remove_all(dir);
      throw;
    }
    report.points.resize(valid.size());
    for (int w = 0; w < o.workers; ++w) {
      std::ifstream in(dir + "/" + std::to_string(w) + ".json");
      const nlohmann::json j = nlohmann::json::parse(in);
      const std::vector<int> indices = j.at("indices");
      for (size_t k = 0; k < indices.size(); ++k) report.points.at(indices[k]) = PointFromJson(j.at("points")[k]);
    }
    fs::remove_all(dir);
  } else {
    nlohmann::json shard_points = nlohmann::json::array(), shard_indices = nlohmann::json::array();
    // With detector cut-offs in the grid: the training frames, read once, and a model per point.
    GreenBoxLabelledFrames training;
    std::optional<detector::fusion::FusionModel> base_model;
    const std::string point_models = fs::temp_directory_path() / ("seeksim_tune_models_" + std::to_string(getpid()));
    if (detector_points) {
      training = LoadGreenBoxFrames(o.dataset);
      base_model = detector::fusion::FusionModel::Load(base.model_dir);
      progress << "  " << o.dataset << ": " << training.frames.size() << " training frames for the CPTs\n";
    }
    for (size_t i = 0; i < valid.size(); ++i) {
      if (static_cast<int>(i % o.shard_count) != o.shard_index) continue;
      if (detection) {
        const auto p0 = std::chrono::steady_clock::now();
        TunePoint p = DetectionPoint(*detection, o.params, valid[i], point_models + "/" + std::to_string(i));
        p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
        progress << "  " << Describe(report.names, p.values) << ": success " << p.success_rate << ", views "
                 << p.snapshots_mean << ", error " << p.error_mm_median << " mm (" << p.wall_s << " s)\n"
                 << std::flush;
        shard_points.push_back(PointJson(p));
        shard_indices.push_back(i);
        report.points.push_back(p);
        continue;
      }
      GreenBoxTrialOptions t = base;
      for (size_t k = 0; k < valid[i].size(); ++k) Apply(t, o.params[k].name, valid[i][k]);
      const auto p0 = std::chrono::steady_clock::now();
      if (detector_points) {
        // The cut-offs decide which level each score falls in, so the CPTs are counted again with them.
        detector::fusion::FusionModel model = *base_model;
        for (size_t k = 0; k < valid[i].size(); ++k) {
          if (IsDetectorParameter(o.params[k].name)) ApplyDetectorParameter(model, o.params[k].name, valid[i][k]);
        }
        model.cpt = CountCpt(model, training.frames, training.poses, training.truths, t.view.border, nullptr);
        t.model_dir = point_models + "/" + std::to_string(i);
        model.Save(t.model_dir);
      }
      std::ostringstream quiet;
      const GreenBoxSummary s = RunGreenBoxTrials(t, quiet);
      if (detector_points) fs::remove_all(t.model_dir);
      TunePoint p;
      p.values = valid[i];
      p.success_rate = s.success_rate;
      for (const GreenBoxTrial& trial : s.runs) p.snapshots_mean += static_cast<double>(trial.result.snapshots) / s.trials;
      p.error_mm_median = s.error_mm_median;
      p.trial_errors = s.trial_errors;
      p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
      progress << "  " << Describe(report.names, p.values) << ": success " << p.success_rate << ", snapshots "
               << p.snapshots_mean << ", error " << p.error_mm_median << " mm (" << p.wall_s << " s)\n"
               << std::flush;
      shard_points.push_back(PointJson(p));
      shard_indices.push_back(i);
      report.points.push_back(p);
    }
    if (detector_points || detection) fs::remove_all(point_models);
    if (!o.shard_out.empty()) {
      sim::WriteTextAtomically(nlohmann::json{{"indices", shard_indices}, {"points", shard_points}}.dump() + "\n", o.shard_out);
    }
  }
  report.recommended = ParetoAndRecommend(report.points);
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
    os << p.success_rate << "," << p.snapshots_mean << "," << p.error_mm_median << "," << p.trial_errors << ","
       << (p.pareto ? 1 : 0) << "\n";
  }
  return os.str();
}

std::string FormatTune(const TuneReport& r) {
  std::ostringstream os;
  os << r.scenario << ": " << r.points.size() << " points x " << r.trials << " trials (seed " << r.seed << "), "
     << r.workers << " worker(s)\n";
  for (const std::string& s : r.skipped) os << "  left out: " << s << "\n";
  os << "  Pareto front (snapshots, error, success):\n";
  char line[256];
  std::snprintf(line, sizeof line, "    %-48s %9s %10s %9s\n", "setting", "success", "snapshots", "error mm");
  os << line;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const TunePoint& p = r.points[i];
    if (!p.pareto) continue;
    std::snprintf(line, sizeof line, "    %-48s %9.3f %10.2f %9.2f%s\n", Describe(r.names, p.values).c_str(), p.success_rate,
                  p.snapshots_mean, p.error_mm_median, static_cast<int>(i) == r.recommended ? "   <- recommended" : "");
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
          {"skipped", r.skipped}, {"recommended", recommended}, {"wall_s", r.wall_s}, {"points_wall_s", r.points_wall_s},
          {"speedup", r.wall_s > 0 ? r.points_wall_s / r.wall_s : 0.0}};
}

}  // namespace seeksim::scenarios

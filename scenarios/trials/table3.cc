#include "scenarios/trials/table3.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>

#include "detector/graph/target_detector.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/statistics.h"
#include "scenarios/trials/target_scoring.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

// Mean checking time (ms per frame) of the real detector with `order` on the test frames. Each
// frame is checked kRepeats times and its fastest run counts: checks take microseconds, and the
// first run of an order pays cache misses and timer jitter that are not the order's cost.
constexpr int kRepeats = 5;
double MeasureMs(const graph::TargetTemplates& t, const std::vector<LabelledGraph>& test, const std::vector<int>& order) {
  double seconds = 0;
  for (const LabelledGraph& f : test) {
    double fastest = INFINITY;
    for (int k = 0; k < kRepeats; ++k) fastest = std::min(fastest, graph::MatchTemplates(t, f.graph, order).stats.total_seconds);
    seconds += fastest;
  }
  return 1000 * seconds / test.size();
}

}  // namespace

Table3Row RunTable3(const std::string& target_name, const Table3Options& o, std::ostream& log) {
  SEEKSIM_THROW_UNLESS(o.random_orders >= 1 && o.random_measured >= 1 && o.sampling_orders >= 1,
                       "table3: order counts must be >= 1");
  graph::TargetTemplates target = graph::TargetTemplates::Load(graph::TemplatePath(target_name));
  TargetDatasetOptions data;
  data.target = target_name;
  log << target_name << ": generating training frames (seed " << o.seed << ")\n";
  data.seed = o.seed;
  data.targets = o.train_targets;
  data.backgrounds = o.backgrounds / 2;
  const std::vector<LabelledGraph> train = GenerateTargetFrames(data, log);
  log << target_name << ": generating test frames (seed " << o.seed + 1 << ")\n";
  data.seed = o.seed + 1;
  data.targets = o.test_targets;
  data.backgrounds = o.backgrounds - o.backgrounds / 2;
  const std::vector<LabelledGraph> test = GenerateTargetFrames(data, log);

  std::vector<const graph::SceneGraph*> train_graphs, test_graphs;
  for (const auto& f : train) train_graphs.push_back(&f.graph);
  for (const auto& f : test) test_graphs.push_back(&f.graph);
  const graph::OrderTrainingSet train_set = graph::OrderTrainingSet::Record(target, train_graphs);
  const graph::OrderTrainingSet test_set = graph::OrderTrainingSet::Record(target, test_graphs);

  Table3Row row;
  row.target = target_name;
  row.label = target_name == "handle_drawer" ? "handle_box" : target_name;
  row.test_frames = static_cast<int>(test.size());
  const graph::LearnedOrder sampling = graph::MakeCheckOrderPolicy("sampling", o.sampling_orders)->Learn(target, train_set, o.seed);
  const graph::LearnedOrder greedy = graph::MakeCheckOrderPolicy("greedy")->Learn(target, train_set, o.seed);
  const graph::LearnedOrder optimal = graph::MakeCheckOrderPolicy("optimal")->Learn(target, train_set, o.seed);
  row.sampling_runs = sampling.runs;
  row.greedy_runs = greedy.runs;
  row.optimal_runs = optimal.runs;
  if (!o.orders_out.empty()) {
    std::filesystem::create_directories(o.orders_out);
    for (const auto* l : {&sampling, &greedy, &optimal}) {
      graph::SaveOrder(*l, target, o.orders_out + "/" + target_name + "_" + l->policy + ".json");
    }
  }
  row.sampling_ms = MeasureMs(target, test, sampling.order);
  row.greedy_ms = MeasureMs(target, test, greedy.order);
  row.optimal_ms = MeasureMs(target, test, optimal.order);
  // Random: modelled over all random orders, measured over the first random_measured.
  const auto random_policy = graph::MakeCheckOrderPolicy("random");
  double modelled = 0, measured = 0;
  for (int k = 0; k < o.random_orders; ++k) {
    const graph::LearnedOrder r = random_policy->Learn(target, test_set, o.seed * 1000 + k);
    modelled += graph::Replay(target, test_set, r.order).modelled_seconds;
    if (k < o.random_measured) measured += MeasureMs(target, test, r.order);
  }
  row.random_modelled_ms = 1000 * modelled / o.random_orders / test.size();
  row.random_ms = measured / std::min(o.random_measured, o.random_orders);

  // Detection quality with the greedy order.
  const graph::TargetDetector detector(std::move(target), greedy.order);  // takes `target`, not used below
  TargetScore q;
  double segment = 0;
  for (const LabelledGraph& f : test) {
    segment += f.segmentation_ms;
    ScoreFrame(detector.Detect(f.graph), f.truth, q);
  }
  row.precision = q.precision();
  row.recall = q.recall();
  row.position_error_mm_median = Median(q.position_mm);
  row.angle_error_deg_median = Median(q.angle_deg);
  row.handle_error_mm_median = Median(q.handle_mm);
  row.segment_ms = segment / test.size();
  return row;
}

std::string FormatTable3(const std::vector<Table3Row>& rows) {
  std::ostringstream os;
  char line[320];
  os << "Table III: constraint checking time (ms per test frame)\n";
  std::snprintf(line, sizeof line, "%-15s %10s %10s %12s %10s   %-28s %s\n", "time (ms)", "Random", "Sampling", "Algorithm 2",
                "Optimal", "paper (R / S / A2 / O)", "test frames");
  os << line;
  for (const Table3Row& r : rows) {
    const char* paper = r.label == "handle_box" ? "382.6 / 28.0 / 24.6 / 19.3" : "43.2 / 8.1 / 8.8 / 8.1";
    std::snprintf(line, sizeof line, "%-15s %10.3f %10.3f %12.3f %10.3f   %-28s %d\n", r.label.c_str(), r.random_ms,
                  r.sampling_ms, r.greedy_ms, r.optimal_ms, paper, r.test_frames);
    os << line;
  }
  os << "\n";
  std::snprintf(line, sizeof line, "%-15s %10s %12s %12s %10s %14s %15s\n", "", "runs: S", "A2 (paper)", "optimal", "A2/opt",
                "random/A2", "random modelled");
  os << line;
  for (const Table3Row& r : rows) {
    const char* paper_runs = r.label == "handle_box" ? "28" : "21";
    std::snprintf(line, sizeof line, "%-15s %10d %7d (%s) %12d %10.3f %14.1f %12.3f ms\n", r.label.c_str(), r.sampling_runs,
                  r.greedy_runs, paper_runs, r.optimal_runs, r.greedy_ms / std::max(r.optimal_ms, 1e-9),
                  r.random_ms / std::max(r.greedy_ms, 1e-9), r.random_modelled_ms);
    os << line;
  }
  os << "goals: Algorithm 2 / optimal <= 1.15 on both; random / Algorithm 2 >= 10 on the handle box\n\n";
  std::snprintf(line, sizeof line, "%-15s %9s %7s %14s %11s %11s %12s\n", "detection", "precision", "recall",
                "position (mm)", "angle (deg)", "handle (mm)", "segment (ms)");
  os << line;
  for (const Table3Row& r : rows) {
    std::snprintf(line, sizeof line, "%-15s %9.3f %7.3f %14.1f %11.2f %11.1f %12.1f\n", r.label.c_str(), r.precision,
                  r.recall, r.position_error_mm_median, r.angle_error_deg_median, r.handle_error_mm_median, r.segment_ms);
    os << line;
  }
  os << "(medians over true detections; position: drawer top centre or fingertip, angle: front normal or pointing "
        "direction)\n";
  return os.str();
}

nlohmann::json Table3Json(const std::vector<Table3Row>& rows, const Table3Options& o) {
  nlohmann::json j = {{"schema_version", 2}, {"seed", o.seed}, {"git_revision", kGitRevision}};
  for (const Table3Row& r : rows) {
    nlohmann::json row = {{"random_ms", r.random_ms},
                          {"random_modelled_ms", r.random_modelled_ms},
                          {"sampling_ms", r.sampling_ms},
                          {"greedy_ms", r.greedy_ms},
                          {"optimal_ms", r.optimal_ms},
                          {"greedy_runs", r.greedy_runs},
                          {"sampling_runs", r.sampling_runs},
                          {"optimal_runs", r.optimal_runs},
                          {"precision", r.precision},
                          {"recall", r.recall},
                          {"angle_error_deg_median", r.angle_error_deg_median},
                          {"segment_ms", r.segment_ms},
                          {"test_frames", r.test_frames}};
    if (r.label == "handle_box") {
      row["top_error_mm_median"] = r.position_error_mm_median;
      row["handle_error_mm_median"] = r.handle_error_mm_median;
    } else {
      row["fingertip_error_mm_median"] = r.position_error_mm_median;
    }
    j[r.label] = row;
  }
  return j;
}

}  // namespace seeksim::scenarios

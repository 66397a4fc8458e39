#include "scenarios/trials/table3.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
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

// One order on the test frames, ms per frame: Algorithm 1's lines 2-15 with the scene-graph features
// its checks compute, and the whole detection (segmentation, the lazy graph, matching, description).
// Each frame starts from a graph that has forgotten its features, and one clock times each run.
// `score`, when given, gets each frame's detections (after the clock).
struct OrderTime {
  double check_ms = 0, detect_ms = 0;
};
OrderTime Measure(const graph::TargetDetector& detector, const std::vector<LabelledGraph>& test, const std::vector<int>& order,
                  TargetScore* score = nullptr) {
  OrderTime time;
  for (const LabelledGraph& f : test) {
    f.graph.ForgetFeatures();
    const auto t0 = std::chrono::steady_clock::now();
    const graph::GraphDetections d = detector.Detect(f.graph, order);
    const double detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    time.check_ms += 1000 * d.match.stats.total_seconds;
    time.detect_ms += f.segmentation_ms + f.graph.build_ms + detect_ms;
    if (score) ScoreFrame(d, f.truth, *score);
  }
  time.check_ms /= test.size();
  time.detect_ms /= test.size();
  return time;
}

// Where the time of checking every constraint on every candidate of the recorded frames goes:
// each feature computed once on every surface (every pair for the adjacency), each constraint's own work.
std::string DescribeCosts(const graph::TargetTemplates& target, const graph::OrderTrainingSet& set) {
  std::array<double, graph::feature::kCount> feature{};
  double adjacency = 0;
  for (const graph::RecordedFrame& f : set.frames) {
    for (const auto& node : f.feature_seconds) {
      for (int k = 0; k < graph::feature::kCount; ++k) feature[k] += node[k];
    }
    for (float a : f.adjacency_seconds) adjacency += a;
  }
  const double per_frame = 1000.0 / std::max<size_t>(1, set.frames.size());
  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << "  features, ms per frame on every surface: centroid " << feature[0] * per_frame
     << ", plane " << feature[1] * per_frame << ", extents " << feature[2] * per_frame << ", contour "
     << feature[3] * per_frame << ", band " << feature[4] * per_frame << "; adjacency of every pair " << adjacency * per_frame
     << "\n  checks' own work, ms per frame on every candidate:";
  for (size_t c = 0; c < target.constraints.size(); ++c) {
    double seconds = 0;
    for (const graph::RecordedFrame& f : set.frames) {
      for (float x : f.node_seconds[c]) seconds += x;
      for (float x : f.edge_seconds[c]) seconds += x;
    }
    os << (c ? ", " : " ") << target.constraints[c].name << " " << seconds * per_frame;
  }
  os << "\n";
  return os.str();
}

// `x` with `decimals`, or "-" when it is not a number (no optimal order, no located detections).
std::string Fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  return text;
}

}  // namespace

Table3Row RunTable3(const std::string& target_name, const Table3Options& o, std::ostream& log) {
  SEEKSIM_THROW_UNLESS(o.random_orders >= 1 && o.sampling_orders >= 1, "table3: order counts must be >= 1");
  const graph::TargetDetector detector(graph::TargetTemplates::Load(graph::TemplatePath(target_name)), {});
  const graph::TargetTemplates& target = detector.target();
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
  log << target_name << ": on the test frames\n" << DescribeCosts(target, test_set);

  Table3Row row;
  row.target = target_name;
  row.paper = target.paper;
  row.label = target.paper ? target.paper->name : target_name;
  const graph::TargetDescriber& describer = graph::FindTargetDescriber(target.describer);
  row.located_point = describer.located_point();
  row.locates_handle = describer.locates_handle();
  row.test_frames = static_cast<int>(test.size());
  const graph::LearnedOrder sampling = graph::MakeCheckOrderPolicy("sampling", o.sampling_orders)->Learn(target, train_set, o.seed);
  const graph::LearnedOrder greedy = graph::MakeCheckOrderPolicy("greedy")->Learn(target, train_set, o.seed);
  // The optimal order enumerates every permutation: a target with more constraints has none (NaN).
  const bool enumerable = target.constraints.size() <= graph::kOptimalMaxConstraints;
  std::optional<graph::LearnedOrder> optimal;
  if (enumerable) {
    optimal = graph::MakeCheckOrderPolicy("optimal")->Learn(target, train_set, o.seed);
  } else {
    log << target_name << ": no optimal order (" << target.constraints.size() << " constraints; at most "
        << graph::kOptimalMaxConstraints << " are enumerated)\n";
  }
  row.sampling_runs = sampling.runs;
  row.greedy_runs = greedy.runs;
  row.optimal_runs = optimal ? optimal->runs : 0;
  if (!o.orders_out.empty()) {
    std::filesystem::create_directories(o.orders_out);
    for (const graph::LearnedOrder* l : {&sampling, &greedy, optimal ? &*optimal : static_cast<const graph::LearnedOrder*>(nullptr)}) {
      if (l) graph::SaveOrder(*l, target, o.orders_out + "/" + target_name + "_" + l->policy + ".json");
    }
  }
  log << target_name << ": timing the orders on " << test.size() << " test frames\n";
  row.sampling_ms = Measure(detector, test, sampling.order).check_ms;
  TargetScore q;  // detection quality with the greedy order
  const OrderTime greedy_time = Measure(detector, test, greedy.order, &q);
  row.greedy_ms = greedy_time.check_ms;
  row.detect_ms_greedy = greedy_time.detect_ms;
  row.optimal_ms = optimal ? Measure(detector, test, optimal->order).check_ms : NAN;
  // Random: every random order measured, and modelled by replaying the recorded test frames.
  const auto random_policy = graph::MakeCheckOrderPolicy("random");
  double modelled = 0;
  for (int k = 0; k < o.random_orders; ++k) {
    const graph::LearnedOrder r = random_policy->Learn(target, test_set, o.seed * 1000 + k);
    modelled += graph::Replay(target, test_set, r.order).modelled_seconds;
    const OrderTime t = Measure(detector, test, r.order);
    row.random_ms += t.check_ms / o.random_orders;
    row.detect_ms_random += t.detect_ms / o.random_orders;
  }
  row.random_modelled_ms = 1000 * modelled / o.random_orders / test.size();

  // The segmentation and the lazy graph's own time.
  for (const LabelledGraph& f : test) {
    row.segment_ms += f.segmentation_ms / test.size();
    row.graph_ms += f.graph.build_ms / test.size();
  }
  row.precision = q.precision();
  row.recall = q.recall();
  row.position_error_mm_median = Median(q.position_mm);
  row.angle_error_deg_median = Median(q.angle_deg);
  row.handle_error_mm_median = Median(q.handle_mm);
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
    std::string paper = "-";
    if (r.paper && r.paper->table3_ms.size() == 4) {
      paper.clear();
      for (double ms : r.paper->table3_ms) paper += (paper.empty() ? "" : " / ") + Fixed(ms, 1);
    }
    std::snprintf(line, sizeof line, "%-15s %10.3f %10.3f %12.3f %10s   %-28s %d\n", r.label.c_str(), r.random_ms,
                  r.sampling_ms, r.greedy_ms, Fixed(r.optimal_ms, 3).c_str(), paper.c_str(), r.test_frames);
    os << line;
  }
  os << "\n";
  std::snprintf(line, sizeof line, "%-15s %10s %12s %12s %10s %14s %15s\n", "", "runs: S", "A2 (paper)", "optimal", "A2/opt",
                "random/A2", "random modelled");
  os << line;
  for (const Table3Row& r : rows) {
    const std::string paper_runs = r.paper && r.paper->table3_greedy_runs > 0 ? std::to_string(r.paper->table3_greedy_runs) : "-";
    std::snprintf(line, sizeof line, "%-15s %10d %7d (%s) %12d %10s %14.1f %12.3f ms\n", r.label.c_str(), r.sampling_runs,
                  r.greedy_runs, paper_runs.c_str(), r.optimal_runs, Fixed(r.greedy_ms / std::max(r.optimal_ms, 1e-9), 3).c_str(),
                  r.random_ms / std::max(r.greedy_ms, 1e-9), r.random_modelled_ms);
    os << line;
  }
  os << "goals: Algorithm 2 / optimal <= 1.15 on both; random / Algorithm 2 >= 10 on the handle box, >= 4 on the "
        "pointing hand\n\n";
  std::snprintf(line, sizeof line, "%-15s %12s %12s %10s %12s %10s\n", "whole frame", "segment (ms)", "graph (ms)",
                "detect: A2", "random (ms)", "A2/random");
  os << line;
  for (const Table3Row& r : rows) {
    std::snprintf(line, sizeof line, "%-15s %12.2f %12.2f %10.2f %12.2f %10.3f\n", r.label.c_str(), r.segment_ms, r.graph_ms,
                  r.detect_ms_greedy, r.detect_ms_random, r.detect_ms_greedy / std::max(r.detect_ms_random, 1e-9));
    os << line;
  }
  os << "goal: detection with Algorithm 2's order <= 25 ms and <= 0.6 x random's\n\n";
  std::snprintf(line, sizeof line, "%-15s %9s %7s %14s %11s %11s\n", "detection", "precision", "recall",
                "position (mm)", "angle (deg)", "handle (mm)");
  os << line;
  for (const Table3Row& r : rows) {
    const bool located = !r.located_point.empty();  // others: surfaces only
    std::snprintf(line, sizeof line, "%-15s %9.3f %7.3f %14s %11s %11s\n", r.label.c_str(), r.precision, r.recall,
                  Fixed(located ? r.position_error_mm_median : NAN, 1).c_str(),
                  Fixed(located ? r.angle_error_deg_median : NAN, 2).c_str(),
                  Fixed(r.locates_handle ? r.handle_error_mm_median : NAN, 1).c_str());
    os << line;
  }
  os << "(medians over true detections; position: drawer top centre or fingertip, angle: front normal or pointing "
        "direction; another target's detection is its surfaces, true when at least half lie on the target; no optimal "
        "order for more than "
     << graph::kOptimalMaxConstraints << " constraints)\n";
  return os.str();
}

nlohmann::json Table3Json(const std::vector<Table3Row>& rows, const Table3Options& o) {
  nlohmann::json j = {{"schema_version", 3}, {"random_orders", o.random_orders}, {"seed", o.seed}, {"git_revision", kGitRevision}};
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
                          {"graph_ms", r.graph_ms},
                          {"detect_ms_random", r.detect_ms_random},
                          {"detect_ms_greedy", r.detect_ms_greedy},
                          {"test_frames", r.test_frames}};
    // Keyed by what the target's detections locate: top_error_mm_median, fingertip_error_mm_median.
    if (!r.located_point.empty()) {
      row[r.located_point + "_error_mm_median"] = r.position_error_mm_median;
    } else {
      row.erase("angle_error_deg_median");
    }
    if (r.locates_handle) row["handle_error_mm_median"] = r.handle_error_mm_median;
    j[r.label] = row;
  }
  return j;
}

}  // namespace seeksim::scenarios

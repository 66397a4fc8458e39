#include "scenarios/table3.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "detector/graph/drawer_detection.h"
#include "scenarios/build_info.h"
#include "scenarios/statistics.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {


// Mean checking time (ms per frame) of the real detector with `order` on the test frames.
double MeasureMs(const graph::TargetTemplates& t, const std::vector<LabelledGraph>& test, const std::vector<int>& order) {
  double seconds = 0;
  for (const LabelledGraph& f : test) seconds += graph::MatchTemplates(t, f.graph, order).stats.total_seconds;
  return 1000 * seconds / test.size();
}

}  // namespace

Table3Row RunHandleDrawerTable3(const Table3Options& o, std::ostream& log) {
  SEEKSIM_THROW_UNLESS(o.random_orders >= 1 && o.random_measured >= 1 && o.sampling_orders >= 1,
                       "table3: order counts must be >= 1");
  const graph::TargetTemplates target = graph::TargetTemplates::Load(graph::ShippedTemplatePath("handle_drawer"));
  log << "generating training frames (seed " << o.seed << ")\n";
  DrawerDatasetOptions train_options{o.seed, o.train_targets, o.backgrounds / 2};
  const std::vector<LabelledGraph> train = GenerateDrawerFrames(train_options, log);
  log << "generating test frames (seed " << o.seed + 1 << ")\n";
  DrawerDatasetOptions test_options{o.seed + 1, o.test_targets, o.backgrounds - o.backgrounds / 2};
  const std::vector<LabelledGraph> test = GenerateDrawerFrames(test_options, log);

  std::vector<const graph::SceneGraph*> train_graphs, test_graphs;
  for (const auto& f : train) train_graphs.push_back(&f.graph);
  for (const auto& f : test) test_graphs.push_back(&f.graph);
  const graph::OrderTrainingSet train_set = graph::OrderTrainingSet::Record(target, train_graphs);
  const graph::OrderTrainingSet test_set = graph::OrderTrainingSet::Record(target, test_graphs);

  Table3Row row;
  row.target = "handle_box";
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
      graph::SaveOrder(*l, target, o.orders_out + "/handle_drawer_" + l->policy + ".json");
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
  int tp = 0, fp = 0, fn = 0;
  std::vector<double> top_errors, angle_errors, handle_errors;
  double segment = 0;
  for (const LabelledGraph& f : test) {
    segment += f.segmentation_ms;
    const graph::MatchResult m = graph::MatchTemplates(target, f.graph, greedy.order);
    const std::vector<graph::DrawerDetection> found = graph::DescribeDrawers(target, f.graph, m);
    bool hit = false;
    for (const graph::DrawerDetection& d : found) {
      const double e = f.truth.present ? (d.X_BD.translation() - f.truth.top_centre_B).norm() : INFINITY;
      if (e > 0.05 || hit) {
        ++fp;
        continue;
      }
      hit = true;
      ++tp;
      top_errors.push_back(1000 * e);
      angle_errors.push_back(std::acos(std::clamp(d.front_normal_B.dot(f.truth.front_normal_B), -1.0, 1.0)) * 180 / M_PI);
      if (d.handle_B) {
        double nearest = INFINITY;
        for (const auto& h : f.truth.handles_B) nearest = std::min(nearest, (*d.handle_B - h).norm());
        handle_errors.push_back(1000 * nearest);
      }
    }
    if (f.truth.present && !hit) ++fn;
  }
  row.precision = tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : 0;
  row.recall = tp + fn > 0 ? static_cast<double>(tp) / (tp + fn) : 0;
  row.top_error_mm_median = Median(top_errors);
  row.angle_error_deg_median = Median(angle_errors);
  row.handle_error_mm_median = Median(handle_errors);
  row.segment_ms = segment / test.size();
  return row;
}

std::string FormatTable3(const Table3Row& r) {
  std::ostringstream os;
  char line[256];
  os << "Table III: constraint checking time (ms per test frame, " << r.test_frames << " frames)\n";
  std::snprintf(line, sizeof line, "%-14s %10s %10s %12s %10s\n", "time (ms)", "Random", "Sampling", "Algorithm 2", "Optimal");
  os << line;
  std::snprintf(line, sizeof line, "%-14s %10.3f %10.3f %12.3f %10.3f\n", r.target.c_str(), r.random_ms, r.sampling_ms,
                r.greedy_ms, r.optimal_ms);
  os << line;
  std::snprintf(line, sizeof line, "%-14s %10s %10.1f %12.1f %10.1f\n", "(paper)", "382.6", 28.0, 24.6, 19.3);
  os << line;
  std::snprintf(line, sizeof line, "random modelled over all random orders: %.3f ms\n", r.random_modelled_ms);
  os << line;
  std::snprintf(line, sizeof line, "learning runs: sampling %d, Algorithm 2 %d (paper 28), optimal %d\n", r.sampling_runs,
                r.greedy_runs, r.optimal_runs);
  os << line;
  std::snprintf(line, sizeof line, "Algorithm 2 / optimal: %.3f (goal <= 1.15); random / Algorithm 2: %.1f (goal >= 10)\n",
                r.greedy_ms / std::max(r.optimal_ms, 1e-9), r.random_ms / std::max(r.greedy_ms, 1e-9));
  os << line;
  std::snprintf(line, sizeof line,
                "detection: precision %.3f, recall %.3f, top centre error %.1f mm, front angle %.2f deg, handle %.1f mm "
                "(medians); segmentation %.1f ms per frame\n",
                r.precision, r.recall, r.top_error_mm_median, r.angle_error_deg_median, r.handle_error_mm_median, r.segment_ms);
  os << line;
  return os.str();
}

nlohmann::json Table3Json(const Table3Row& r, const Table3Options& o) {
  return {{"schema_version", 1},
          {"seed", o.seed},
          {"git_revision", kGitRevision},
          {"handle_box",
           {{"random_ms", r.random_ms},
            {"random_modelled_ms", r.random_modelled_ms},
            {"sampling_ms", r.sampling_ms},
            {"greedy_ms", r.greedy_ms},
            {"optimal_ms", r.optimal_ms},
            {"greedy_runs", r.greedy_runs},
            {"sampling_runs", r.sampling_runs},
            {"optimal_runs", r.optimal_runs},
            {"precision", r.precision},
            {"recall", r.recall},
            {"top_error_mm_median", r.top_error_mm_median},
            {"angle_error_deg_median", r.angle_error_deg_median},
            {"handle_error_mm_median", r.handle_error_mm_median},
            {"segment_ms", r.segment_ms},
            {"test_frames", r.test_frames}}}};
}

}  // namespace seeksim::scenarios

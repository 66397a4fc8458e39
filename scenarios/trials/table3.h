#pragma once
// `seeksim table3`: seed 000's Table III for the handle drawer and the
// pointing hand. For each target, orders are learned on training frames
// (recorded, timed outcomes); on test frames the real detector checks
// constraints in each order and its checking time (Algorithm 1 lines 2-15,
// with the scene-graph features the checks compute on demand) is measured
// with one clock per order and frame, from a graph that has forgotten its
// features; the whole frame's detection is timed with it. Random is the mean
// over `random_orders` measured random orders (and, beside it, the same
// orders modelled by replaying the recorded test frames). Detection quality
// (greedy order) is scored against ground truth.

#include <nlohmann/json.hpp>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include "detector/graph/check_order.h"
#include "scenarios/setup/target_dataset.h"

namespace seeksim::scenarios {

struct Table3Options {
  std::uint64_t seed = 1;
  std::vector<std::string> targets = {"handle_drawer", "pointing_hand"};  // the paper's; any of TargetSceneNames()
  int train_targets = 50, test_targets = 50, backgrounds = 100;  // backgrounds split half/half
  int random_orders = 300;
  int sampling_orders = 300;
  std::string orders_out;  // directory for the learned orders (JSON); empty = none
};

struct Table3Row {
  std::string target;      // template name
  std::string label;       // Table III's row: the paper's name (handle_box), else the template's
  // What the target's detections locate (its describer): "top", "fingertip", or empty (surfaces alone),
  // and whether a handle too.
  std::string located_point;
  bool locates_handle = false;
  std::optional<detector::graph::TargetTemplates::PaperFigures> paper;  // the paper's figures, where it has them
  double random_ms = 0, random_modelled_ms = 0, sampling_ms = 0, greedy_ms = 0, optimal_ms = 0;
  int greedy_runs = 0, sampling_runs = 0, optimal_runs = 0;
  double precision = 0, recall = 0;
  // Medians over true detections: drawer top centre / fingertip (mm), front normal / pointing direction (deg),
  // handle (mm, drawers only).
  double position_error_mm_median = 0, angle_error_deg_median = 0, handle_error_mm_median = 0;
  double segment_ms = 0;   // mean per test frame: the segmentation
  double graph_ms = 0;     // the lazy graph's own work (points, pixel lists)
  // Whole-frame detection (segmentation, graph, matching, description), mean per test frame.
  double detect_ms_random = 0, detect_ms_greedy = 0;
  int test_frames = 0;
};

Table3Row RunTable3(const std::string& target, const Table3Options& options, std::ostream& log);
std::string FormatTable3(const std::vector<Table3Row>& rows);
nlohmann::json Table3Json(const std::vector<Table3Row>& rows, const Table3Options& options);

}  // namespace seeksim::scenarios

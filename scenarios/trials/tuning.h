#pragma once
// `seeksim tune`: a grid over search parameters of a green_box scenario, each
// point run as closed-loop trials on the same seeded trials, then the Pareto
// front of (snapshots per trial, localization error, success rate) and a
// recommended setting: the front's highest success rate, then the fewest
// snapshots, then the smallest error.
//
// Parameters (seed 001's names or ours): MAXDEPTH | max_depth, MaxProbValue |
// max_prob, MinProbValue | min_prob, max_snapshots, initial_rows, initial_cols, margin; and
// the detector's discretization cut-offs SENSOR_LEVEL (colour|shape|texture _
// unlikely|likely|found), for which every point counts the CPTs again over a
// stored green_box dataset (--dataset) with its cut-offs before its trials.
// Points with MinProbValue >= MaxProbValue are left out and listed.
//
// On a detection scenario the parameters are the target template's constraint
// thresholds, NODE.TYPE.FIELD or NODE.TYPE.FIELD[i] (an edge's NODE is
// "top-front"), e.g. top.orientation.max_angle_deg or front.size.width[0]; every
// point runs the detection trials with its template, and "snapshots" are views.
// --workers W runs W worker processes, each a share of the points (as Slurm
// array tasks would), and reports the speed-up as the sum of the points' times
// over the wall time.

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "scenarios/experiments/experiment.h"
#include "scenarios/experiments/sweep_levels.h"

namespace seeksim::scenarios {

struct TunePoint {
  std::vector<double> values;    // one per parameter, in the order given
  Scorecard score;
  double wall_s = 0;             // not in the CSV: timing is not a result
  bool pareto = false;
};

struct TuneReport {
  std::string scenario;
  std::uint64_t seed = 0;
  int trials = 0, workers = 1;
  std::vector<std::string> names;
  std::vector<TunePoint> points;
  std::vector<std::string> skipped;  // invalid combinations
  int recommended = -1;              // index into points
  int front_distinct = 0;            // DistinctFrontPoints
  double wall_s = 0, points_wall_s = 0;
};

// The grid in the order given (the last parameter varies fastest).
std::vector<std::vector<double>> GridPoints(const std::vector<SweptParameter>& params);
// Marks the Pareto front and returns the recommended point (-1 when there are none).
int ParetoAndRecommend(std::vector<TunePoint>& points);
// How many different scores (success, snapshots, error) the front holds: settings that score alike
// (a parameter that changed nothing) are one trade-off, not several.
int DistinctFrontPoints(const std::vector<TunePoint>& points);

struct TuneOptions {
  std::vector<SweptParameter> params;
  int workers = 1;
  int shard_index = 0, shard_count = 1;  // a worker's share: points p with p % count == index
  std::string shard_out;     // a worker writes its points here (JSON)
  // What the worker processes (`seeksim tune --shard`) are given to make the same experiment.
  std::string scenario, model_dir, dataset;
};

// Every valid point of the grid over `base` (Experiment::At), each run on the same seeded trials;
// the front and the recommendation.
TuneReport RunTune(Experiment& base, const TuneOptions& options, std::ostream& progress);
std::string FormatTune(const TuneReport& report);
// The CSV: the parameters, success_rate, snapshots_mean, error_mm_median, trial_errors, pareto.
std::string TuneCsv(const TuneReport& report);
nlohmann::json TuneJson(const TuneReport& report);

}  // namespace seeksim::scenarios

#pragma once
// A green-box search experiment (seed 001) as a scenario file (`kind: green_box`):
// the trials, the randomization of the box, luminosity, clutter and a green
// look-alikes, the camera, the search's parameters and injected faults.
// scenarios/library/st12_green_box.yaml is the commented example; every field
// is validated with the file, the field and the value named.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "detector/fusion/detector_profile.h"
#include "planner/region_search.h"
#include "scenarios/experiments/view_options.h"

namespace seeksim::scenarios {

// The look-alikes of models/objects/lookalikes.xml by kind (tin, printed_box, bottle_pack), and the
// same as "tin, printed_box or bottle_pack" for messages.
const std::vector<std::string>& LookalikeKinds();
std::string LookalikeKindList();
// The green things of the same file that are neither boxes nor of the box's size (ball, mat, mug):
// what a world's `green_things` draws from.
const std::vector<std::string>& GreenThingKinds();

// The floors the scene may lay: beige (the paper's, as modelled), wood, carpet, lino, pattern.
const std::vector<std::string>& FloorKinds();

// How a trial's world varies beyond the paper's (a scenario's `world:` section). Each is drawn per
// trial after the paper's draws, so a scenario without it lays out as before.
struct GreenBoxWorld {
  std::vector<std::string> floors;                       // each trial lays one of these (FloorKinds()); empty: as modelled
  int green_things_min = 0, green_things_max = 0;        // how many of GreenThingKinds(), 0-3
  double box_specular_min = -1, box_specular_max = -1;   // the box's specular and shininess in [0, 1]; < 0: as modelled
  int lamps_min = 0, lamps_max = 0;                      // of the scene's two lamps switched on, each aimed at a random workspace point
  double temperature_min_k = 0, temperature_max_k = 0;   // each light's colour temperature (K), in [2000, 10000]; 0: white
  double sun_tilt_max_deg = -1;                          // the sun's tilt from straight down in [0, max], azimuth uniform; < 0: as modelled
};

struct GreenBoxTrialOptions {
  // The ST12's hand camera is the webcam-class colour camera unless told otherwise, as the detector
  // trained by default (GreenBoxTrainingOptions) expects.
  GreenBoxTrialOptions() { view.noise = sim::SensorNoiseOptions::StMc33(); }
  std::string scenario = "st12_green_box";  // the name it came from (written into the outputs)
  int trials = 10;
  std::uint64_t seed = 1;
  double absent_rate = 0.0;
  std::string policy = "best-first";
  // Whose sensors judge the looks (detector_profile.h): the model trained for the scenario is this
  // profile's, and a given model must be of it.
  detector::fusion::DetectorProfile detector = detector::fusion::DetectorProfile::kSeeksim;
  std::string model_dir;            // a trained detector; empty: the one trained for this build (training/model_cache.h)
  std::string out_dir;              // per-trial JSON; empty = none
  double success_error_mm = 10.0;
  // Box placements (x, y, yaw): empty = uniformly random; otherwise trial i uses
  // positions[i % P] under luminosities[(i / P) % L] (seed 001's 6 positions x 3 luminosities).
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> luminosities;
  // Without fixed luminosities: each trial's luminosity is drawn uniformly from this range.
  double luminosity_min = 1.0, luminosity_max = 1.0;
  bool clutter = true;              // the scene's non-green clutter stays in the workspace
  // Look-alikes (objects of the box's colour and size): each trial draws how many from
  // [lookalikes_min, lookalikes_max], then which of lookalike_kinds, each at a random clear spot.
  int lookalikes_min = 0, lookalikes_max = 0;
  std::vector<std::string> lookalike_kinds = LookalikeKinds();
  bool occluder = false;            // a low bench over part of the box (or at a random spot without it)
  double colour_jitter = 0;         // each colour channel of the box scaled by U(1 - j, 1) per trial
  GreenBoxWorld world;
  planner::SearchOptions search;
  ViewOptions view;        // view.faults: the injected faults
};

// The option tables of a green_box scenario's settings (sim/option_schema.h): the file's top level, its
// `camera:` and `arm:` sections (the search's is planner::SearchOptionsSchema()). They read the file
// and the command line's flags alike, and docs/scenarios.md shows them.
const options::Schema<GreenBoxTrialOptions>& GreenBoxRunSchema();
const options::Schema<GreenBoxTrialOptions>& GreenBoxCameraSchema();
const options::Schema<GreenBoxTrialOptions>& GreenBoxArmSchema();

// A shipped scenario's name or a YAML file of kind green_box.
GreenBoxTrialOptions LoadGreenBoxScenario(const std::string& name_or_path);
GreenBoxTrialOptions GreenBoxScenarioFromYaml(const YAML::Node& root, const std::string& file);
// The fields a `search:` section of `file` writes, over `o` (the search's, and `sensor_order`); throws
// unless min_prob stays below max_prob.
void ReadGreenBoxSearch(const YAML::Node& search, const std::string& file, GreenBoxTrialOptions& o);

}  // namespace seeksim::scenarios

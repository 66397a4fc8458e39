#pragma once
// Where a dataset's frames come from: a scenario's scene, randomized per frame
// from that frame's own seed (so any frame can be rendered alone, by any shard),
// rendered with labels, passed through the sensor model and the injected frame
// faults, with the BOP annotation of every catalogued object (bop_annotation.h).
//   green_box: the ST12's hand camera looks down from 0.35-0.9 m at a random
//              point of the workspace (near the box when it is there); box,
//              luminosity, clutter and distractor as the trials draw them.
//   detection: the Baxter's wrist camera and the target as target_dataset.h
//              randomizes them (drawer cabinet, pointing hand).

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/experiments/scenario_file.h"
#include "scenarios/datasets/bop_annotation.h"
#include "sim/rgbd_frame.h"

namespace seeksim::scenarios {

struct SourceFrame {
  sim::RgbdFrame frame;                 // after the sensor model and frame faults, with labels
  cv::Mat depth_mm;                     // CV_16UC1: the depth as a dataset stores it (0 = no return)
  std::vector<BopInstance> instances;   // the catalogued objects in the frame (bop_annotation.h)
  nlohmann::ordered_json info;          // what was drawn for the frame (luminosity, presence, ...)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Frame `index`, drawn from `seed` alone. Throws when no reachable view is found.
  virtual SourceFrame Render(int index, std::uint64_t seed) = 0;
  virtual const sim::World& world() const = 0;
  // The catalogue objects the scene can show, with their models (the dataset's models/).
  const std::vector<BopModel>& models() const { return annotator_->models(); }
  virtual int width() const = 0;
  virtual int height() const = 0;

 protected:
  std::unique_ptr<BopAnnotator> annotator_;  // made by the constructor of each source from its world as loaded
};

// What a kind's datasets train: the green-box detector's CPTs (train-cpt, tune --dataset) or a
// target's check order (learn-order).
enum class DatasetUse { kCpts, kCheckOrders };
// A scenario kind datasets are generated from, registered once: its use and its frame source.
struct DatasetKind {
  std::string kind;
  DatasetUse use;
  std::unique_ptr<FrameSource> (*make)(const ScenarioFile& scenario, int width, int height);
};
// The kinds: green_box, detection.
const std::vector<DatasetKind>& DatasetKinds();
// The kind of that name, or null.
const DatasetKind* DatasetKindNamed(const std::string& kind);
// The kind of that name; throws naming `where` and the kinds.
const DatasetKind& FindDatasetKind(const std::string& kind, const std::string& where);

// A source for a scenario of a dataset kind; width/height > 0 override the scenario's.
std::unique_ptr<FrameSource> MakeFrameSource(const ScenarioFile& scenario, int width = 0, int height = 0);

}  // namespace seeksim::scenarios

#pragma once
// The green-box detector of seed 001: colour, shape and texture scores on a
// region of a snapshot, discretized and fused by the naive Bayes network
// (equation 5), and the box's 3D pose.
//
// A snapshot is prepared once by the model's profile's sensors
// (snapshot_sensors.h: seeksim's or the paper's): the colour reading finds
// the candidates. The shape and texture scores are read on demand, once per
// candidate: a region reads its sensors in the model's learned order
// (sensor_order.h) on the candidates standing in it (by their floor points,
// so that a box on a region's edge belongs to one region, not neither) and
// stops once the search's decision is settled. A region then scores the
// colour that fills it and the candidate standing in it that the network
// finds likeliest the box. The profile places the box.
//
// Reads only the frame's images, K and the camera pose the arm reports.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "detector/fusion/bayes_net.h"
#include "detector/fusion/evidence.h"
#include "detector/fusion/fusion_model.h"
#include "detector/fusion/image_region.h"
#include "detector/fusion/levels.h"
#include "detector/fusion/sensor_order.h"
#include "detector/fusion/snapshot.h"
#include "detector/fusion/snapshot_sensors.h"
#include "sim/rgbd_frame.h"

namespace seeksim::detector::fusion {

class FusionDetector {
 public:
  explicit FusionDetector(FusionModel model);

  // A snapshot as the profile's sensors found it (snapshot.h).
  using Prepared = Snapshot;
  // Once per snapshot: the colour sensor's reading. X_BC is the camera pose the arm reports,
  // X_BC_sigma the arm's stated accuracy (it weights the view in a fit over several).
  Prepared Prepare(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC, const PoseUncertainty& X_BC_sigma = {}) const;
  // One sensor's reading of a candidate of `prepared`, unless it has one; timed into candidate.seconds.
  void Read(Prepared& prepared, Candidate& candidate, Sensor sensor) const;
  // Every sensor on every candidate, as a detector without a sensor order reads a snapshot.
  void ReadAll(Prepared& prepared) const;

  // A region judged: its scores (a sensor skipped unread), their evidence, the candidate they are of
  // (none where no candidate stands in the region), whether and how the look was settled early, and
  // the time the sensors read took on the region's candidates (including readings made before).
  struct Judgement {
    SensorScores scores;
    Evidence evidence;
    std::optional<size_t> candidate;  // its index in the Prepared's candidates
    Settled settled = Settled::kOpen;
    std::array<double, kNumSensors> seconds{};
    double region_colour = 0;  // the colour that fills the region, whatever stands in it
  };
  // Reads the sensors of the region's candidates in the model's order and stops once `settle`
  // decides the look whatever the rest could read: with the sensors skipped left out, the posterior
  // lies on the side the whole reading would give. A candidate that cannot be the region's likeliest
  // whatever it reads is read no further. The default Settle reads every sensor.
  Judgement Judge(Prepared& prepared, const ImageRegion& region, const Settle& settle = {}) const;
  // Reads only until the region's likeliest candidate is known (in the model's order), leaving the
  // rest of its sensors unread: for one of several views whose evidence multiplies, read on by Complete.
  Judgement Choose(Prepared& prepared, const ImageRegion& region) const;
  // One of several views of the same place (an approach's): its snapshot and what Choose made of it.
  struct View {
    Prepared prepared;
    Judgement judged;
  };
  // The views' evidence together (the product). Their candidates' sensors are read in the model's
  // order, each sensor across every view before the next, until `settle` decides the product
  // whatever the rest could read (a sensor left unread is left out of a view's evidence); the default
  // Settle reads every sensor. `settled`, when given, says whether and how it stopped early.
  Evidence Complete(std::vector<View>& views, const Settle& settle = {}, Settled* settled = nullptr) const;
  // Every sensor: Judge's scores with the default Settle.
  SensorScores Score(Prepared& prepared, const ImageRegion& region) const;
  Observation Discretize(const SensorScores& scores) const;
  // What the scores say about presence (Eq. 5 without its prior) and the posterior with a prior.
  Evidence Likelihoods(const SensorScores& scores) const;
  double Posterior(const SensorScores& scores, double prior) const;
  // The box at the region's likeliest candidate (every sensor read), or at a candidate Judge chose.
  std::optional<BoxEstimate> Localize(Prepared& prepared, const ImageRegion& region) const;
  std::optional<BoxEstimate> Locate(const Prepared& prepared, const Candidate& candidate) const;
  // The pose fitted to every view of `estimate` and `more` together (the approach's refinement).
  BoxEstimate Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const;

  const FusionModel& model() const { return *model_; }

 private:
  double RegionColour(const Prepared& prepared, const ImageRegion& region) const;
  // A candidate's scores as far as its sensors have read.
  SensorScores CandidateScores(const Prepared& prepared, double region_colour, const Candidate& candidate) const;
  // Judge, or with `until_chosen` Choose.
  Judgement ReadRegion(Prepared& prepared, const ImageRegion& region, const Settle& settle, bool until_chosen) const;

  std::shared_ptr<const FusionModel> model_;
  std::shared_ptr<const SnapshotSensors> sensors_;  // the model's profile's
};

}  // namespace seeksim::detector::fusion

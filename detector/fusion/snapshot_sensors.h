#pragma once
// The swappable half of the green-box detector: a profile's sensors. They
// find a snapshot's candidates with the colour reading, read a candidate's
// shape or texture on demand, and place the box. FusionDetector does the
// rest the same way for every profile: which candidates stand in a region,
// the order of the readings and when to stop, the levels and Eq. 5.
//   seeksim_sensors.h: seeksim's (colour-and-foreground blobs, a silhouette
//     fit, ORB with RANSAC, rectified correlation);
//   paper_sensors.h: seed 001's as section 4 writes them (Algorithm 3, SVM
//     colour bounds, SIFT good matches, SQDIFF, equation 4's density).

#include <memory>
#include <optional>
#include <vector>

#include "detector/fusion/evidence.h"
#include "detector/fusion/fusion_model.h"
#include "detector/fusion/snapshot.h"

namespace seeksim::detector::fusion {

class SnapshotSensors {
 public:
  virtual ~SnapshotSensors() = default;
  // The colour reading of a snapshot whose frame, pose, distance, expected area and grey image are
  // set: the object mask, what may hide the box, and the candidates (read[colour] true, `area` set).
  virtual void Find(Snapshot& snapshot) const = 0;
  // Shape or texture of one candidate (its `shape`, or `texture` and `texture_read`).
  virtual void Read(Snapshot& snapshot, Candidate& candidate, Sensor sensor) const = 0;
  // The box at a candidate, or nullopt where the candidate cannot place it.
  virtual std::optional<BoxEstimate> Locate(const Snapshot& snapshot, const Candidate& candidate) const = 0;
  // The estimate refined with more views of the box (section 7: the approach path's snapshots).
  virtual BoxEstimate Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const = 0;
};

// The sensors of the model's profile, sharing the model.
std::unique_ptr<SnapshotSensors> MakeSnapshotSensors(std::shared_ptr<const FusionModel> model);

}  // namespace seeksim::detector::fusion

#pragma once
// Seed 001's profile of the green-box sensors (snapshot_sensors.h), section 4
// and Algorithm 3 as written, the baseline seeksim's profile is compared with
// (issue 38):
//   candidates: Algorithm 3's convex quadrilaterals of about the box top's
//     area (paper_candidates.h), whatever their colour;
//   colour: HSV bounds learned by an SVM (paper_colour.h) AND equation 4's
//     foreground (paper_background.h), counted inside each quadrilateral;
//   shape: the share of SIFT keypoints inside the quadrilateral with a good
//     match in a template (paper_shape.h; SURF is not in Debian's OpenCV);
//   texture: matchTemplate's SQDIFF of the colour templates at the face's
//     size over the candidate's face turned upright (paper_texture.h);
//   3D: triangle similarity, D = W F / P, back-projected through the
//     quadrilateral's centre (TriangleSimilarityPose, shared with seeksim's
//     first guess); the approach's snapshots refine it by averaging each
//     view's triangle-similarity position (section 7), with no fit.
// The paper has no partial-view variable: every candidate counts as in full
// view.

#include <memory>

#include "detector/fusion/paper_candidates.h"
#include "detector/fusion/paper_shape.h"
#include "detector/fusion/paper_texture.h"
#include "detector/fusion/snapshot_sensors.h"

namespace seeksim::detector::fusion {

class PaperSensors : public SnapshotSensors {
 public:
  explicit PaperSensors(std::shared_ptr<const FusionModel> model);
  void Find(Snapshot& snapshot) const override;
  void Read(Snapshot& snapshot, Candidate& candidate, Sensor sensor) const override;
  std::optional<BoxEstimate> Locate(const Snapshot& snapshot, const Candidate& candidate) const override;
  BoxEstimate Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const override;

 private:
  std::shared_ptr<const FusionModel> model_;
  PaperShapeSensor shape_;
  PaperTextureSensor texture_;
};

}  // namespace seeksim::detector::fusion

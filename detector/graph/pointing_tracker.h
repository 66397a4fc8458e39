#pragma once
// Pointing-hand detection over a frame sequence (the interaction of seed 000
// section VII): the whole frame is searched on the downsampled grid until a
// pointing hand is found; after that each frame is segmented at full
// resolution inside a region of interest around the last detection's arm and
// hand. At 1 m an index finger is ~10 pixels wide: on the 2x grid the sensor's
// edge dropout leaves too little of it for a plane, at full resolution it
// stays. The region keeps the cost of the full-resolution graph near that of
// the downsampled whole frame. A region without a hand is segmented once more
// with a finer angle, for a palm nearly in line with its sleeve. The region is the last arm and hand surfaces, the
// pointing line back from the fingertip over the forearm's reach, and a margin. While a hand is
// tracked, the detection kept is the one that continues the track (nearest the last direction), and
// none that turned round since (max_turn_deg).

#include <opencv2/core.hpp>
#include <optional>

#include "detector/graph/pointing_detection.h"
#include "detector/graph/plane_segmentation.h"
#include "detector/graph/target_detector.h"
#include "sim/rgbd_frame.h"

namespace seeksim::detector::graph {

struct PointingTrackerOptions {
  SegmentationOptions search;    // the whole frame (its downsample, 2 by default)
  int track_downsample = 1;      // inside the region of interest
  int margin_px = 48;            // full-resolution pixels added around the last arm and hand
  // The region also covers the pointing line this far behind the fingertip (the whole forearm, even
  // where the last region cut it short, which would bias the arm's direction).
  double arm_reach_m = 0.45;
  int max_lost_frames = 4;       // frames without a detection in the region before searching again
  // While a hand is tracked, a detection whose direction turned by more than this since the last
  // one is none: a hand does not turn round within a few frames, but a hand surface paired with
  // the wrong arm points back along it. Among several, the one nearest the last direction.
  double max_turn_deg = 90;
  // A region that shows no hand is segmented once more with normals within this angle (0 = never):
  // a palm bent less than the usual 8 degrees off the sleeve grows into the sleeve's surface. On the
  // shipped sessions the hand is then found in 98-99% of the frames, against 83-97% without.
  double retry_angular_threshold_deg = 3.0;
  // Throws seeksim::Error naming the field when a value is out of range.
  void Validate() const;
};

struct TrackedPointing {
  std::optional<PointingDetection> detection;  // points in the base frame
  bool tracking = false;   // this frame was segmented inside `roi` (else: the whole frame searched)
  cv::Rect roi;            // full-resolution pixels of the segmented region
  int surfaces = 0;        // scene-graph nodes
};

class PointingTracker {
 public:
  // `detector` must detect the pointing_hand target.
  explicit PointingTracker(TargetDetector detector, PointingTrackerOptions options = {});

  TrackedPointing Update(const sim::SensorFrame& frame);
  // Forgets the region: the next frame is searched whole.
  void Reset();

 private:
  TargetDetector detector_;
  PointingTrackerOptions options_;
  std::optional<cv::Rect> roi_;
  std::optional<PointingDetection> last_;  // the track's last detection, until it is lost
  int lost_ = 0;
};

}  // namespace seeksim::detector::graph

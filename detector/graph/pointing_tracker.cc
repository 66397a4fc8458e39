#include "detector/graph/pointing_tracker.h"

#include "detector/graph/scene_graph.h"
#include "sim/check.h"
#include "sim/lens_distortion.h"

namespace seeksim::detector::graph {

void PointingTrackerOptions::Validate() const {
  search.Validate();
  SEEKSIM_THROW_UNLESS(track_downsample >= 1 && track_downsample <= 8,
                       "pointing tracker: track_downsample = " << track_downsample << " must be in [1, 8]");
  SEEKSIM_THROW_UNLESS(margin_px >= 0, "pointing tracker: margin_px = " << margin_px << " must be >= 0");
  SEEKSIM_THROW_UNLESS(arm_reach_m >= 0 && arm_reach_m < 5, "pointing tracker: arm_reach_m = " << arm_reach_m << " must be in [0, 5)");
  SEEKSIM_THROW_UNLESS(max_lost_frames >= 0, "pointing tracker: max_lost_frames = " << max_lost_frames << " must be >= 0");
  SEEKSIM_THROW_UNLESS(max_turn_deg > 0 && max_turn_deg <= 180, "pointing tracker: max_turn_deg = " << max_turn_deg << " must be in (0, 180]");
  SEEKSIM_THROW_UNLESS(retry_angular_threshold_deg >= 0 && retry_angular_threshold_deg < search.angular_threshold_deg,
                       "pointing tracker: retry_angular_threshold_deg = " << retry_angular_threshold_deg
                                                                          << " must be in [0, the segmentation's "
                                                                          << search.angular_threshold_deg << ")");
}

PointingTracker::PointingTracker(TargetDetector detector, PointingTrackerOptions options)
    : detector_(std::move(detector)), options_(options) {
  options_.Validate();
}

void PointingTracker::Reset() {
  roi_.reset();
  last_.reset();
  lost_ = 0;
}

TrackedPointing PointingTracker::Update(const sim::SensorFrame& frame) {
  // A calibrated lens's frame is seen as the pinhole image of its K.
  if (frame.intrinsics.distortion.any()) return Update(sim::Undistorted(frame));
  SEEKSIM_THROW_UNLESS(!frame.depth.empty() && !frame.rgb.empty(), "pointing tracker: the frame of camera '" << frame.camera << "' is empty");
  TrackedPointing out;
  out.tracking = roi_.has_value();
  out.roi = roi_ ? *roi_ : cv::Rect(0, 0, frame.width(), frame.height());
  SegmentationOptions segmentation = options_.search;
  if (out.tracking) segmentation.downsample = options_.track_downsample;
  // In pixels of the whole frame: the region is a crop of it, at its resolution.
  segmentation = segmentation.ForWidth(frame.width());
  const sim::SensorFrame region = out.tracking ? sim::CropFrame(frame, out.roi) : frame;
  SceneGraph g = SceneGraph::Build(region, segmentation);
  GraphDetections d = detector_.Detect(g);
  if (d.pointing.empty() && out.tracking && options_.retry_angular_threshold_deg > 0) {
    // A palm nearly in line with the sleeve grows into it at the usual angle: look once more, finer.
    SegmentationOptions fine = segmentation;
    fine.angular_threshold_deg = options_.retry_angular_threshold_deg;
    g = SceneGraph::Build(region, fine);
    d = detector_.Detect(g);
  }
  out.surfaces = g.size();
  // While a hand is tracked, the detection that continues its track: the one whose direction is
  // nearest the last one's, and none whose direction turned by more than max_turn_deg since (a hand
  // surface paired with the wrong arm, or the arm's end taken for the hand, points back along it).
  const PointingDetection* chosen = d.pointing.empty() ? nullptr : &d.pointing.front();
  if (last_ && !d.pointing.empty()) {
    chosen = nullptr;
    double best = std::cos(options_.max_turn_deg * M_PI / 180);
    for (const PointingDetection& p : d.pointing) {
      const double c = p.direction_B.dot(last_->direction_B);
      if (c >= best) best = c, chosen = &p;
    }
  }
  if (chosen) {
    out.detection = *chosen;
    last_ = *chosen;
    // The next region: this detection's arm and hand, in full-resolution pixels, grown by the margin.
    const int step = segmentation.downsample;
    const cv::Rect nodes = g.node(out.detection->arm, 0).bbox | g.node(out.detection->hand, 0).bbox;
    cv::Rect box(nodes.x * step + out.roi.x, nodes.y * step + out.roi.y, nodes.width * step, nodes.height * step);
    const Eigen::Isometry3d X_CB = frame.X_BC.inverse();
    for (const double back : {0.0, options_.arm_reach_m}) {
      const Eigen::Vector3d p_B = out.detection->fingertip_B - back * out.detection->direction_B;
      if (const auto uv = frame.intrinsics.Project(X_CB * p_B)) box |= cv::Rect(static_cast<int>(uv->x()), static_cast<int>(uv->y()), 1, 1);
    }
    box = cv::Rect(box.x - options_.margin_px, box.y - options_.margin_px, box.width + 2 * options_.margin_px,
                   box.height + 2 * options_.margin_px);
    roi_ = box & cv::Rect(0, 0, frame.width(), frame.height());
    lost_ = 0;
  } else if ((roi_ || last_) && ++lost_ > options_.max_lost_frames) {
    Reset();
  }
  return out;
}

}  // namespace seeksim::detector::graph

#include "detector/fusion/paper_sensors.h"

#include <opencv2/imgproc.hpp>

#include "detector/fusion/seeksim_sensors.h"
#include "sim/check.h"

namespace seeksim::detector::fusion {

PaperSensors::PaperSensors(std::shared_ptr<const FusionModel> model)
    : model_(std::move(model)), shape_(GreyTemplates(model_->templates_rgb)), texture_(model_->templates_rgb) {
  SEEKSIM_THROW_UNLESS(model_->paper_background.has_value(), "the paper profile's model has no background GMM of equation 4");
}

void PaperSensors::Find(Snapshot& p) const {
  const FusionModel& model = *model_;
  const sim::SensorFrame& frame = p.frame;
  cv::Mat hsv;
  cv::cvtColor(frame.rgb, hsv, cv::COLOR_RGB2HSV);
  const cv::Mat foreground = model.paper_background->Foreground(frame.rgb);
  cv::bitwise_and(ColourMaskOfHsv(hsv, model.colour), foreground, p.object_mask);
  cv::bitwise_and(foreground, ~p.object_mask, p.hidden);
  const cv::Rect image(cv::Point(), frame.rgb.size());
  const double focal = model.focal_px > 0 ? model.focal_px : frame.intrinsics.fx;
  const Eigen::Isometry3d X_CB = p.X_BC.inverse();
  for (const PaperCandidate& q : FindPaperCandidates(frame.rgb, p.expected_area)) {
    Candidate c;
    c.bounds = cv::boundingRect(q.corners) & image;
    if (c.bounds.empty()) continue;
    std::vector<cv::Point> corners = q.corners;
    for (cv::Point& k : corners) k -= c.bounds.tl();
    c.mask = cv::Mat::zeros(c.bounds.size(), CV_8UC1);
    cv::fillConvexPoly(c.mask, corners, cv::Scalar(255));
    cv::Mat coloured;
    cv::bitwise_and(p.object_mask(c.bounds), c.mask, coloured);
    c.area = cv::countNonZero(coloured);
    c.centre = q.centre;
    c.floor_point = q.centre;
    c.view.X_BC = p.X_BC;
    c.view.X_BC_sigma = p.X_BC_sigma;
    c.view.K = frame.intrinsics;
    for (const cv::Point& k : q.contour) c.view.outline.emplace_back(k.x, k.y);
    c.guess = TriangleSimilarityPose(c.view, model.box, focal);
    const Eigen::Vector3d standing(c.guess.centre_B.x(), c.guess.centre_B.y(), model.options.floor_z);
    if (const auto uv = frame.intrinsics.Project(X_CB * standing)) {
      c.floor_point = cv::Point2f(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
    }
    for (int k = 0; k < 4; ++k) c.face[k] = cv::Point2d(q.corners[k].x, q.corners[k].y);
    c.face_area_px = q.area_px;
    c.visible = 1;
    p.candidates.push_back(std::move(c));
  }
}

void PaperSensors::Read(Snapshot& p, Candidate& c, Sensor sensor) const {
  if (sensor == Sensor::kShape) {
    c.shape = shape_.Score(p.grey, c.bounds, c.mask);
  } else if (sensor == Sensor::kTexture) {
    std::vector<cv::Point2f> face;
    for (const cv::Point2d& k : c.face) face.emplace_back(static_cast<float>(k.x), static_cast<float>(k.y));
    c.texture = texture_.Score(p.frame.rgb, cv::minAreaRect(face));
    c.texture_read = true;
  }
}

std::optional<BoxEstimate> PaperSensors::Locate(const Snapshot& p, const Candidate& c) const {
  if (c.view.outline.size() < 3) return std::nullopt;
  BoxEstimate e;
  e.centre_B = c.guess.centre_B;
  e.yaw = c.guess.yaw;
  e.pixels = c.area;
  e.triangle_distance = (c.guess.centre_B - p.X_BC.translation()).norm() - model_->box.height / 2;
  e.views = {c.view};
  e.corners_B = BoxCorners(BoxPose{e.centre_B, e.yaw}, model_->box);
  return e;
}

BoxEstimate PaperSensors::Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const {
  BoxEstimate e = estimate;
  e.views.insert(e.views.end(), more.begin(), more.end());
  const std::optional<BoxPose> pose = TriangleSimilarityOverViews(e.views, model_->box, model_->focal_px);
  if (!pose) return e;
  e.centre_B = pose->centre_B;
  e.yaw = pose->yaw;
  e.from_depth = false;
  e.corners_B = BoxCorners(BoxPose{e.centre_B, e.yaw}, model_->box);
  return e;
}

}  // namespace seeksim::detector::fusion

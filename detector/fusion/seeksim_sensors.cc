#include "detector/fusion/seeksim_sensors.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/fusion/paper_sensors.h"

namespace seeksim::detector::fusion {

std::vector<cv::Mat> GreyTemplates(const std::vector<cv::Mat>& rgb) {
  std::vector<cv::Mat> grey;
  for (const cv::Mat& t : rgb) {
    cv::Mat g;
    cv::cvtColor(t, g, cv::COLOR_RGB2GRAY);
    grey.push_back(g);
  }
  return grey;
}

double VisibleFraction(const std::vector<cv::Point2d>& silhouette, const cv::Mat& shown) {
  if (silhouette.size() < 3) return 0;
  std::vector<cv::Point> polygon;
  for (const cv::Point2d& q : silhouette) polygon.emplace_back(cvRound(q.x), cvRound(q.y));
  // Over the polygon's bounds in the image alone (it has no pixels elsewhere); fillPoly draws
  // pixel centres, so the bounds grow by one either way.
  const cv::Rect box = cv::boundingRect(polygon);
  const cv::Rect area_px = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) & cv::Rect(cv::Point(), shown.size());
  if (area_px.empty()) return 0;
  for (cv::Point& q : polygon) q -= area_px.tl();
  cv::Mat inside = cv::Mat::zeros(area_px.size(), CV_8UC1);
  cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255));
  const int area = cv::countNonZero(inside);
  if (area == 0) return 0;
  cv::bitwise_and(inside, shown(area_px), inside);
  return static_cast<double>(cv::countNonZero(inside)) / area;
}

std::unique_ptr<SnapshotSensors> MakeSnapshotSensors(std::shared_ptr<const FusionModel> model) {
  if (model->profile == DetectorProfile::kPaper) return std::make_unique<PaperSensors>(std::move(model));
  return std::make_unique<SeeksimSensors>(std::move(model));
}

SeeksimSensors::SeeksimSensors(std::shared_ptr<const FusionModel> model)
    : model_(std::move(model)), shape_(GreyTemplates(model_->templates_rgb)), texture_(GreyTemplates(model_->templates_rgb)) {}

void SeeksimSensors::Find(Snapshot& p) const {
  cv::Mat hsv;
  cv::cvtColor(p.frame.rgb, hsv, cv::COLOR_RGB2HSV);
  const cv::Mat foreground = model_->background.ForegroundOfHsv(hsv);
  cv::bitwise_and(ColourMaskOfHsv(hsv, model_->colour), foreground, p.object_mask);
  cv::bitwise_and(foreground, ~p.object_mask, p.hidden);

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(p.object_mask, labels, stats, centroids, 8, CV_32S);
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < model_->options.min_blob_fraction * p.expected_area) continue;
    const cv::Rect bounds(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                          stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    p.candidates.push_back(Examine(p, labels, i, bounds));
  }
}

Candidate SeeksimSensors::Examine(const Snapshot& p, const cv::Mat& labels, int label, const cv::Rect& bounds) const {
  const sim::SensorFrame& frame = p.frame;
  const FusionModel& model = *model_;
  Candidate c;
  c.read.fill(true);  // until the blob proves to have a face to read
  c.bounds = bounds;
  cv::compare(labels(bounds), label, c.mask, cv::CMP_EQ);
  c.area = cv::countNonZero(c.mask);
  const cv::Moments m = cv::moments(c.mask, true);
  c.centre = cv::Point2f(static_cast<float>(bounds.x + m.m10 / m.m00), static_cast<float>(bounds.y + m.m01 / m.m00));
  c.floor_point = c.centre;
  c.visible = 0;
  c.view.X_BC = p.X_BC;
  c.view.X_BC_sigma = p.X_BC_sigma;
  c.view.K = frame.intrinsics;
  for (const cv::Point2d& q : BlobOutline(c.mask)) c.view.outline.push_back(q + cv::Point2d(bounds.tl()));
  if (c.view.outline.size() < 8) return c;
  const double focal = model.focal_px > 0 ? model.focal_px : frame.intrinsics.fx;
  c.guess = TriangleSimilarityPose(c.view, model.box, focal);
  c.fit = FitBoxPose({c.view}, model.box, c.guess, FitOptions());
  c.silhouette = ProjectSilhouette(c.fit.pose, model.box, p.X_BC, frame.intrinsics);
  const Eigen::Isometry3d X_CB = p.X_BC.inverse();
  const Eigen::Vector3d standing(c.fit.pose.centre_B.x(), c.fit.pose.centre_B.y(), model.options.floor_z);
  if (const auto uv = frame.intrinsics.Project(X_CB * standing)) {
    c.floor_point = cv::Point2f(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
  }
  const auto top = TopFaceCorners(c.fit.pose, model.box);
  std::vector<cv::Point2f> quad;
  for (int k = 0; k < 4; ++k) {
    const auto uv = frame.intrinsics.Project(X_CB * top[k]);
    if (!uv) return c;
    c.face[k] = cv::Point2d(uv->x(), uv->y());
    quad.emplace_back(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
  }
  c.face_area_px = cv::contourArea(quad);
  // Where the box shows: its blob with the holes its print leaves filled.
  c.shown = cv::Mat::zeros(frame.rgb.size(), CV_8UC1);
  std::vector<cv::Point> outline;
  for (const cv::Point2d& q : c.view.outline) outline.emplace_back(cvRound(q.x), cvRound(q.y));
  cv::fillPoly(c.shown, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255));
  c.visible = VisibleFraction(c.silhouette, c.shown);
  c.read = {true, false, false};
  return c;
}

void SeeksimSensors::Read(Snapshot& p, Candidate& c, Sensor sensor) const {
  if (sensor == Sensor::kShape) {
    if (!p.keypoints) p.keypoints = shape_.Prepare(p.grey);
    c.shape_parts = shape_.Score(*p.keypoints, c.mask, c.bounds, c.view.outline, c.silhouette, c.face_area_px,
                                 p.frame.rgb.size(), p.hidden);
    c.shape = c.shape_parts.score();
  } else if (sensor == Sensor::kTexture) {
    const std::optional<double> texture = texture_.Score(p.grey, c.face, c.shown);
    c.texture = texture.value_or(0);
    c.texture_read = texture.has_value();
  }
}

BoxFitOptions SeeksimSensors::FitOptions() const {
  BoxFitOptions o;
  if (model_->options.floor_sigma_m > 0) {
    o.floor_z = model_->options.floor_z;
    o.floor_sigma_m = model_->options.floor_sigma_m;
  }
  return o;
}

std::optional<BoxEstimate> SeeksimSensors::FromDepth(const Snapshot& p, const Candidate& c) const {
  const sim::SensorFrame& frame = p.frame;
  if (frame.depth.empty()) return std::nullopt;
  std::vector<Eigen::Vector3d> points_B;
  for (int r = 0; r < c.mask.rows; ++r) {
    for (int k = 0; k < c.mask.cols; ++k) {
      if (!c.mask.at<unsigned char>(r, k)) continue;
      const int u = c.bounds.x + k, v = c.bounds.y + r;
      const float z = frame.depth.at<float>(v, u);
      if (std::isfinite(z)) points_B.push_back(p.X_BC * frame.intrinsics.Backproject(u, v, z));
    }
  }
  if (points_B.size() * 2 <= static_cast<size_t>(c.area)) return std::nullopt;
  // The box top is the highest surface of the blob; fit its footprint in the base XY plane.
  std::vector<double> z;
  for (const auto& q : points_B) z.push_back(q.z());
  std::nth_element(z.begin(), z.begin() + z.size() * 9 / 10, z.end());
  const double top_z = z[z.size() * 9 / 10];
  std::vector<cv::Point2f> top_xy;
  for (const auto& q : points_B) {
    if (q.z() > top_z - 0.01) top_xy.emplace_back(static_cast<float>(q.x() * 1000), static_cast<float>(q.y() * 1000));
  }
  if (top_xy.size() < 10) return std::nullopt;
  const cv::RotatedRect rect = cv::minAreaRect(top_xy);
  BoxEstimate e;
  e.centre_B = Eigen::Vector3d(rect.center.x / 1000.0, rect.center.y / 1000.0, top_z - model_->box.height / 2);
  e.yaw = std::remainder(rect.angle * M_PI / 180 + (rect.size.width >= rect.size.height ? 0.0 : M_PI / 2), M_PI);
  e.from_depth = true;
  return e;
}

std::optional<BoxEstimate> SeeksimSensors::Locate(const Snapshot& p, const Candidate& c) const {
  if (c.fit.points == 0) return std::nullopt;
  BoxEstimate e = FromDepth(p, c).value_or(BoxEstimate{});
  if (!e.from_depth) {
    e.centre_B = c.fit.pose.centre_B;
    e.yaw = c.fit.pose.yaw;
  }
  e.pixels = c.area;
  e.fit_rms_px = c.fit.rms_px;
  e.triangle_distance = (c.guess.centre_B - p.X_BC.translation()).norm() - model_->box.height / 2;
  e.views = {c.view};
  e.corners_B = BoxCorners(BoxPose{e.centre_B, e.yaw}, model_->box);
  return e;
}

BoxEstimate SeeksimSensors::Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const {
  BoxEstimate e = estimate;
  e.views.insert(e.views.end(), more.begin(), more.end());
  if (e.views.empty()) return e;
  // From the estimate alone: it is already a fit, which the other views refine rather than question.
  BoxFitOptions o = FitOptions();
  o.multi_start = false;
  const BoxFit fit = FitBoxPose(e.views, model_->box, BoxPose{estimate.centre_B, estimate.yaw}, o);
  e.centre_B = fit.pose.centre_B;
  e.yaw = fit.pose.yaw;
  e.fit_rms_px = fit.rms_px;
  e.from_depth = false;
  e.corners_B = BoxCorners(fit.pose, model_->box);
  return e;
}

}  // namespace seeksim::detector::fusion

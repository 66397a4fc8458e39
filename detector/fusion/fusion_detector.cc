#include "detector/fusion/fusion_detector.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"
#include "sim/lens_distortion.h"
#include "sim/stopwatch.h"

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

FusionDetector::FusionDetector(FusionModel model)
    : model_(std::move(model)),
      shape_(GreyTemplates(model_.templates_rgb)),
      texture_(GreyTemplates(model_.templates_rgb)) {
  model_.options.Validate();
}

namespace {
using Clock = std::chrono::steady_clock;
using sim::SecondsSince;

// The likelihood ratio p(e | present) / p(e | absent) (1 where the evidence says nothing).
double Ratio(const Evidence& e) {
  if (e.given_absent > 0) return e.given_present / e.given_absent;
  return e.given_present > 0 ? INFINITY : 1.0;
}
}  // namespace

FusionDetector::Prepared FusionDetector::Prepare(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC,
                                                 const PoseUncertainty& X_BC_sigma) const {
  // A calibrated lens's frame is seen as the pinhole image of its K.
  if (frame.intrinsics.distortion.any()) return Prepare(sim::Undistorted(frame), X_BC, X_BC_sigma);
  SEEKSIM_THROW_UNLESS(!frame.rgb.empty() && frame.rgb.type() == CV_8UC3, "FusionDetector: empty image from camera '"
                                                                              << frame.camera << "'");
  SEEKSIM_THROW_UNLESS(X_BC.matrix().allFinite(), "FusionDetector: camera pose has non-finite entries");
  const auto t0 = Clock::now();
  Prepared p;
  p.frame = frame;
  p.X_BC = X_BC;
  // Distance from the camera to the box top, along the optical axis, for a box on the floor.
  const double axis_down = -X_BC.linear().col(2).z();
  const double height = X_BC.translation().z() - model_.options.floor_z - model_.box.height;
  p.distance = std::max(0.05, height / std::max(axis_down, 0.2));
  const double f = frame.intrinsics.fx;
  p.expected_area = (f * model_.box.length / p.distance) * (f * model_.box.width / p.distance);
  cv::Mat hsv;
  cv::cvtColor(frame.rgb, hsv, cv::COLOR_RGB2HSV);
  const cv::Mat foreground = model_.background.ForegroundOfHsv(hsv);
  cv::bitwise_and(ColourMaskOfHsv(hsv, model_.colour), foreground, p.object_mask);
  cv::bitwise_and(foreground, ~p.object_mask, p.hidden);

  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(p.object_mask, labels, stats, centroids, 8, CV_32S);
  std::vector<int> blobs;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= model_.options.min_blob_fraction * p.expected_area) blobs.push_back(i);
  }
  if (blobs.empty()) return p;
  cv::cvtColor(frame.rgb, p.grey, cv::COLOR_RGB2GRAY);
  for (int i : blobs) {
    const cv::Rect bounds(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                          stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    p.candidates.push_back(Examine(frame, X_BC, labels, i, bounds));
    p.candidates.back().view.X_BC_sigma = X_BC_sigma;
  }
  // The colour reading's time, shared by the candidates it found.
  const double seconds = SecondsSince(t0) / p.candidates.size();
  for (Candidate& c : p.candidates) c.seconds[static_cast<int>(Sensor::kColour)] = seconds;
  return p;
}

Candidate FusionDetector::Examine(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC, const cv::Mat& labels,
                                  int label, const cv::Rect& bounds) const {
  Candidate c;
  c.read.fill(true);  // until the blob proves to have a face to read
  c.bounds = bounds;
  cv::compare(labels(bounds), label, c.mask, cv::CMP_EQ);
  c.area = cv::countNonZero(c.mask);
  const cv::Moments m = cv::moments(c.mask, true);
  c.centre = cv::Point2f(static_cast<float>(bounds.x + m.m10 / m.m00), static_cast<float>(bounds.y + m.m01 / m.m00));
  c.floor_point = c.centre;
  c.view.X_BC = X_BC;
  c.view.K = frame.intrinsics;
  for (const cv::Point2d& q : BlobOutline(c.mask)) c.view.outline.push_back(q + cv::Point2d(bounds.tl()));
  if (c.view.outline.size() < 8) return c;
  const double focal = model_.focal_px > 0 ? model_.focal_px : frame.intrinsics.fx;
  c.guess = TriangleSimilarityPose(c.view, model_.box, focal);
  c.fit = FitBoxPose({c.view}, model_.box, c.guess, FitOptions());
  c.silhouette = ProjectSilhouette(c.fit.pose, model_.box, X_BC, frame.intrinsics);
  const Eigen::Isometry3d X_CB = X_BC.inverse();
  const Eigen::Vector3d standing(c.fit.pose.centre_B.x(), c.fit.pose.centre_B.y(), model_.options.floor_z);
  if (const auto uv = frame.intrinsics.Project(X_CB * standing)) {
    c.floor_point = cv::Point2f(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
  }
  const auto top = TopFaceCorners(c.fit.pose, model_.box);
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

void FusionDetector::Read(Prepared& p, Candidate& c, Sensor sensor) const {
  const int s = static_cast<int>(sensor);
  if (c.read[s]) return;
  const auto t0 = Clock::now();
  const sim::SensorFrame& frame = p.frame;
  if (sensor == Sensor::kShape) {
    if (!p.keypoints) p.keypoints = shape_.Prepare(p.grey);
    c.shape = shape_.Score(*p.keypoints, c.mask, c.bounds, c.view.outline, c.silhouette, c.face_area_px, frame.rgb.size(),
                           p.hidden);
  } else if (sensor == Sensor::kTexture) {
    const std::optional<double> texture = texture_.Score(p.grey, c.face, c.shown);
    c.texture = texture.value_or(0);
    c.texture_read = texture.has_value();
  }
  c.read[s] = true;
  c.seconds[s] = SecondsSince(t0);
}

void FusionDetector::ReadAll(Prepared& p) const {
  for (Candidate& c : p.candidates) {
    for (Sensor s : kFileOrder) Read(p, c, s);
  }
}

BoxFitOptions FusionDetector::FitOptions() const {
  BoxFitOptions o;
  if (model_.options.floor_sigma_m > 0) {
    o.floor_z = model_.options.floor_z;
    o.floor_sigma_m = model_.options.floor_sigma_m;
  }
  return o;
}

double FusionDetector::RegionColour(const Prepared& p, const ImageRegion& region) const {
  cv::Mat inside;
  cv::bitwise_and(p.object_mask(region.bounds), region.MaskInBounds(), inside);
  return std::min(1.0, cv::countNonZero(inside) / p.expected_area);
}

SensorScores FusionDetector::CandidateScores(const Prepared& p, double region_colour, const Candidate& c) const {
  SensorScores s;
  s.colour = std::max(region_colour, std::min(1.0, c.area / p.expected_area));
  s.shape_read = c.read[static_cast<int>(Sensor::kShape)];
  if (s.shape_read) s.shape = c.shape.score();
  s.texture_read = c.read[static_cast<int>(Sensor::kTexture)] && c.texture_read;
  if (s.texture_read) s.texture = c.texture;
  s.visible = c.visible;
  return s;
}

FusionDetector::Judgement FusionDetector::Judge(Prepared& p, const ImageRegion& region, const Settle& settle) const {
  return ReadRegion(p, region, settle, false);
}

FusionDetector::Judgement FusionDetector::Choose(Prepared& p, const ImageRegion& region) const {
  return ReadRegion(p, region, Settle{}, true);
}

FusionDetector::Judgement FusionDetector::ReadRegion(Prepared& p, const ImageRegion& region, const Settle& settle,
                                                     bool until_chosen) const {
  Judgement j;
  if (region.empty()) return j;
  // Colour: the fraction of the box's expected area that matches (seed 001), counting the whole blob of
  // a candidate that stands in the region.
  const double colour = RegionColour(p, region);
  j.scores.colour = colour;
  j.region_colour = colour;
  std::vector<Candidate*> standing;
  for (Candidate& c : p.candidates) {
    if (region.Catches(c.floor_point)) standing.push_back(&c);
  }
  // A network not trained yet (training scores its samples before it counts them) reads everything.
  const bool untrained = model_.cpt.empty();
  const bool may_stop = !untrained && (until_chosen || !settle.never());
  std::vector<Candidate*> live = standing;
  const SensorSequence& order = may_stop ? model_.sensor_order.sensors : kFileOrder;
  for (int k = 0; k < kNumSensors && !live.empty(); ++k) {
    for (Candidate* c : live) Read(p, *c, order[k]);
    if (!may_stop || k + 1 == kNumSensors) continue;
    // How much each candidate could say for the box once the rest is read; the region's evidence is
    // its likeliest candidate's, so its bounds are the greatest of each.
    std::vector<std::pair<Evidence, Evidence>> bounds;
    double most_low = 0;
    for (Candidate* c : live) {
      std::array<bool, kNumSensors> pending;
      for (int s = 0; s < kNumSensors; ++s) pending[s] = !c->read[s];
      bounds.push_back(model_.cpt.EvidenceBounds(Discretize(CandidateScores(p, colour, *c)), pending));
      most_low = std::max(most_low, Ratio(bounds.back().first));
    }
    std::vector<Candidate*> kept;
    std::pair<Evidence, Evidence> region_bounds{Evidence{0, 1}, Evidence{0, 1}};
    for (size_t i = 0; i < live.size(); ++i) {
      if (Ratio(bounds[i].second) < most_low) continue;  // another candidate is likelier whatever this one reads
      kept.push_back(live[i]);
      if (Ratio(bounds[i].first) >= Ratio(region_bounds.first)) region_bounds.first = bounds[i].first;
      if (Ratio(bounds[i].second) >= Ratio(region_bounds.second)) region_bounds.second = bounds[i].second;
    }
    live = kept;
    const Settled settled = SettledBy(region_bounds, settle);
    // Settled high, the look needs its candidate: only where one is left.
    if (settled == Settled::kBelow || (settled == Settled::kAtOrAbove && live.size() == 1)) {
      j.settled = settled;
      break;
    }
    if (until_chosen && live.size() == 1) break;
  }
  // The candidate whose scores say most for the box (the highest likelihood ratio), so that a look-alike
  // beside a partly hidden box does not speak for the region; among equals, and untrained, the best
  // outline and print.
  double best_ratio = 0;
  for (Candidate* c : live) {
    const SensorScores s = CandidateScores(p, colour, *c);
    const double ratio = untrained ? 1 : Ratio(Likelihoods(s));
    const bool better = !j.candidate || ratio > best_ratio ||
                        (ratio == best_ratio && s.shape + s.texture > j.scores.shape + j.scores.texture);
    if (better) j.candidate = static_cast<size_t>(c - p.candidates.data()), j.scores = s, best_ratio = ratio;
  }
  if (!untrained) j.evidence = Likelihoods(j.scores);  // untrained, the evidence says nothing
  for (const Candidate* c : standing) {
    for (int s = 0; s < kNumSensors; ++s) j.seconds[s] += c->read[s] ? c->seconds[s] : 0;
  }
  return j;
}

Evidence FusionDetector::Complete(std::vector<View>& views, const Settle& settle, Settled* settled) const {
  if (settled) *settled = Settled::kOpen;
  const bool untrained = model_.cpt.empty();
  const bool may_settle = !untrained && !settle.never();
  const SensorSequence& order = may_settle ? model_.sensor_order.sensors : kFileOrder;
  const auto candidate = [](View& v) -> Candidate& { return v.prepared.candidates[*v.judged.candidate]; };
  const auto scores = [&](const View& v) {
    return CandidateScores(v.prepared, v.judged.region_colour, v.prepared.candidates[*v.judged.candidate]);
  };
  for (int k = 0; k <= kNumSensors; ++k) {
    if (may_settle) {
      // How far the product could still move: each view's bounds given its pending sensors.
      std::pair<Evidence, Evidence> product;
      bool pending = false;
      for (const View& v : views) {
        if (!v.judged.candidate) {
          product.first *= v.judged.evidence;
          product.second *= v.judged.evidence;
          continue;
        }
        std::array<bool, kNumSensors> unread;
        for (int s = 0; s < kNumSensors; ++s) pending |= unread[s] = !v.prepared.candidates[*v.judged.candidate].read[s];
        const auto bounds = model_.cpt.EvidenceBounds(Discretize(scores(v)), unread);
        product.first *= bounds.first;
        product.second *= bounds.second;
      }
      const Settled by = SettledBy(product, settle);
      if (by != Settled::kOpen) {
        if (settled && pending) *settled = by;
        break;
      }
    }
    if (k == kNumSensors) break;
    for (View& v : views) {
      if (v.judged.candidate) Read(v.prepared, candidate(v), order[k]);
    }
  }
  Evidence e;
  for (const View& v : views) {
    // Untrained, a candidate's evidence says nothing (as Judge's).
    if (!v.judged.candidate) e *= v.judged.evidence;
    else if (!untrained) e *= Likelihoods(scores(v));
  }
  return e;
}

SensorScores FusionDetector::Score(Prepared& p, const ImageRegion& region) const { return Judge(p, region).scores; }

Observation FusionDetector::Discretize(const SensorScores& s) const {
  Observation o;
  o.levels[0] = fusion::Discretize(s.colour, model_.options.colour);
  o.levels[1] = fusion::Discretize(s.shape, model_.options.shape);
  o.levels[2] = fusion::Discretize(s.texture, model_.options.texture);
  o.read[1] = s.shape_read;
  o.read[2] = s.texture_read;
  o.partial = s.visible < model_.options.partial_below;
  return o;
}

Evidence FusionDetector::Likelihoods(const SensorScores& s) const { return model_.cpt.Likelihoods(Discretize(s)); }

double FusionDetector::Posterior(const SensorScores& s, double prior) const {
  return model_.cpt.Posterior(Discretize(s), prior);
}

std::optional<BoxEstimate> FusionDetector::FromDepth(const Prepared& p, const Candidate& c) const {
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
  e.centre_B = Eigen::Vector3d(rect.center.x / 1000.0, rect.center.y / 1000.0, top_z - model_.box.height / 2);
  e.yaw = std::remainder(rect.angle * M_PI / 180 + (rect.size.width >= rect.size.height ? 0.0 : M_PI / 2), M_PI);
  e.from_depth = true;
  return e;
}

std::optional<BoxEstimate> FusionDetector::Localize(Prepared& p, const ImageRegion& region) const {
  const Judgement j = Judge(p, region);
  if (!j.candidate) return std::nullopt;
  return Locate(p, p.candidates[*j.candidate]);
}

std::optional<BoxEstimate> FusionDetector::Locate(const Prepared& p, const Candidate& c) const {
  if (c.fit.points == 0) return std::nullopt;
  BoxEstimate e = FromDepth(p, c).value_or(BoxEstimate{});
  if (!e.from_depth) {
    e.centre_B = c.fit.pose.centre_B;
    e.yaw = c.fit.pose.yaw;
  }
  e.pixels = c.area;
  e.fit_rms_px = c.fit.rms_px;
  e.triangle_distance = (c.guess.centre_B - p.X_BC.translation()).norm() - model_.box.height / 2;
  e.views = {c.view};
  e.corners_B = BoxCorners(BoxPose{e.centre_B, e.yaw}, model_.box);
  return e;
}

BoxEstimate FusionDetector::Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const {
  BoxEstimate e = estimate;
  e.views.insert(e.views.end(), more.begin(), more.end());
  if (e.views.empty()) return e;
  // From the estimate alone: it is already a fit, which the other views refine rather than question.
  BoxFitOptions o = FitOptions();
  o.multi_start = false;
  const BoxFit fit = FitBoxPose(e.views, model_.box, BoxPose{estimate.centre_B, estimate.yaw}, o);
  e.centre_B = fit.pose.centre_B;
  e.yaw = fit.pose.yaw;
  e.fit_rms_px = fit.rms_px;
  e.from_depth = false;
  e.corners_B = BoxCorners(fit.pose, model_.box);
  return e;
}

}  // namespace seeksim::detector::fusion

#include "detector/fusion/shape_sensor.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::detector::fusion {

namespace {
// `hidden` is empty, or an 8-bit mask of the image's size.
void CheckHidden(const cv::Mat& hidden, cv::Size image, const char* who) {
  SEEKSIM_THROW_UNLESS(hidden.empty() || (hidden.type() == CV_8UC1 && hidden.size() == image),
                       who << ": the hidden mask must be 8-bit and " << image.width << " x " << image.height);
}
}  // namespace

double SilhouetteIou(const cv::Mat& blob, const cv::Rect& bounds, const std::vector<cv::Point2d>& polygon, cv::Size image,
                     const cv::Mat& hidden) {
  CheckHidden(hidden, image, "SilhouetteIou");
  if (polygon.size() < 3 || bounds.area() <= 0) return 0;
  std::vector<cv::Point> poly;
  for (const cv::Point2d& p : polygon) poly.emplace_back(cvRound(p.x), cvRound(p.y));
  const cv::Rect area = (bounds | cv::boundingRect(poly)) & cv::Rect(cv::Point(0, 0), image);
  if ((bounds & area) != bounds) return 0;
  cv::Mat a = cv::Mat::zeros(area.size(), CV_8UC1), b = cv::Mat::zeros(area.size(), CV_8UC1);
  blob.copyTo(a(bounds - area.tl()));
  for (cv::Point& p : poly) p -= area.tl();
  cv::fillConvexPoly(b, poly, cv::Scalar(255));
  if (!hidden.empty()) b.setTo(0, hidden(area) & ~a);
  cv::Mat both, either;
  cv::bitwise_and(a, b, both);
  cv::bitwise_or(a, b, either);
  const int u = cv::countNonZero(either);
  return u > 0 ? static_cast<double>(cv::countNonZero(both)) / u : 0.0;
}

double SilhouetteSupport(const std::vector<cv::Point2d>& outline, const std::vector<cv::Point2d>& polygon, cv::Size image,
                         double tolerance_px, const cv::Mat& hidden) {
  CheckHidden(hidden, image, "SilhouetteSupport");
  if (polygon.size() < 3 || outline.empty()) return 0;
  // Distance to the nearest outline pixel over the polygon's bounds (grown by the tolerance).
  std::vector<cv::Point> corners;
  for (const cv::Point2d& p : polygon) corners.emplace_back(cvRound(p.x), cvRound(p.y));
  const int pad = static_cast<int>(std::ceil(tolerance_px)) + 2;
  const cv::Rect grown = cv::boundingRect(corners);
  const cv::Rect area = cv::Rect(grown.x - pad, grown.y - pad, grown.width + 2 * pad, grown.height + 2 * pad) &
                        cv::Rect(cv::Point(0, 0), image);
  if (area.empty()) return 0;
  cv::Mat not_edge(area.size(), CV_8UC1, cv::Scalar(255));
  for (const cv::Point2d& p : outline) {
    const cv::Point q(cvRound(p.x) - area.x, cvRound(p.y) - area.y);
    if (q.inside(cv::Rect(cv::Point(0, 0), area.size()))) not_edge.at<unsigned char>(q) = 0;
  }
  cv::Mat distance;
  cv::distanceTransform(not_edge, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  int seen = 0, supported = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const cv::Point2d a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const int steps = std::max(1, static_cast<int>(std::ceil(cv::norm(b - a))));
    for (int k = 0; k < steps; ++k) {
      const cv::Point2d p = a + (b - a) * (static_cast<double>(k) / steps);
      const cv::Point q(cvRound(p.x), cvRound(p.y));
      if (!q.inside(area) || (!hidden.empty() && hidden.at<unsigned char>(q))) continue;
      ++seen;
      supported += distance.at<float>(q - area.tl()) <= tolerance_px;
    }
  }
  return seen >= 10 ? static_cast<double>(supported) / seen : 0.0;
}

ShapeSensor::ShapeSensor(const std::vector<cv::Mat>& faces_grey, const ShapeOptions& options)
    : options_(options),
      orb_(cv::ORB::create(options.orb_features, 1.2f, 8, options.patch_px, 0, 2, cv::ORB::HARRIS_SCORE, options.patch_px)) {
  SEEKSIM_THROW_UNLESS(!faces_grey.empty(), "ShapeSensor: no templates");
  for (const cv::Mat& f : faces_grey) {
    SEEKSIM_THROW_UNLESS(!f.empty() && f.type() == CV_8UC1, "ShapeSensor: a template is empty or not grey");
    std::vector<cv::KeyPoint> kp;
    Template t;
    t.face = f.size();
    // A face a dim or soft camera saw (auto-exposure, blur, JPEG) may have no corner above FAST's
    // usual threshold: lower it until the face has a few.
    for (int fast : {20, 10, 5}) {
      const cv::Ptr<cv::ORB> orb = fast == 20 ? orb_ : cv::ORB::create(options.orb_features, 1.2f, 8, options.patch_px, 0, 2,
                                                                         cv::ORB::HARRIS_SCORE, options.patch_px, fast);
      orb->detectAndCompute(f, cv::noArray(), kp, t.descriptors);
      if (kp.size() >= 4) break;
    }
    for (const cv::KeyPoint& k : kp) t.points.push_back(k.pt);
    if (t.points.size() >= 4) templates_.push_back(std::move(t));
  }
  SEEKSIM_THROW_UNLESS(!templates_.empty(), "ShapeSensor: the templates give no ORB keypoints");
}

ShapeSensor::Prepared ShapeSensor::Prepare(const cv::Mat& grey) const {
  SEEKSIM_THROW_UNLESS(!grey.empty() && grey.type() == CV_8UC1, "ShapeSensor: the image is empty or not grey");
  Prepared p;
  orb_->detectAndCompute(grey, cv::noArray(), p.keypoints, p.descriptors);
  return p;
}

bool ShapeSensor::Plausible(const cv::Mat& H, const Template& t, double face_area_px) const {
  const float w = static_cast<float>(t.face.width), h = static_cast<float>(t.face.height);
  std::vector<cv::Point2f> corners = {{0, 0}, {w, 0}, {w, h}, {0, h}}, mapped;
  cv::perspectiveTransform(corners, mapped, H);
  if (!cv::isContourConvex(mapped)) return false;
  const double area = cv::contourArea(mapped);
  if (area < 0.5 * face_area_px || area > 2.0 * face_area_px) return false;
  const auto side = [&](int a, int b) { return cv::norm(mapped[a] - mapped[b]); };
  const double aspect = (side(0, 1) + side(2, 3)) / std::max(1e-9, side(1, 2) + side(3, 0));
  const double expected = static_cast<double>(t.face.width) / t.face.height;
  return aspect > expected / 1.4 && aspect < expected * 1.4;
}

int ShapeSensor::Inliers(const Prepared& p, const cv::Rect& area, double face_area_px, int enough) const {
  cv::Mat descriptors;
  std::vector<cv::Point2f> points;
  for (size_t i = 0; i < p.keypoints.size(); ++i) {
    if (!area.contains(p.keypoints[i].pt)) continue;
    descriptors.push_back(p.descriptors.row(static_cast<int>(i)));
    points.push_back(p.keypoints[i].pt);
  }
  if (descriptors.rows < 4) return 0;
  // One template's inliers (0 where its homography is implausible); `best`, the most found so far,
  // skips a template that could not beat it: a homography's inliers are some of its matches.
  const auto fit = [&](const Template& t, int best) {
    const cv::BFMatcher matcher(cv::NORM_HAMMING);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(descriptors, t.descriptors, knn, 2);
    std::vector<cv::Point2f> from, to;
    for (const auto& m : knn) {
      if (m.size() == 2 && m[0].distance < options_.ratio * m[1].distance) {
        from.push_back(t.points[m[0].trainIdx]);
        to.push_back(points[m[0].queryIdx]);
      }
    }
    if (from.size() < 5 || static_cast<int>(from.size()) <= best) return 0;
    cv::Mat inliers;
    const cv::Mat H = cv::findHomography(from, to, cv::RANSAC, options_.ransac_px, inliers, 500, 0.995);
    return !H.empty() && Plausible(H, t, face_area_px) ? cv::countNonZero(inliers) : 0;
  };
  // The templates split between the threads (RANSAC draws from a generator of its own per call, so
  // the count is the same whatever the split), each thread's in turn until it has `enough`.
  std::vector<int> found(templates_.size(), 0);
  cv::parallel_for_(cv::Range(0, static_cast<int>(templates_.size())), [&](const cv::Range& range) {
    int best = 0;
    for (int i = range.start; i < range.end && best < enough; ++i) best = std::max(best, found[i] = fit(templates_[i], best));
  });
  return *std::max_element(found.begin(), found.end());
}

ShapeSensor::Parts ShapeSensor::Score(const Prepared& p, const cv::Mat& blob, const cv::Rect& bounds,
                                      const std::vector<cv::Point2d>& outline, const std::vector<cv::Point2d>& silhouette,
                                      double face_area_px, cv::Size image, const cv::Mat& hidden) const {
  Parts parts;
  parts.iou = SilhouetteIou(blob, bounds, silhouette, image, hidden);
  parts.support = SilhouetteSupport(outline, silhouette, image, options_.support_px, hidden);
  const auto mapped = [](double x, double floor, double full) { return std::clamp((x - floor) / (full - floor), 0.0, 1.0); };
  parts.outline = std::max(mapped(parts.iou, options_.iou_floor, options_.iou_full),
                           mapped(parts.support, options_.support_floor, options_.support_full));
  const cv::Rect grown(bounds.x - bounds.width / 8, bounds.y - bounds.height / 8, bounds.width * 5 / 4, bounds.height * 5 / 4);
  parts.keypoints = std::min(1.0, static_cast<double>(Inliers(p, grown, face_area_px, options_.saturating_inliers)) /
                                               options_.saturating_inliers);
  return parts;
}

}  // namespace seeksim::detector::fusion

#include "detector/fusion/box_pose_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "sim/check.h"

namespace seeksim::detector::fusion {

namespace {

Eigen::Isometry3d BoxFrame(const BoxPose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = pose.centre_B;
  return X;
}

BoxPose PoseOf(const Eigen::VectorXd& x) { return {Eigen::Vector3d(x[0], x[1], x[2]), x[3]}; }

// Residuals of the outline points of every view against the silhouette at x = (x, y, z, yaw).
struct SilhouetteResiduals {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  const std::vector<BoxObservation>* views;
  const std::vector<std::vector<cv::Point2d>>* points;  // per view, the points in use
  BoxDimensions box;
  int count = 0;               // outline points
  double standing_z = NAN;     // the centre's height on the floor, when the prior is on
  double prior_weight = 0;     // px per metre of the prior's residual
  double inside_px = 0;        // > 0: a point d px inside the silhouette counts c atan(d / c) px, c = inside_px
  std::vector<double> weights; // per view (ViewWeights); empty: 1

  int inputs() const { return 4; }
  int values() const { return count + (std::isfinite(standing_z) ? 1 : 0); }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
    const BoxPose pose = PoseOf(x);
    int k = 0;
    for (size_t v = 0; v < views->size(); ++v) {
      const std::vector<cv::Point2d> hull = ProjectSilhouette(pose, box, (*views)[v].X_BC, (*views)[v].K);
      const double w = weights.empty() ? 1.0 : weights[v];
      for (const cv::Point2d& p : (*points)[v]) {
        const double d = hull.empty() ? 1e3 : SignedDistance(hull, p);
        f[k++] = w * (inside_px > 0 && d > 0 ? inside_px * std::atan(d / inside_px) : d);
      }
    }
    if (std::isfinite(standing_z)) f[k] = prior_weight * (x[2] - standing_z);
    return 0;
  }
};

// Evenly spaced outline points away from the image border.
std::vector<cv::Point2d> UsablePoints(const BoxObservation& view, const BoxFitOptions& o) {
  std::vector<cv::Point2d> inside;
  for (const cv::Point2d& p : view.outline) {
    if (p.x >= o.border_px && p.y >= o.border_px && p.x <= view.K.width - 1 - o.border_px &&
        p.y <= view.K.height - 1 - o.border_px) {
      inside.push_back(p);
    }
  }
  if (static_cast<int>(inside.size()) <= o.outline_samples) return inside;
  std::vector<cv::Point2d> sampled;
  for (int i = 0; i < o.outline_samples; ++i) sampled.push_back(inside[i * inside.size() / o.outline_samples]);
  return sampled;
}

struct Pass {
  Eigen::VectorXd x;
  bool converged = false;
};

// The height of the centre of a box standing on the floor of `o`.
double StandingZ(const BoxDimensions& box, const BoxFitOptions& o) { return o.floor_z + box.height / 2; }

// Each view's weight, relative to a view whose pose is exact: outline_sigma_px over the error one of
// its n points stands for when the pose error s px (the view's X_BC_sigma at the distance of the box
// at `centre`) moves them all alike, sqrt(outline_sigma_px^2 + n s^2).
std::vector<double> ViewWeights(const std::vector<BoxObservation>& views, const std::vector<std::vector<cv::Point2d>>& points,
                                const Eigen::Vector3d& centre, const BoxFitOptions& o) {
  std::vector<double> weights;
  for (size_t v = 0; v < views.size(); ++v) {
    const BoxObservation& view = views[v];
    const double distance = std::max(0.05, (view.X_BC.inverse() * centre).z());
    const double focal = (view.K.fx + view.K.fy) / 2;
    const double shift_px = focal * (view.X_BC_sigma.position_m / distance + view.X_BC_sigma.angle_rad);
    const double n = static_cast<double>(points[v].size());
    weights.push_back(o.outline_sigma_px / std::sqrt(o.outline_sigma_px * o.outline_sigma_px + n * shift_px * shift_px));
  }
  return weights;
}

// The residuals of `points`, weighted per view, with the floor prior of `o`, if any.
SilhouetteResiduals Residuals(const std::vector<BoxObservation>& views, const std::vector<std::vector<cv::Point2d>>& points,
                              const BoxDimensions& box, const BoxFitOptions& o, std::vector<double> weights) {
  SilhouetteResiduals f{&views, &points, box, 0, NAN, 0, 0, {}};
  f.weights = std::move(weights);
  double heft = 0;  // sum of the points' squared weights
  for (size_t v = 0; v < points.size(); ++v) {
    f.count += static_cast<int>(points[v].size());
    const double w = f.weights.empty() ? 1.0 : f.weights[v];
    heft += w * w * static_cast<double>(points[v].size());
  }
  if (std::isfinite(o.floor_z)) {
    f.standing_z = StandingZ(box, o);
    // One residual as heavy as all the points: sqrt(heft) px for each sigma off.
    f.prior_weight = std::sqrt(std::max(heft, 1e-12)) / o.floor_sigma_m;
  }
  return f;
}

Pass Minimize(const std::vector<BoxObservation>& views, const std::vector<std::vector<cv::Point2d>>& points,
              const BoxDimensions& box, Eigen::VectorXd x, const BoxFitOptions& o, const std::vector<double>& weights,
              double inside_px = 0) {
  SilhouetteResiduals f = Residuals(views, points, box, o, weights);
  f.inside_px = inside_px;
  const int max_iterations = o.max_iterations;
  Eigen::NumericalDiff<SilhouetteResiduals, Eigen::Central> diff(f, 1e-6);
  Eigen::LevenbergMarquardt<decltype(diff)> lm(diff);
  lm.parameters.maxfev = max_iterations * 10;
  const int status = lm.minimize(x);
  return {x, status >= 1 && status <= 4};
}

}  // namespace

std::array<Eigen::Vector3d, 8> BoxCorners(const BoxPose& pose, const BoxDimensions& box) {
  const Eigen::Isometry3d X = BoxFrame(pose);
  std::array<Eigen::Vector3d, 8> corners;
  for (int i = 0; i < 8; ++i) {
    corners[i] = X * Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * box.length, (i & 2 ? 0.5 : -0.5) * box.width,
                                     (i & 4 ? 0.5 : -0.5) * box.height);
  }
  return corners;
}

std::array<Eigen::Vector3d, 4> TopFaceCorners(const BoxPose& pose, const BoxDimensions& box) {
  const Eigen::Isometry3d X = BoxFrame(pose);
  const double a = box.length / 2, b = box.width / 2, c = box.height / 2;
  return {X * Eigen::Vector3d(-a, -b, c), X * Eigen::Vector3d(a, -b, c), X * Eigen::Vector3d(a, b, c),
          X * Eigen::Vector3d(-a, b, c)};
}

std::vector<cv::Point2d> ProjectSilhouette(const BoxPose& pose, const BoxDimensions& box, const Eigen::Isometry3d& X_BC,
                                           const sim::CameraIntrinsics& K) {
  const Eigen::Isometry3d X_CB = X_BC.inverse();
  std::vector<cv::Point2d> projected;
  std::vector<cv::Point2f> for_hull;
  for (const Eigen::Vector3d& corner : BoxCorners(pose, box)) {
    const auto uv = K.Project(X_CB * corner);
    if (!uv) return {};
    projected.emplace_back(uv->x(), uv->y());
    for_hull.emplace_back(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
  }
  std::vector<int> order;
  cv::convexHull(for_hull, order, false, false);
  std::vector<cv::Point2d> hull;
  for (int i : order) hull.push_back(projected[i]);
  return hull;
}

double SignedDistance(const std::vector<cv::Point2d>& poly, const cv::Point2d& p) {
  // The nearest edge by squared distance, one square root at the end: sqrt is monotonic and
  // correctly rounded, so this is the distance a root per edge gives, to the bit.
  double nearest2 = INFINITY;
  int positive = 0, negative = 0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const cv::Point2d a = poly[i], b = poly[i + 1 < n ? i + 1 : 0];
    const cv::Point2d ab = b - a, ap = p - a;
    const double length2 = ab.dot(ab);
    const double t = length2 > 0 ? std::clamp(ap.dot(ab) / length2, 0.0, 1.0) : 0.0;
    const cv::Point2d d = ap - t * ab;
    nearest2 = std::min(nearest2, d.dot(d));
    const double cross = ab.x * ap.y - ab.y * ap.x;
    positive += cross > 0;
    negative += cross < 0;
  }
  const double nearest = std::sqrt(nearest2);
  const bool inside = positive == 0 || negative == 0;
  return inside ? nearest : -nearest;
}

BoxPose TriangleSimilarityPose(const BoxObservation& view, const BoxDimensions& box, double focal_px) {
  SEEKSIM_THROW_UNLESS(view.outline.size() >= 3, "TriangleSimilarityPose: the blob's outline has "
                                                     << view.outline.size() << " points");
  std::vector<cv::Point2f> outline;
  for (const cv::Point2d& p : view.outline) outline.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  const cv::RotatedRect rect = cv::minAreaRect(outline);
  const double long_px = std::max(1.0f, std::max(rect.size.width, rect.size.height));
  // Algorithm 3: distance = width * F / pixels (here the long side) to the top face; the centre is half a box further.
  const double distance = box.length * focal_px / long_px;
  BoxPose pose;
  const Eigen::Vector3d ray = view.K.Backproject(rect.center.x, rect.center.y, 1.0);
  pose.centre_B = view.X_BC * (ray * (distance + box.height / 2));
  const double angle = rect.angle * M_PI / 180 + (rect.size.width >= rect.size.height ? 0.0 : M_PI / 2);
  const Eigen::Vector3d axis_B = view.X_BC.linear() * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
  pose.yaw = std::atan2(axis_B.y(), axis_B.x());
  return pose;
}

std::optional<BoxPose> TriangleSimilarityOverViews(const std::vector<BoxObservation>& views, const BoxDimensions& box, double focal_px) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0, nearest = std::numeric_limits<double>::infinity();
  BoxPose out;
  for (const BoxObservation& v : views) {
    if (v.outline.size() < 3) continue;
    const BoxPose pose = TriangleSimilarityPose(v, box, focal_px > 0 ? focal_px : v.K.fx);
    const double d = std::max(1e-3, (pose.centre_B - v.X_BC.translation()).norm());
    const double w = 1 / (d * d * d * d);
    sum += w * pose.centre_B;
    total += w;
    if (d < nearest) nearest = d, out.yaw = pose.yaw;
  }
  if (total == 0) return std::nullopt;
  out.centre_B = sum / total;
  return out;
}

BoxFit FitBoxPose(const std::vector<BoxObservation>& views, const BoxDimensions& box, const BoxPose& initial,
                  const BoxFitOptions& o) {
  SEEKSIM_THROW_UNLESS(!views.empty(), "FitBoxPose: no view");
  std::vector<std::vector<cv::Point2d>> points;
  int total = 0;
  for (const BoxObservation& v : views) {
    points.push_back(UsablePoints(v, o));
    total += static_cast<int>(points.back().size());
  }
  SEEKSIM_THROW_UNLESS(total >= 6, "FitBoxPose: " << total << " usable outline points (at least 6 needed)");
  SEEKSIM_THROW_UNLESS(std::isnan(o.floor_z) || (std::isfinite(o.floor_z) && o.floor_sigma_m > 0),
                       "FitBoxPose: floor_z = " << o.floor_z << ", floor_sigma_m = " << o.floor_sigma_m << " (finite, and a sigma > 0)");
  Eigen::Vector3d start = initial.centre_B;
  if (std::isfinite(o.floor_z)) {
    // Slide the start along the first view's ray through it to the height where the box stands.
    const Eigen::Vector3d eye = views.front().X_BC.translation(), ray = start - eye;
    const double standing = StandingZ(box, o);
    if (std::abs(ray.z()) > 1e-6 && (standing - eye.z()) / ray.z() > 0) start = eye + ray * ((standing - eye.z()) / ray.z());
  }
  // First pass: points far inside the silhouette (an occluder's edge across the blob) pull ever less.
  // From the start and from starts moved half the box's length or width along its axes, each also
  // turned a quarter turn (a blob cut by an occluder shows one end of the box, which end and which way
  // the box lies the start cannot tell): the lowest cost wins.
  std::vector<Eigen::Vector4d> starts = {Eigen::Vector4d(start.x(), start.y(), start.z(), initial.yaw)};
  if (o.multi_start) {
    for (const double yaw : {initial.yaw, initial.yaw + M_PI / 2}) {
      const Eigen::Vector3d along(std::cos(yaw), std::sin(yaw), 0), across(-along.y(), along.x(), 0);
      const Eigen::Vector3d shifts[] = {Eigen::Vector3d::Zero(), box.length / 2 * along, -box.length / 2 * along,
                                        box.width / 2 * across, -box.width / 2 * across};
      for (const Eigen::Vector3d& shift : shifts) {
        if (yaw == initial.yaw && shift.isZero()) continue;  // the start itself, already in
        const Eigen::Vector3d s = start + shift;
        starts.emplace_back(s.x(), s.y(), s.z(), yaw);
      }
    }
  }
  SEEKSIM_THROW_UNLESS(o.outline_sigma_px > 0, "FitBoxPose: outline_sigma_px = " << o.outline_sigma_px << " must be > 0");
  for (const BoxObservation& v : views) {
    SEEKSIM_THROW_UNLESS(std::isfinite(v.X_BC_sigma.position_m) && v.X_BC_sigma.position_m >= 0 &&
                             std::isfinite(v.X_BC_sigma.angle_rad) && v.X_BC_sigma.angle_rad >= 0,
                         "FitBoxPose: a view's pose sigma (" << v.X_BC_sigma.position_m << " m, " << v.X_BC_sigma.angle_rad
                                                             << " rad) must be finite and >= 0");
  }
  const std::vector<double> weights = ViewWeights(views, points, start, o);
  Pass pass;
  double best_cost = INFINITY;
  for (const Eigen::Vector4d& s : starts) {
    Eigen::VectorXd x = s;
    const Pass tried = Minimize(views, points, box, x, o, weights, o.inside_px);
    SilhouetteResiduals cost = Residuals(views, points, box, o, weights);
    cost.inside_px = o.inside_px;
    Eigen::VectorXd r(cost.values());
    cost(tried.x, r);
    if (r.squaredNorm() < best_cost) best_cost = r.squaredNorm(), pass = tried;
  }

  // Second pass without the outliers of the first, judged within each view by its distances in
  // pixels: a view whose reported pose disagrees with the others' is off as a whole, which is no
  // outlier (across views, the closest would lose its points first).
  SilhouetteResiduals f = Residuals(views, points, box, o, {});
  Eigen::VectorXd r(f.values());
  f(pass.x, r);
  std::vector<std::vector<cv::Point2d>> kept(points.size());
  int k = 0, kept_total = 0;
  for (size_t v = 0; v < points.size(); ++v) {
    const int n = static_cast<int>(points[v].size());
    std::vector<double> magnitudes(n);
    for (int i = 0; i < n; ++i) magnitudes[i] = std::abs(r[k + i]);
    std::vector<double> sorted = magnitudes;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double cut = n > 0 ? std::max(o.trim_px, 3 * sorted[n / 2]) : 0;
    for (int i = 0; i < n; ++i) {
      if (magnitudes[i] <= cut) kept[v].push_back(points[v][i]), ++kept_total;
    }
    k += n;
  }
  if (kept_total >= 6 && kept_total < total) pass = Minimize(views, kept, box, pass.x, o, ViewWeights(views, kept, start, o));
  else kept = points, kept_total = total;

  BoxFit fit;
  fit.pose = PoseOf(pass.x);
  fit.pose.yaw = std::remainder(fit.pose.yaw, M_PI);  // a box looks the same turned half a turn
  fit.converged = pass.converged;
  fit.points = kept_total;
  fit.views = static_cast<int>(views.size());
  SilhouetteResiduals g{&views, &kept, box, kept_total, NAN, 0, 0, {}};  // the outline alone, without the prior
  Eigen::VectorXd rk(kept_total);
  g(pass.x, rk);
  fit.rms_px = std::sqrt(rk.squaredNorm() / kept_total);
  return fit;
}

std::vector<cv::Point2d> BlobOutline(const cv::Mat& mask) {
  SEEKSIM_THROW_UNLESS(!mask.empty() && mask.type() == CV_8UC1, "BlobOutline: the mask is empty or not 8-bit");
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  std::vector<cv::Point2d> outline;
  for (const cv::Point& p : *largest) outline.emplace_back(p.x, p.y);
  return outline;
}

}  // namespace seeksim::detector::fusion

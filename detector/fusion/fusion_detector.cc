#include "detector/fusion/fusion_detector.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"
#include "sim/frame_io.h"
#include "sim/ground_truth.h"

namespace seeksim::detector::fusion {
namespace fs = std::filesystem;

void FusionOptions::Validate() const {
  colour.Validate("thresholds.colour");
  shape.Validate("thresholds.shape");
  texture.Validate("thresholds.texture");
  SEEKSIM_THROW_UNLESS(std::isfinite(floor_z), "floor_z = " << floor_z << " must be finite");
  SEEKSIM_THROW_UNLESS(min_blob_fraction > 0 && min_blob_fraction < 1,
                       "min_blob_fraction = " << min_blob_fraction << " must be in (0, 1)");
}

std::array<Eigen::Vector3d, 8> BoxCorners(const Eigen::Vector3d& centre, double yaw, const BoxDimensions& box) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = centre;
  return sim::BoxCorners(X, Eigen::Vector3d::Zero(), Eigen::Vector3d(box.length / 2, box.width / 2, box.height / 2));
}

std::vector<cv::Mat> GreyTemplates(const std::vector<cv::Mat>& rgb) {
  std::vector<cv::Mat> grey;
  for (const cv::Mat& t : rgb) {
    cv::Mat g;
    cv::cvtColor(t, g, cv::COLOR_RGB2GRAY);
    grey.push_back(g);
  }
  return grey;
}

namespace {
nlohmann::json ThresholdsJson(const LevelThresholds& t) {
  return {{"unlikely", t.unlikely}, {"likely", t.likely}, {"found", t.found}};
}
LevelThresholds ThresholdsFrom(const nlohmann::json& j, const std::string& field, const std::string& source) {
  SEEKSIM_THROW_UNLESS(j.contains(field), source << ": field 'thresholds." << field << "' is missing");
  LevelThresholds t;
  for (const auto& [name, value] : {std::pair<const char*, double*>{"unlikely", &t.unlikely}, {"likely", &t.likely}, {"found", &t.found}}) {
    SEEKSIM_THROW_UNLESS(j[field].contains(name) && j[field][name].is_number(),
                         source << ": field 'thresholds." << field << "." << name << "' is missing or not a number");
    *value = j[field][name].get<double>();
  }
  return t;
}
}  // namespace

void FusionModel::Save(const std::string& directory) const {
  fs::create_directories(directory);
  nlohmann::json j;
  j["schema_version"] = 1;
  j["seed"] = seed;
  j["box"] = {{"length", box.length}, {"width", box.width}, {"height", box.height}};
  j["colour"] = colour.ToJson();
  j["background"] = background.ToJson();
  j["template_distance_m"] = template_distance;
  j["focal_px"] = focal_px;
  j["cpt"] = cpt.ToJson();
  j["thresholds"] = {{"colour", ThresholdsJson(options.colour)},
                     {"shape", ThresholdsJson(options.shape)},
                     {"texture", ThresholdsJson(options.texture)}};
  j["floor_z"] = options.floor_z;
  j["templates"] = nlohmann::json::array();
  for (size_t i = 0; i < templates_rgb.size(); ++i) {
    const std::string name = "template_" + std::to_string(i) + ".png";
    cv::Mat bgr;
    cv::cvtColor(templates_rgb[i], bgr, cv::COLOR_RGB2BGR);
    sim::WriteImageAtomically(bgr, (fs::path(directory) / name).string());
    j["templates"].push_back(name);
  }
  sim::WriteTextAtomically(j.dump(2) + "\n", (fs::path(directory) / "model.json").string());
}

FusionModel FusionModel::Load(const std::string& directory) {
  const std::string path = (fs::path(directory) / "model.json").string();
  std::ifstream in(path);
  SEEKSIM_THROW_UNLESS(in.good(), "cannot read detector model '" << path << "' (run seeksim train-cpt first)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    SEEKSIM_THROW("detector model '" << path << "' is not valid JSON: " << e.what());
  }
  auto number = [&](const char* field) {
    SEEKSIM_THROW_UNLESS(j.contains(field) && j[field].is_number(), path << ": field '" << field << "' is missing or not a number");
    return j[field].get<double>();
  };
  FusionModel m;
  m.seed = static_cast<std::uint64_t>(number("seed"));
  SEEKSIM_THROW_UNLESS(j.contains("box") && j["box"].contains("length"), path << ": field 'box' is missing");
  m.box = {j["box"]["length"].get<double>(), j["box"]["width"].get<double>(), j["box"]["height"].get<double>()};
  SEEKSIM_THROW_UNLESS(j.contains("colour"), path << ": field 'colour' is missing");
  m.colour = HsvBounds::FromJson(j["colour"], path);
  SEEKSIM_THROW_UNLESS(j.contains("background"), path << ": field 'background' is missing");
  m.background = BackgroundModel::FromJson(j["background"], path);
  m.template_distance = number("template_distance_m");
  m.focal_px = number("focal_px");
  SEEKSIM_THROW_UNLESS(j.contains("cpt"), path << ": field 'cpt' is missing");
  m.cpt = BayesNet::FromJson(j["cpt"], path);
  SEEKSIM_THROW_UNLESS(j.contains("thresholds"), path << ": field 'thresholds' is missing");
  m.options.colour = ThresholdsFrom(j["thresholds"], "colour", path);
  m.options.shape = ThresholdsFrom(j["thresholds"], "shape", path);
  m.options.texture = ThresholdsFrom(j["thresholds"], "texture", path);
  m.options.floor_z = number("floor_z");
  m.options.Validate();
  SEEKSIM_THROW_UNLESS(j.contains("templates") && j["templates"].is_array() && !j["templates"].empty(),
                       path << ": field 'templates' is missing or empty");
  for (const nlohmann::json& name : j["templates"]) {
    const std::string file = (fs::path(directory) / name.get<std::string>()).string();
    cv::Mat bgr = cv::imread(file, cv::IMREAD_COLOR);
    SEEKSIM_THROW_UNLESS(!bgr.empty(), "cannot read template image '" << file << "'");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    m.templates_rgb.push_back(rgb);
  }
  return m;
}

FusionDetector::FusionDetector(FusionModel model)
    : model_(std::move(model)),
      shape_(GreyTemplates(model_.templates_rgb)),
      texture_(model_.templates_rgb, model_.template_distance) {
  model_.options.Validate();
}

FusionDetector::Prepared FusionDetector::Prepare(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC) const {
  SEEKSIM_THROW_UNLESS(!frame.rgb.empty() && frame.rgb.type() == CV_8UC3, "FusionDetector: empty image from camera '"
                                                                              << frame.camera << "'");
  SEEKSIM_THROW_UNLESS(X_BC.matrix().allFinite(), "FusionDetector: camera pose has non-finite entries");
  Prepared p;
  p.frame = &frame;
  p.X_BC = X_BC;
  // Distance from the camera to the box top, along the optical axis, for a box on the floor.
  const double axis_down = -X_BC.linear().col(2).z();
  const double height = X_BC.translation().z() - model_.options.floor_z - model_.box.height;
  p.distance = std::max(0.05, height / std::max(axis_down, 0.2));
  const double f = frame.intrinsics.fx;
  p.expected_area = (f * model_.box.length / p.distance) * (f * model_.box.width / p.distance);
  cv::bitwise_and(ColourMask(frame.rgb, model_.colour), model_.background.Foreground(frame.rgb), p.object_mask);
  cv::Mat grey;
  cv::cvtColor(frame.rgb, grey, cv::COLOR_RGB2GRAY);
  p.shape = shape_.Prepare(grey, p.expected_area);
  p.texture = texture_.Prepare(frame.rgb, p.distance);
  return p;
}

SensorScores FusionDetector::Score(const Prepared& p, const ImageRegion& region) const {
  SensorScores s;
  if (region.empty()) return s;
  cv::Mat inside;
  cv::bitwise_and(p.object_mask(region.bounds), region.MaskInBounds(), inside);
  // Colour: the fraction of the box's expected area that matches (seed 001).
  s.colour = std::min(1.0, cv::countNonZero(inside) / p.expected_area);
  s.shape = shape_.Score(p.shape, region);
  s.texture = texture_.Score(p.texture, region);
  return s;
}

Observation FusionDetector::Discretize(const SensorScores& s) const {
  Observation o;
  o.levels[0] = fusion::Discretize(s.colour, model_.options.colour);
  o.levels[1] = fusion::Discretize(s.shape, model_.options.shape);
  o.levels[2] = fusion::Discretize(s.texture, model_.options.texture);
  return o;
}

double FusionDetector::Posterior(const SensorScores& s, double prior) const {
  return model_.cpt.Posterior(Discretize(s), prior);
}

std::optional<BoxEstimate> FusionDetector::Localize(const Prepared& p, const ImageRegion& region) const {
  if (region.empty()) return std::nullopt;
  // The largest object blob whose centre is in the region.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(p.object_mask, labels, stats, centroids, 8, CV_32S);
  int best = -1, best_area = 0;
  for (int i = 1; i < n; ++i) {
    const cv::Point2f c(static_cast<float>(centroids.at<double>(i, 0)), static_cast<float>(centroids.at<double>(i, 1)));
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (region.Contains(c) && area > best_area) best = i, best_area = area;
  }
  if (best < 0 || best_area < model_.options.min_blob_fraction * p.expected_area) return std::nullopt;

  const sim::SensorFrame& frame = *p.frame;
  const sim::CameraIntrinsics& K = frame.intrinsics;
  std::vector<cv::Point> pixels;
  std::vector<Eigen::Vector3d> points_B;
  for (int r = 0; r < labels.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    for (int c = 0; c < labels.cols; ++c) {
      if (l[c] != best) continue;
      pixels.emplace_back(c, r);
      const float z = frame.depth.empty() ? NAN : frame.depth.at<float>(r, c);
      if (std::isfinite(z)) points_B.push_back(p.X_BC * K.Backproject(c, r, z));
    }
  }
  BoxEstimate e;
  e.pixels = best_area;
  // Algorithm 3: distance = width * F / pixels, with the long side of the blob.
  const cv::RotatedRect image_rect = cv::minAreaRect(pixels);
  const double long_px = std::max(image_rect.size.width, image_rect.size.height);
  const double focal = model_.focal_px > 0 ? model_.focal_px : K.fx;
  e.triangle_distance = model_.box.length * focal / std::max(long_px, 1.0);

  std::vector<cv::Point2f> top_xy;
  double top_z = -INFINITY;
  if (points_B.size() * 2 > pixels.size()) {
    // Depth: the box top is the highest surface of the blob; fit its footprint in the base XY plane.
    std::vector<double> z;
    for (const auto& q : points_B) z.push_back(q.z());
    std::nth_element(z.begin(), z.begin() + z.size() * 9 / 10, z.end());
    top_z = z[z.size() * 9 / 10];
    for (const auto& q : points_B) {
      if (q.z() > top_z - 0.01) top_xy.emplace_back(static_cast<float>(q.x() * 1000), static_cast<float>(q.y() * 1000));
    }
  }
  if (top_xy.size() >= 10) {
    const cv::RotatedRect rect = cv::minAreaRect(top_xy);
    e.centre_B = Eigen::Vector3d(rect.center.x / 1000.0, rect.center.y / 1000.0, top_z - model_.box.height / 2);
    e.yaw = rect.angle * M_PI / 180 + (rect.size.width >= rect.size.height ? 0.0 : M_PI / 2);
    e.from_depth = true;
  } else {
    // No depth: back-project the blob centre at the triangle-similarity distance.
    const Eigen::Vector3d ray = K.Backproject(image_rect.center.x, image_rect.center.y, 1.0);
    e.centre_B = p.X_BC * (ray * (e.triangle_distance + model_.box.height / 2));
    const double angle = image_rect.angle * M_PI / 180 + (image_rect.size.width >= image_rect.size.height ? 0.0 : M_PI / 2);
    const Eigen::Vector3d axis_B = p.X_BC.linear() * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0);
    e.yaw = std::atan2(axis_B.y(), axis_B.x());
  }
  e.corners_B = BoxCorners(e.centre_B, e.yaw, model_.box);
  return e;
}

}  // namespace seeksim::detector::fusion

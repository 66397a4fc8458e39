#include "detector/fusion/fusion_model.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"
#include "sim/image_file.h"
#include "sim/files.h"
#include "sim/json_fields.h"

namespace seeksim::detector::fusion {
namespace fs = std::filesystem;

void FusionOptions::Validate() const {
  colour.Validate("thresholds.colour");
  shape.Validate("thresholds.shape");
  texture.Validate("thresholds.texture");
  SEEKSIM_THROW_UNLESS(std::isfinite(partial_below) && partial_below >= 0 && partial_below <= 1,
                       "thresholds.view.partial_below = " << partial_below << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(std::isfinite(floor_z), "floor_z = " << floor_z << " must be finite");
  SEEKSIM_THROW_UNLESS(min_blob_fraction > 0 && min_blob_fraction < 1,
                       "min_blob_fraction = " << min_blob_fraction << " must be in (0, 1)");
  SEEKSIM_THROW_UNLESS(std::isfinite(floor_sigma_m) && floor_sigma_m >= 0,
                       "floor_sigma_m = " << floor_sigma_m << " must be >= 0");
}

namespace {
nlohmann::json ThresholdsJson(const LevelThresholds& t) {
  return {{"unlikely", t.unlikely}, {"likely", t.likely}, {"found", t.found}};
}
LevelThresholds ThresholdsFrom(const nlohmann::json& thresholds, const std::string& sensor, const std::string& source) {
  const std::string where = source + ": thresholds." + sensor;
  const nlohmann::json& j = json::Object(thresholds, sensor, source + ": thresholds");
  json::CheckKeys(j, {"unlikely", "likely", "found"}, where);
  LevelThresholds t{json::NumberIn(j, "unlikely", 0, 1, where), json::NumberIn(j, "likely", 0, 1, where),
                    json::NumberIn(j, "found", 0, 1, where)};
  SEEKSIM_THROW_UNLESS(t.unlikely <= t.likely && t.likely <= t.found,
                       where << " = {unlikely " << t.unlikely << ", likely " << t.likely << ", found " << t.found
                             << "} must be ordered unlikely <= likely <= found");
  return t;
}
}  // namespace

void FusionModel::Save(const std::string& directory) const {
  fs::create_directories(directory);
  nlohmann::json j;
  // 2: the templates are rectified top faces; 3: the background in the HSV cone; 4: partial-view CPTs
  j["schema_version"] = 4;
  j["seed"] = seed;
  j["box"] = {{"length", box.length}, {"width", box.width}, {"height", box.height}};
  j["detector"] = ProfileName(profile);
  j["colour"] = colour.ToJson();
  j["background"] = profile == DetectorProfile::kPaper ? paper_background.value().ToJson() : background.ToJson();
  j["template_distance_m"] = template_distance;
  j["focal_px"] = focal_px;
  j["cpt"] = cpt.ToJson();
  j["thresholds"] = {{"colour", ThresholdsJson(options.colour)},
                     {"shape", ThresholdsJson(options.shape)},
                     {"texture", ThresholdsJson(options.texture)},
                     {"view", {{"partial_below", options.partial_below}}}};
  j["floor_z"] = options.floor_z;
  j["sensor_order"] = sensor_order.ToJson();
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
  SEEKSIM_THROW_UNLESS(fs::exists(path), "no detector model '" << path << "' (run seeksim train-cpt first)");
  return Parse(sim::ReadTextFile(path, "detector model"), directory, path);
}

FusionModel FusionModel::Parse(const std::string& text, const std::string& directory, const std::string& path) {
  const nlohmann::json j = json::Parse(text, path);
  json::CheckKeys(j, {"schema_version", "detector", "seed", "box", "colour", "background", "template_distance_m", "focal_px", "cpt",
                      "thresholds", "floor_z", "templates", "sensor_order"}, path);
  const std::int64_t schema = json::IntegerIn(j, "schema_version", 0, 1000, path);
  SEEKSIM_THROW_UNLESS(schema == 4, path << ": field 'schema_version' = " << schema
                                         << " is not 4 (a model of another seeksim version: train it again)");
  FusionModel m;
  m.seed = json::Seed(j, "seed", path);
  const nlohmann::json& box = json::Object(j, "box", path);
  json::CheckKeys(box, {"length", "width", "height"}, path + ": box");
  m.box = {json::NumberAbove(box, "length", 0, 10, path + ": box"), json::NumberAbove(box, "width", 0, 10, path + ": box"),
           json::NumberAbove(box, "height", 0, 10, path + ": box")};
  m.colour = HsvBounds::FromJson(json::Object(j, "colour", path), path);
  // A model saved before the profiles existed is seeksim's.
  if (j.contains("detector")) {
    SEEKSIM_THROW_UNLESS(j["detector"].is_string(), path << ": field 'detector' = " << json::Shown(j["detector"]) << " must be \"seeksim\" or \"paper\"");
    m.profile = ProfileFromName(j["detector"].get<std::string>(), path + ": field 'detector'");
  }
  if (m.profile == DetectorProfile::kPaper) m.paper_background = PaperBackground::FromJson(json::Object(j, "background", path), path);
  else m.background = BackgroundModel::FromJson(json::Object(j, "background", path), path);
  m.template_distance = json::NumberAbove(j, "template_distance_m", 0, 100, path);
  m.focal_px = json::NumberAbove(j, "focal_px", 0, 1e6, path);
  m.cpt = BayesNet::FromJson(json::Object(j, "cpt", path), path);
  const nlohmann::json& thresholds = json::Object(j, "thresholds", path);
  json::CheckKeys(thresholds, {"colour", "shape", "texture", "view"}, path + ": thresholds");
  m.options.colour = ThresholdsFrom(thresholds, "colour", path);
  m.options.shape = ThresholdsFrom(thresholds, "shape", path);
  m.options.texture = ThresholdsFrom(thresholds, "texture", path);
  const nlohmann::json& view = json::Object(thresholds, "view", path + ": thresholds");
  json::CheckKeys(view, {"partial_below"}, path + ": thresholds.view");
  m.options.partial_below = json::NumberIn(view, "partial_below", 0, 1, path + ": thresholds.view");
  m.options.floor_z = json::NumberIn(j, "floor_z", -100, 100, path);
  m.options.Validate();
  if (j.contains("sensor_order")) m.sensor_order = SensorOrder::FromJson(j["sensor_order"], path);
  const nlohmann::json& templates = json::Array(j, "templates", -1, path);
  SEEKSIM_THROW_UNLESS(!templates.empty(), path << ": field 'templates' is empty");
  for (size_t i = 0; i < templates.size(); ++i) {
    const std::string what = path + ": field 'templates[" + std::to_string(i) + "]'";
    SEEKSIM_THROW_UNLESS(templates[i].is_string() && fs::path(templates[i].get<std::string>()).filename() == templates[i].get<std::string>(),
                         what << " = " << json::Shown(templates[i]) << " must be an image file name in the model directory");
    const std::string file = (fs::path(directory) / templates[i].get<std::string>()).string();
    cv::Mat bgr = sim::ReadImageFile(file, cv::IMREAD_COLOR, "template image");
    SEEKSIM_THROW_UNLESS(!bgr.empty() && bgr.cols >= 8 && bgr.rows >= 8, what << ": cannot read '" << file << "' as an image");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    m.templates_rgb.push_back(rgb);
  }
  return m;
}

}  // namespace seeksim::detector::fusion

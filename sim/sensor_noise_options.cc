// SensorNoiseOptions: the presets (none, xtion, st_mc33), preset files (read and written as YAML), and
// the fields' checks. The model that applies them is sensor_noise.cc.

#include <cmath>
#include <sstream>

#include "sim/check.h"
#include "sim/sensor_noise.h"
#include "sim/yaml_fields.h"

namespace seeksim::sim {

SensorNoiseOptions SensorNoiseOptions::Xtion() {
  SensorNoiseOptions o;
  o.min_range = 0.8;
  o.max_range = 3.5;
  o.depth_sigma_const = 0.0;
  o.depth_sigma_quadratic = 0.0015;
  o.baseline = 0.075;
  o.subpixel = 8.0;
  o.edge_jump = 0.03;
  o.edge_dropout = 0.6;
  o.grazing_start_deg = 70.0;
  o.grazing_end_deg = 85.0;
  o.random_dropout = 0.002;
  o.color_sigma = 2.0;
  return o;
}

SensorNoiseOptions SensorNoiseOptions::StMc33() {
  SensorNoiseOptions o;
  ColourCameraOptions& c = o.colour;
  // Fitted by `seeksim fit-noise --colour` (docs/measured.md) on two colour frames of a Kinect-class
  // camera's 640x480 Bayer colour sensor (../shared/real/pcl_kinect_grabber, frames 142255.814212 and
  // 142256.068683), the nearest webcam-class sensor among the real frames: the noise level function
  // of the finest scale, and the PSF.
  c.read_noise_r = 0.48, c.read_noise_g = 0.46, c.read_noise_b = 0.50;
  c.blur_sigma_px = 0.70;
  // Assumed (no ST-MC33 calibration or capture is published): an M12 board lens of about 50 degrees
  // with a webcam's barrel distortion and corner fall-off, a webcam's auto white balance and
  // auto-exposure, MJPEG as USB webcams deliver 640x480, and 1/50 s exposures.
  c.k1 = -0.12, c.k2 = 0.02;
  c.vignetting = 0.25;
  c.auto_white_balance = true;
  c.white_balance_sigma = 0.03;
  c.auto_exposure = true;
  c.exposure_target = 110;
  c.exposure_lag_s = 0.3;
  c.jpeg_quality = 85;
  c.exposure_time_s = 0.02;
  return o;
}

const std::vector<NoisePreset>& NoisePresets() {
  static const std::vector<NoisePreset> presets = {
      {"none", "a perfect sensor: the frame as rendered", SensorNoiseOptions::Perfect()},
      {"xtion", "ASUS Xtion PRO-like structured light (seed 000's camera): 0.8-3.5 m, dropout, sigma(z), quantization",
       SensorNoiseOptions::Xtion()},
      {"st_mc33", "webcam-class colour board camera (seed 001's ST-MC33): noise and PSF fitted to real frames; lens, vignetting, "
                  "white balance, auto-exposure, MJPEG and motion blur assumed",
       SensorNoiseOptions::StMc33()},
  };
  return presets;
}

const std::vector<std::string>& SensorNoiseOptions::PresetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const NoisePreset& p : NoisePresets()) n.push_back(p.name);
    return n;
  }();
  return names;
}

std::string SensorNoiseOptions::PresetChoices() {
  std::string list;
  for (const std::string& n : PresetNames()) list += n + ", ";
  if (list.size() >= 2) list.resize(list.size() - 2);
  return list + " or a preset .yaml file";
}

namespace {

// The fields of a preset file, by name.
std::vector<std::pair<const char*, double SensorNoiseOptions::*>> NoiseFields() {
  return {{"min_range", &SensorNoiseOptions::min_range},
          {"max_range", &SensorNoiseOptions::max_range},
          {"depth_sigma_const", &SensorNoiseOptions::depth_sigma_const},
          {"depth_sigma_quadratic", &SensorNoiseOptions::depth_sigma_quadratic},
          {"baseline", &SensorNoiseOptions::baseline},
          {"subpixel", &SensorNoiseOptions::subpixel},
          {"lateral_length_px", &SensorNoiseOptions::lateral_length_px},
          {"edge_jump", &SensorNoiseOptions::edge_jump},
          {"edge_dropout", &SensorNoiseOptions::edge_dropout},
          {"grazing_start_deg", &SensorNoiseOptions::grazing_start_deg},
          {"grazing_end_deg", &SensorNoiseOptions::grazing_end_deg},
          {"random_dropout", &SensorNoiseOptions::random_dropout},
          {"color_sigma", &SensorNoiseOptions::color_sigma}};
}

}  // namespace

SensorNoiseOptions SensorNoiseOptions::Load(const std::string& path, const SensorNoiseOptions& base) {
  const YAML::Node root = yaml::LoadFile(path);
  SEEKSIM_THROW_UNLESS(root.IsMap(), path << ": a sensor preset must be a map of field to value");
  SensorNoiseOptions o = base;
  const options::Schema<ColourCameraOptions>& colour = ColourCameraSchema();
  for (const auto& kv : root) {
    SEEKSIM_THROW_UNLESS(kv.first.IsScalar(), path << ": a field name must be a plain name");
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (const auto& [name, field] : NoiseFields()) {
      if (key != name) continue;
      o.*field = yaml::Number(root, key, path);
      known = true;
    }
    if (const options::Field<ColourCameraOptions>* f = colour.Find(key)) {
      f->set(o.colour, options::ReadValue(f->info, kv.second, path + ": field '" + key + "'"));
      known = true;
    }
    if (!known) {
      std::string names;
      for (const auto& [name, field] : NoiseFields()) names += std::string(names.empty() ? "" : ", ") + name;
      for (const options::FieldInfo& info : colour.Infos()) names += ", " + info.name;
      SEEKSIM_THROW(path << ": unknown field '" << key << "' (known: " << names << ")");
    }
  }
  try {
    o.Validate();
  } catch (const Error& e) {
    SEEKSIM_THROW(path << ": " << e.what());
  }
  return o;
}

std::string SensorNoiseOptions::ToYaml(const std::string& comment) const {
  std::ostringstream os;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) os << "# " << line << "\n";
  os.precision(17);  // loads back to the same doubles
  for (const auto& [name, field] : NoiseFields()) os << name << ": " << this->*field << "\n";
  for (const options::Field<ColourCameraOptions>& f : ColourCameraSchema().fields()) {
    os << f.info.name << ": " << options::ShowValue(f.info, f.get(colour)) << "\n";
  }
  return os.str();
}

bool SensorNoiseOptions::IsPresetFile(const std::string& name) {
  auto ends = [&](const std::string& tail) {
    return name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  return ends(".yaml") || ends(".yml");
}

bool SensorNoiseOptions::IsPresetName(const std::string& name) {
  const std::vector<std::string>& names = PresetNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

SensorNoiseOptions SensorNoiseOptions::FromName(const std::string& name) {
  if (IsPresetFile(name)) return Load(name);
  for (const NoisePreset& p : NoisePresets()) {
    if (p.name == name) return p.options;
  }
  SEEKSIM_THROW("noise model '" << name << "' is not known (use " << PresetChoices() << ")");
}

bool SensorNoiseOptions::enabled() const {
  return min_range > 0 || max_range > 0 || depth_sigma_const > 0 || depth_sigma_quadratic > 0 ||
         baseline > 0 || lateral_length_px > 0 || (edge_jump > 0 && edge_dropout > 0) || grazing_start_deg < 90 ||
         random_dropout > 0 || color_sigma > 0 || colour.enabled();
}

void SensorNoiseOptions::Validate() const {
  auto finite_nonneg = [](double x) { return std::isfinite(x) && x >= 0; };
  auto probability = [](double p) { return std::isfinite(p) && p >= 0 && p <= 1; };
  SEEKSIM_THROW_UNLESS(finite_nonneg(min_range), "noise.min_range = " << min_range << " must be >= 0");
  SEEKSIM_THROW_UNLESS(finite_nonneg(max_range) && (max_range == 0 || max_range > min_range),
                       "noise.max_range = " << max_range << " must be 0 (off) or > min_range " << min_range);
  SEEKSIM_THROW_UNLESS(finite_nonneg(depth_sigma_const),
                       "noise.depth_sigma_const = " << depth_sigma_const << " must be >= 0");
  SEEKSIM_THROW_UNLESS(finite_nonneg(depth_sigma_quadratic),
                       "noise.depth_sigma_quadratic = " << depth_sigma_quadratic << " must be >= 0");
  SEEKSIM_THROW_UNLESS(finite_nonneg(baseline), "noise.baseline = " << baseline << " must be >= 0");
  SEEKSIM_THROW_UNLESS(std::isfinite(subpixel) && subpixel >= 1,
                       "noise.subpixel = " << subpixel << " must be >= 1");
  SEEKSIM_THROW_UNLESS(finite_nonneg(lateral_length_px) && lateral_length_px <= 50,
                       "noise.lateral_length_px = " << lateral_length_px << " must be in [0, 50]");
  SEEKSIM_THROW_UNLESS(finite_nonneg(edge_jump), "noise.edge_jump = " << edge_jump << " must be >= 0");
  SEEKSIM_THROW_UNLESS(probability(edge_dropout),
                       "noise.edge_dropout = " << edge_dropout << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(std::isfinite(grazing_start_deg) && grazing_start_deg >= 0 &&
                           grazing_start_deg <= grazing_end_deg && grazing_end_deg <= 90,
                       "noise.grazing_start_deg = " << grazing_start_deg << ", grazing_end_deg = "
                                                    << grazing_end_deg
                                                    << " must satisfy 0 <= start <= end <= 90");
  SEEKSIM_THROW_UNLESS(probability(random_dropout),
                       "noise.random_dropout = " << random_dropout << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(finite_nonneg(color_sigma), "noise.color_sigma = " << color_sigma << " must be >= 0");
  colour.Validate("noise");
}

}  // namespace seeksim::sim

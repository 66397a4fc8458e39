#include "sim/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <limits>

#include <opencv2/core.hpp>
#include <tbb/parallel_for.h>

#include "sim/check.h"
#include "sim/yaml_fields.h"

namespace seeksim::sim {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// True where a 4-neighbour is farther than (1 + jump) times this pixel's
// depth or invalid: the shadowed side of an occluding edge.
bool AtEdge(const cv::Mat& depth, int u, int v, double jump) {
  const float z = depth.at<float>(v, u);
  const int du[] = {1, -1, 0, 0}, dv[] = {0, 0, 1, -1};
  for (int i = 0; i < 4; ++i) {
    const int uu = u + du[i], vv = v + dv[i];
    if (uu < 0 || vv < 0 || uu >= depth.cols || vv >= depth.rows) continue;
    const float zn = depth.at<float>(vv, uu);
    if (!std::isfinite(zn) || std::abs(zn - z) > jump * z) return true;
  }
  return false;
}

// Cosine of the angle between the surface normal (from neighbouring back-projected points) and the
// viewing ray; NaN where the neighbourhood is incomplete.
double IncidenceCosine(const cv::Mat& depth, const CameraIntrinsics& k, int u, int v) {
  if (u + 1 >= depth.cols || v + 1 >= depth.rows) return NAN;
  const float z = depth.at<float>(v, u), zu = depth.at<float>(v, u + 1),
              zv = depth.at<float>(v + 1, u);
  if (!std::isfinite(zu) || !std::isfinite(zv)) return NAN;
  const Eigen::Vector3d p = k.Backproject(u, v, z);
  const Eigen::Vector3d n = (k.Backproject(u + 1, v, zu) - p).cross(k.Backproject(u, v + 1, zv) - p);
  const double norm = n.norm() * p.norm();
  if (norm <= 0) return NAN;
  return std::min(1.0, std::abs(n.dot(p)) / norm);
}

}  // namespace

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

std::vector<double> LateralKernel(double length_px) {
  if (!(length_px > 0)) return {1.0};
  const int half = static_cast<int>(std::ceil(6 * length_px));
  std::vector<double> h(2 * half + 1);
  double sum = 0;
  for (int n = -half; n <= half; ++n) sum += h[n + half] = std::exp(-std::abs(n) / length_px);
  for (double& x : h) x /= sum;
  return h;
}

double LateralCorrelation(const std::vector<double>& h, int d) {
  double c = 0, c0 = 0;
  for (size_t n = 0; n < h.size(); ++n) {
    c0 += h[n] * h[n];
    if (n + d < h.size()) c += h[n] * h[n + d];
  }
  return c / c0;
}

namespace {

// One pass of the lateral smoothing along rows (or, transposed, columns): within each run of valid
// pixels without an edge (clean depth jumping by more than `jump` relative), the two-sided
// exponential average sum_m a^|n-m| z_m / sum_m a^|n-m|, by a forward and a backward recursion.
void SmoothRuns(cv::Mat& depth, const cv::Mat& clean, double length_px, double jump) {
  const double a = std::exp(-1.0 / length_px);
  tbb::parallel_for(0, depth.rows, [&](int v) {
    std::vector<double> fz, fw, bz, bw;
    double* z = depth.ptr<double>(v);
    const float* c = clean.ptr<float>(v);
    for (int start = 0; start < depth.cols;) {
      if (!std::isfinite(z[start])) {
        ++start;
        continue;
      }
      int end = start + 1;
      while (end < depth.cols && std::isfinite(z[end]) &&
             !(jump > 0 && std::abs(c[end] - c[end - 1]) > jump * std::min(c[end], c[end - 1]))) {
        ++end;
      }
      const int n = end - start;
      fz.assign(n, 0), fw.assign(n, 0), bz.assign(n, 0), bw.assign(n, 0);
      for (int i = 0; i < n; ++i) {
        fz[i] = z[start + i] + (i ? a * fz[i - 1] : 0);
        fw[i] = 1 + (i ? a * fw[i - 1] : 0);
      }
      for (int i = n - 1; i >= 0; --i) {
        bz[i] = z[start + i] + (i + 1 < n ? a * bz[i + 1] : 0);
        bw[i] = 1 + (i + 1 < n ? a * bw[i + 1] : 0);
      }
      for (int i = 0; i < n; ++i) z[start + i] = (fz[i] + bz[i] - z[start + i]) / (fw[i] + bw[i] - 1);
      start = end;
    }
  });
}

}  // namespace

namespace {

void Apply(const SensorNoiseOptions& o, std::mt19937_64& rng, SensorFrame& frame, ColourCameraState* state,
           const std::vector<cv::Mat*>& labels) {
  o.Validate();
  // A colour-only camera's frame has no depth: it gets the colour noise alone.
  SEEKSIM_THROW_UNLESS(!frame.depth.empty() || !frame.rgb.empty(), "frame of camera '" << frame.camera << "' has no image");
  SEEKSIM_THROW_UNLESS(frame.depth.empty() || frame.depth.type() == CV_32FC1,
                       "frame of camera '" << frame.camera << "' has a depth image that is not float metres");
  const bool has_depth = !frame.depth.empty();
  const int w = has_depth ? frame.depth.cols : frame.rgb.cols, h = has_depth ? frame.depth.rows : frame.rgb.rows;
  // The frame's one draw from the caller's generator keys a stream per row and pass (cv::RNG's
  // multiply-with-carry generator, its ziggurat normals): rows run in parallel, and the frame is
  // the same whatever the thread count.
  const std::uint64_t key = rng();
  const CameraIntrinsics& k = frame.intrinsics;
  const double start = o.grazing_start_deg * M_PI / 180, end = o.grazing_end_deg * M_PI / 180;
  const double cos_start = std::cos(start);
  // The smoothing averages the noise down by sum h^2 per axis; drawing it that much larger keeps
  // each pixel's sigma at sigma(z) (away from a surface's edges).
  const std::vector<double> kernel = LateralKernel(o.lateral_length_px);
  double gain = 0;
  for (double x : kernel) gain += x * x;
  const double noise_scale = 1.0 / gain;

  auto quantize = [&](double noisy) {
    if (o.baseline > 0 && noisy > 0) {
      const double step = 1.0 / o.subpixel;
      const double disparity = std::max(step, std::round(k.fx * o.baseline / noisy / step) * step);
      noisy = k.fx * o.baseline / disparity;
    }
    return noisy > 0 ? static_cast<float>(noisy) : kNan;
  };

  // Dropout decisions read the noiseless depth, so they are made on a copy. With the lateral
  // smoothing the noisy depth is kept (in double) until it is smoothed, then quantized.
  const bool smooth = has_depth && o.lateral_length_px > 0;
  const bool depth_noise = has_depth && (o.min_range > 0 || o.max_range > 0 || o.depth_sigma_const > 0 ||
                                         o.depth_sigma_quadratic > 0 || o.baseline > 0 || smooth ||
                                         (o.edge_jump > 0 && o.edge_dropout > 0) || start < M_PI / 2 || o.random_dropout > 0);
  const cv::Mat clean = depth_noise ? frame.depth.clone() : cv::Mat();
  cv::Mat noisy_depth(smooth ? frame.depth.size() : cv::Size(), CV_64FC1, cv::Scalar(NAN));
  tbb::parallel_for(0, depth_noise ? h : 0, [&](int v) {
    cv::RNG r(NoiseStreamSeed(key, 0, v));
    cv::Mat gaussian(1, w, CV_32FC1);
    r.fill(gaussian, cv::RNG::NORMAL, 0.0, 1.0);
    const float* g = gaussian.ptr<float>();
    float* z = frame.depth.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const float z0 = clean.at<float>(v, u);
      if (!std::isfinite(z0)) continue;
      bool drop = (o.min_range > 0 && z0 < o.min_range) || (o.max_range > 0 && z0 > o.max_range);
      if (!drop && o.edge_jump > 0 && o.edge_dropout > 0 && AtEdge(clean, u, v, o.edge_jump)) {
        drop = r.uniform(0.0, 1.0) < o.edge_dropout;
      }
      if (!drop && start < M_PI / 2) {
        const double cosine = IncidenceCosine(clean, k, u, v);
        if (std::isfinite(cosine) && cosine < cos_start) {
          const double angle = std::acos(cosine);
          drop = angle >= end || r.uniform(0.0, 1.0) < (angle - start) / (end - start);
        }
      }
      if (!drop && o.random_dropout > 0) drop = r.uniform(0.0, 1.0) < o.random_dropout;
      if (drop) {
        z[u] = kNan;
        continue;
      }
      const double noisy = z0 + noise_scale * o.DepthSigma(z0) * g[u];
      if (smooth) {
        noisy_depth.at<double>(v, u) = noisy;
      } else {
        z[u] = quantize(noisy);
      }
    }
  });
  if (smooth) {
    SmoothRuns(noisy_depth, clean, o.lateral_length_px, o.edge_jump);
    cv::Mat noisy_t = noisy_depth.t(), clean_t = clean.t();
    SmoothRuns(noisy_t, clean_t, o.lateral_length_px, o.edge_jump);
    noisy_depth = noisy_t.t();
    for (int v = 0; v < h; ++v) {
      float* z = frame.depth.ptr<float>(v);
      for (int u = 0; u < w; ++u) z[u] = std::isfinite(noisy_depth.at<double>(v, u)) ? quantize(noisy_depth.at<double>(v, u)) : kNan;
    }
  }

  if (o.colour.enabled()) ApplyColourCamera(o.colour, key, state, frame, labels);
  if (o.color_sigma > 0 && !frame.rgb.empty()) {  // a depth-only frame has no colour to disturb
    tbb::parallel_for(0, h, [&](int v) {
      cv::RNG r(NoiseStreamSeed(key, 1, v));
      cv::Mat noise(1, 3 * w, CV_32FC1);
      r.fill(noise, cv::RNG::NORMAL, 0.0, o.color_sigma);
      unsigned char* px = frame.rgb.ptr<unsigned char>(v);
      const float* n = noise.ptr<float>();
      for (int i = 0; i < 3 * w; ++i) px[i] = cv::saturate_cast<unsigned char>(px[i] + n[i]);
    });
  }
}

}  // namespace

void ApplySensorNoise(const SensorNoiseOptions& o, std::mt19937_64& rng, SensorFrame& frame, ColourCameraState* state) {
  Apply(o, rng, frame, state, {});
}

void ApplySensorNoise(const SensorNoiseOptions& o, std::mt19937_64& rng, RgbdFrame& frame, ColourCameraState* state) {
  Apply(o, rng, frame, state, {&frame.geom_labels, &frame.body_labels});
}

}  // namespace seeksim::sim

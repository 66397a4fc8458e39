#include "sim/fault_injection.h"

#include <cmath>
#include <opencv2/core.hpp>

#include "sim/check.h"
#include "sim/sensor_noise.h"

namespace seeksim::sim {
namespace {

struct Field {
  const char* name;
  double FaultOptions::*member;
  double lo, hi;
};

const Field kFields[] = {
    {"depth_dropout", &FaultOptions::depth_dropout, 0, 1},
    {"depth_noise_scale", &FaultOptions::depth_noise_scale, 0, 100},
    {"colour_noise", &FaultOptions::colour_noise, 0, 128},
    {"luminosity", &FaultOptions::luminosity, 0.1, 4},
    {"arm_position_mm", &FaultOptions::arm_position_mm, 0, 200},
    {"arm_angle_deg", &FaultOptions::arm_angle_deg, 0, 30},
    {"dropped_frame", &FaultOptions::dropped_frame, 0, 1},
    {"detector_exception", &FaultOptions::detector_exception, 0, 1},
};

const Field& Find(const std::string& name, const std::string& where) {
  for (const Field& f : kFields) {
    if (name == f.name) return f;
  }
  std::string known;
  for (const Field& f : kFields) known += (known.empty() ? "" : ", ") + std::string(f.name);
  SEEKSIM_THROW(where << ": unknown fault '" << name << "' (known: " << known << ")");
}

double Unit(std::mt19937_64& rng) { return std::uniform_real_distribution<double>(0, 1)(rng); }

}  // namespace

const std::vector<std::string>& FaultOptions::Names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Field& f : kFields) n.push_back(f.name);
    return n;
  }();
  return names;
}

void FaultOptions::Set(const std::string& name, double value, const std::string& where) {
  const Field& f = Find(name, where);
  SEEKSIM_THROW_UNLESS(std::isfinite(value) && value >= f.lo && value <= f.hi,
                       where << ": fault '" << name << "' = " << value << " must be in [" << f.lo << ", " << f.hi << "]");
  this->*f.member = value;
}

double FaultOptions::Get(const std::string& name) const { return this->*Find(name, "fault").member; }

void FaultOptions::Validate(const std::string& where) const {
  FaultOptions copy;
  for (const Field& f : kFields) copy.Set(f.name, this->*f.member, where);
}

void ApplyFrameFaults(const FaultOptions& o, std::mt19937_64& rng, SensorFrame& frame) {
  o.Validate();
  if (!o.frame_faults()) return;
  // A colour-only camera's frame has no depth: its depth faults draw nothing.
  SEEKSIM_THROW_UNLESS(!frame.rgb.empty(), "fault injection: the frame is empty");
  const SensorNoiseOptions xtion = SensorNoiseOptions::Xtion();
  std::normal_distribution<double> gauss(0, 1);
  for (int v = 0; v < frame.depth.rows; ++v) {
    float* z = frame.depth.ptr<float>(v);
    for (int u = 0; u < frame.depth.cols; ++u) {
      if (!std::isfinite(z[u])) continue;
      if (o.depth_dropout > 0 && Unit(rng) < o.depth_dropout) {
        z[u] = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      if (o.depth_noise_scale > 0) {
        z[u] = static_cast<float>(std::max(1e-3, z[u] + o.depth_noise_scale * xtion.DepthSigma(z[u]) * gauss(rng)));
      }
    }
  }
  if (o.colour_noise > 0) {
    for (int v = 0; v < frame.rgb.rows; ++v) {
      unsigned char* p = frame.rgb.ptr<unsigned char>(v);
      for (int i = 0; i < 3 * frame.rgb.cols; ++i) {
        p[i] = cv::saturate_cast<unsigned char>(p[i] + o.colour_noise * gauss(rng));
      }
    }
  }
}

bool DrawDroppedFrame(const FaultOptions& o, std::mt19937_64& rng) {
  return o.dropped_frame > 0 && Unit(rng) < o.dropped_frame;
}

void MaybeThrowDetectorFault(const FaultOptions& o, std::mt19937_64& rng) {
  if (o.detector_exception > 0 && Unit(rng) < o.detector_exception) throw InjectedFault("injected detector exception");
}

}  // namespace seeksim::sim

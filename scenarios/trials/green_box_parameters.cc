#include "scenarios/trials/green_box_parameters.h"

#include <cmath>

#include "planner/search_options.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

const char* const kSensors[] = {"colour", "shape", "texture"};
const char* const kLevels[] = {"unlikely", "likely", "found"};

// The channel of hsv_lower_X / hsv_upper_X, or -1.
int HsvChannel(const std::string& name) {
  for (int c = 0; c < 3; ++c) {
    for (const char* side : {"lower", "upper"}) {
      if (name == std::string("hsv_") + side + "_" + "hsv"[c]) return c;
    }
  }
  return -1;
}

}  // namespace

bool IsDetectorParameter(const std::string& name) {
  if (HsvChannel(name) >= 0) return true;
  for (const char* s : kSensors) {
    for (const char* l : kLevels) {
      if (name == std::string(s) + "_" + l) return true;
    }
  }
  return false;
}

std::string CanonicalGreenBoxParameter(const std::string& name) {
  if (IsDetectorParameter(name)) return name;
  const std::string field = planner::SearchOptionsSchema().TuneField(name);
  if (!field.empty()) return field;
  std::string names;
  for (const std::string& n : planner::SearchOptionsSchema().TuneNames()) names += n + ", ";
  SEEKSIM_THROW("--param " << name << ": not a tunable parameter (" << names
                           << "a cut-off SENSOR_LEVEL: colour|shape|texture _ unlikely|likely|found, or a colour bound "
                              "hsv_lower_h ... hsv_upper_v)");
}

void ApplySearchParameter(GreenBoxTrialOptions& o, const std::string& name, double v) {
  if (IsDetectorParameter(name)) return;
  planner::SearchOptionsSchema().Tune(o.search, name, v);
}

void ApplyDetectorParameter(detector::fusion::FusionModel& m, const std::string& name, double v) {
  if (const int c = HsvChannel(name); c >= 0) {
    (name.find("lower") != std::string::npos ? m.colour.lower : m.colour.upper)[c] = v;
    return;
  }
  detector::fusion::FusionOptions& f = m.options;
  const std::string sensor = name.substr(0, name.find('_')), level = name.substr(name.find('_') + 1);
  detector::fusion::LevelThresholds& t = sensor == "colour" ? f.colour : sensor == "shape" ? f.shape : f.texture;
  (level == "unlikely" ? t.unlikely : level == "likely" ? t.likely : t.found) = v;
}

void ValidateDetectorParameters(const detector::fusion::FusionModel& m) {
  m.options.Validate();
  const cv::Scalar& lo = m.colour.lower;
  const cv::Scalar& hi = m.colour.upper;
  for (int c = 0; c < 3; ++c) {
    SEEKSIM_THROW_UNLESS(lo[c] >= 0 && lo[c] <= hi[c] && hi[c] <= (c == 0 ? 180 : 255),
                         "the HSV bounds of channel " << "hsv"[c] << " [" << lo[c] << ", " << hi[c] << "] are not a range");
  }
}

}  // namespace seeksim::scenarios

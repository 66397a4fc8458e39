#include "detector/fusion/detector_profile.h"

#include "sim/check.h"

namespace seeksim::detector::fusion {

const char* ProfileName(DetectorProfile profile) { return profile == DetectorProfile::kPaper ? "paper" : "seeksim"; }

DetectorProfile ProfileFromName(const std::string& name, const std::string& where) {
  if (name == "seeksim") return DetectorProfile::kSeeksim;
  if (name == "paper") return DetectorProfile::kPaper;
  SEEKSIM_THROW(where << " = '" << name << "' is not a detector profile (seeksim or paper)");
}

}  // namespace seeksim::detector::fusion

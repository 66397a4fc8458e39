#pragma once
// Which method's sensors the green-box detector runs (issue 38): seeksim's, or
// seed 001's as its section 4 writes them, the baseline to compare against.
// Recorded in model.json ("detector") and chosen in a scenario file
// (`detector: paper`) or with `train-cpt --detector paper`.

#include <string>

namespace seeksim::detector::fusion {

enum class DetectorProfile { kSeeksim, kPaper };

const char* ProfileName(DetectorProfile profile);
// "seeksim" or "paper"; throws seeksim::Error naming `where` and the value otherwise.
DetectorProfile ProfileFromName(const std::string& name, const std::string& where);

}  // namespace seeksim::detector::fusion

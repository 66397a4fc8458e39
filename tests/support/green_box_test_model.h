#pragma once
// The closed-loop green-box tests' detector: one training for every test of the binary, whichever
// process gets there first (model_cache.h). ctest runs GreenBoxTestModel.IsTrainedOnce first, as a
// fixture (tests/CMakeLists.txt), so that no test waits on the cache's lock while a core could run
// another test.

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "scenarios/training/model_cache.h"

namespace seeksim::testing {

inline std::string GreenBoxTestModel() {
  scenarios::GreenBoxTrainingOptions train;
  train.samples_per_class = 600;
  std::ostringstream log;
  return scenarios::CachedGreenBoxModel(train, ::testing::TempDir() + "/seeksim_model_cache", log);
}

}  // namespace seeksim::testing

#pragma once
// No hidden set-up step: a green-box scenario without an explicit `model`
// uses the detector trained for it on first use and kept in a cache.
//
// The cache entry's key is a hash of what the model depends on: the training
// options, the build (the running executable's bytes) and the ST12 scene's
// model files (models/scenes, st12, objects, textures). Any change to one of
// them trains a new model; nothing stale is ever loaded. Concurrent callers
// (parallel tests, tuning workers) wait on the entry's lock file: one trains,
// the others then load what it stored. An entry is written into a temporary
// folder and renamed into place, so a killed training leaves no half model.
//
// Root: $SEEKSIM_CACHE, else $XDG_CACHE_HOME/seeksim, else $HOME/.cache/seeksim.

#include <ostream>
#include <string>

#include "scenarios/training/green_box_training.h"

namespace seeksim::scenarios {

std::string DefaultCacheRoot();
// The hex key of a model trained with `options` by this build on the current scene files.
std::string GreenBoxModelKey(const GreenBoxTrainingOptions& options);
// The model directory for `options` under `root`, trained now (progress to `progress`) when absent.
std::string CachedGreenBoxModel(const GreenBoxTrainingOptions& options, const std::string& root, std::ostream& progress);

}  // namespace seeksim::scenarios

#pragma once
// A labelled dataset on disk in the BOP layout that 6D pose benchmarks read
// (https://github.com/thodan/bop_toolkit, docs/bop_datasets_format.md), one scene of one split:
//
//   DIR/dataset.json                 what made it: scenario, its FNV-1a hash, seed, frames, size, split,
//                                    git revision (written last: a dataset without it is incomplete)
//   DIR/camera.json                  cx, cy, fx, fy, width, height, depth_scale
//   DIR/objects.json                 obj_id -> catalogue name, body and scale (object_catalogue.h)
//   DIR/models/obj_XXXXXX.ply        every catalogue object the scene can show (bop_models.h), and
//   DIR/models/models_info.json      their diameter, extent and symmetries
//   DIR/SPLIT/000000/scene_camera.json  per frame: cam_K, depth_scale, cam_R_w2c, cam_t_w2c (w = robot base, mm),
//                                    the frame's seed and what was drawn for it
//   DIR/SPLIT/000000/scene_gt.json   per frame, per object in view: obj_id, cam_R_m2c, cam_t_m2c (mm); the
//                                    model frame is the object's link frame (its PLY's frame)
//   DIR/SPLIT/000000/scene_gt_info.json  bbox_obj, bbox_visib, px_count_all, px_count_valid,
//                                    px_count_visib, visib_fract, by BOP's definitions (bop_annotation.h)
//   DIR/SPLIT/000000/rgb/NNNNNN.png  8-bit RGB
//   DIR/SPLIT/000000/depth/NNNNNN.png   16-bit, depth_scale 1.0 (millimetres), 0 = no return
//   DIR/SPLIT/000000/mask/NNNNNN_GGGGGG.png        255 over the full silhouette of scene_gt[NNNNNN][GGGGGG]
//   DIR/SPLIT/000000/mask_visib/NNNNNN_GGGGGG.png  255 where it is visible
//   DIR/SPLIT/000000/cloud/NNNNNN.pcd   with --pcd: the organized cloud in the base frame
//   DIR/test_targets_bop19.json      for split "test": the instances at least 10% visible
//
// While incomplete, DIR/.progress/ holds the request, one record per finished
// frame and the temporary files, so nothing outside it is ever half written and
// a rerun resumes where it stopped.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "scenarios/datasets/frame_source.h"

namespace seeksim::scenarios {

class BopWriter {
 public:
  // `request` identifies the dataset (scenario, hash, seed, frames, size, shard): a directory holding a
  // different request is an error, the same one resumes.
  BopWriter(const std::string& dir, const nlohmann::ordered_json& request, bool pcd);
  // True when the dataset is already complete (dataset.json matches the request).
  bool complete() const { return complete_; }
  // The frames already written by an earlier, interrupted run.
  const std::set<int>& done() const { return done_; }
  // Writes a frame's images, then its record.
  void WriteFrame(int index, std::uint64_t seed, const SourceFrame& frame);
  // Assembles the scene JSON files from the records of `indices`, writes camera.json, models/,
  // objects.json, the test targets and dataset.json, and removes .progress.
  void Finish(const std::vector<int>& indices, const std::vector<BopModel>& models);

  // DIR/SPLIT/000000 of the dataset whose request names SPLIT.
  static std::string SceneDir(const std::string& dir, const nlohmann::ordered_json& request);
  static std::string ProgressDir(const std::string& dir);
  static std::string RecordPath(const std::string& dir, int index);

 private:
  std::string dir_, scene_, tmp_;
  nlohmann::ordered_json request_;
  bool pcd_ = false, complete_ = false;
  std::set<int> done_;
};

// Merges complete shard datasets (each written with --shard I/N, N the number of shards given) into
// `out`: the result is byte for byte the dataset one process would have written.
void MergeBopDatasets(const std::vector<std::string>& shards, const std::string& out);

// test_targets_bop19.json of one scene: per image and object, the instances at least 10% visible.
nlohmann::ordered_json TestTargets(const nlohmann::ordered_json& scene_gt, const nlohmann::ordered_json& scene_gt_info);

// The split a request names: lower-case letters, digits and '_' (train, train_pbr, val, test, ...).
std::string SplitOf(const nlohmann::ordered_json& request, const std::string& where);

// NNNNNN: a frame's (or a mask's) file name stem.
std::string BopFrameName(int index);
// NNNNNN_GGGGGG.png: the mask (and mask_visib) of instance GGGGGG of frame NNNNNN.
std::string BopMaskName(int frame, int instance);

// FNV-1a 64 of a file's bytes, as 16 hex digits (dataset.json names the scenario it came from).
std::string FileHash(const std::string& path);

}  // namespace seeksim::scenarios

#pragma once
// A labelled dataset on disk in the BOP layout that 6D pose benchmarks read
// (https://github.com/thodan/bop_toolkit, docs/bop_datasets_format.md), one scene:
//
//   DIR/dataset.json                 what made it: scenario, its FNV-1a hash, seed, frames, size,
//                                    git revision (written last: a dataset without it is incomplete)
//   DIR/objects.json                 obj_id -> body name and box size (mm); obj_ids follow the model's body order
//   DIR/000000/scene_camera.json     per frame: cam_K, depth_scale, cam_R_w2c, cam_t_w2c (w = robot base, mm),
//                                    the frame's seed and what was drawn for it
//   DIR/000000/scene_gt.json         per frame, per visible object: obj_id, cam_R_m2c, cam_t_m2c (mm); the model
//                                    frame is the object's box frame (objects.json gives its size)
//   DIR/000000/scene_gt_info.json    bbox_obj (projected box), bbox_visib, px_count_visib, px_count_valid
//   DIR/000000/rgb/NNNNNN.png        8-bit RGB
//   DIR/000000/depth/NNNNNN.png      16-bit, depth_scale 1.0 (millimetres), 0 = no return
//   DIR/000000/mask_visib/NNNNNN_GGGGGG.png   255 where object GGGGGG of scene_gt[NNNNNN] is visible
//   DIR/000000/cloud/NNNNNN.pcd      with --pcd: the organized cloud in the base frame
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
  // Assembles the scene JSON files from the records of `indices`, writes objects.json and
  // dataset.json, and removes .progress.
  void Finish(const std::vector<int>& indices, const std::vector<sim::ObjectTruth>& objects);

  static std::string SceneDir(const std::string& dir);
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

// NNNNNN: a frame's (or a mask's) file name stem.
std::string BopFrameName(int index);

// FNV-1a 64 of a file's bytes, as 16 hex digits (dataset.json names the scenario it came from).
std::string FileHash(const std::string& path);

}  // namespace seeksim::scenarios

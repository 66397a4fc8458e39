#pragma once
// A BOP dataset's models/ folder: obj_XXXXXX.ply per object (binary PLY, millimetres, the link
// frame; per-vertex normals and RGB; triangles) and models_info.json (diameter, min_x/y/z,
// size_x/y/z in mm, and symmetries_continuous / symmetries_discrete where the model has them).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/datasets/bop_annotation.h"

namespace seeksim::scenarios {

// models_info.json's entry of one model.
nlohmann::ordered_json ModelInfo(const BopModel& model);
// Writes every model's PLY and models_info.json into `models_dir` (created), each file atomically
// through `tmp_dir`.
void WriteBopModels(const std::vector<BopModel>& models, const std::string& models_dir, const std::string& tmp_dir);
// obj_XXXXXX.ply
std::string ModelFileName(int obj_id);

// A PLY model read back: vertices in millimetres and triangles.
struct PlyModel {
  std::vector<Eigen::Vector3d> vertices_mm;
  std::vector<Eigen::Vector3i> faces;
};
// Throws naming the file when it is missing or not a triangle mesh.
PlyModel ReadPlyModel(const std::string& path);

}  // namespace seeksim::scenarios

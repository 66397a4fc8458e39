#pragma once
// `seeksim check-bop DIR`: every rule of bop_dataset.h checked on a complete dataset, each with the
// number of times it was checked and the first violation found:
//   layout         the root files, the split's scene files, every image and mask present and readable
//                  (a PNG whole: sim/image_file.h; a PLY whose header its body holds: ply_header.h), at
//                  least one frame and one object
//   types          numbers where BOP's format has numbers: camera.json's, scene_camera's cam_K and
//                  depth_scale, scene_gt's obj_id, cam_R_m2c and cam_t_m2c, scene_gt_info's counts,
//                  boxes and visib_fract, models_info's diameter, min_* and size_*
//   ids            every obj_id in objects.json, models_info.json and models/, and objects.json's name,
//                  body and scale the object catalogue's for that id
//   models         models_info's diameter and sizes > 0 mm
//   camera         camera.json's K and size those of every frame; every depth_scale > 0
//   poses          every object in front of the camera (cam_t_m2c z > 0)
//   masks          mask and mask_visib of the image's size, 0/255, mask_visib inside mask
//   counts         px_count_visib = |mask_visib|, px_count_valid = |mask with depth|,
//                  px_count_all >= |mask| (equal when bbox_obj lies inside the image)
//   visib_fract    px_count_visib / px_count_all
//   boxes          bbox_visib the box of mask_visib, bbox_obj that of mask where it lies inside the
//                  image and containing it otherwise, [-1, -1, -1, -1] when nothing is visible
//   model_mask     the model's surface points, posed by scene_gt, fall on the mask (1 px tolerance)
//   model_depth    ... and, where visible, lie within `depth_tolerance` of the depth image
//   test_targets   for a test split, test_targets_bop19.json the instances >= 10% visible

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace seeksim::scenarios {

struct BopCheckOptions {
  std::string dir;
  // model_depth: |model - depth| <= depth_tolerance_mm + depth_tolerance_rel * depth at a pixel.
  double depth_tolerance_mm = 15;     // BOP's visibility tolerance (delta)
  double depth_tolerance_rel = 0.02;  // the sensor model's noise grows with depth
  // model_mask / model_depth: the fraction of an instance's points (pixels) that must agree.
  double min_agreement = 0.97;
};

struct BopRule {
  std::string name;
  long long checked = 0, violations = 0;
  std::string first;  // the first violation, naming the frame, instance and values
};

struct BopCheckReport {
  int frames = 0, instances = 0, objects = 0;
  std::vector<BopRule> rules;  // in the order above
  long long violations() const;
  std::string Table() const;
  nlohmann::json Json() const;
};

// Throws only when `dir` is not a dataset at all (no dataset.json); anything else is a violation.
BopCheckReport CheckBopDataset(const BopCheckOptions& options);

}  // namespace seeksim::scenarios

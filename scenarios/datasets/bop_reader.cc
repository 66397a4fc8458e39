#include "scenarios/datasets/bop_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "scenarios/datasets/bop_dataset.h"
#include "sim/json_fields.h"
#include "sim/check.h"
#include "sim/image_file.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

namespace {

nlohmann::json ReadJson(const fs::path& path) { return json::ReadOrderedFile(path.string()); }

}  // namespace

Eigen::Isometry3d ParseBopPose(const nlohmann::json& R, const nlohmann::json& t_mm, const std::string& what) {
  SEEKSIM_THROW_UNLESS(R.is_array() && R.size() == 9 && t_mm.is_array() && t_mm.size() == 3,
                       what << ": a rotation needs 9 numbers and a translation 3");
  for (const nlohmann::json* list : {&R, &t_mm}) {
    for (const nlohmann::json& v : *list) {
      SEEKSIM_THROW_UNLESS(v.is_number() && std::isfinite(v.get<double>()), what << ": a pose entry " << v.dump() << " is not a finite number");
    }
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = R[3 * r + c].get<double>();
    X.translation()[r] = t_mm[r].get<double>() / 1000;
  }
  SEEKSIM_THROW_UNLESS((X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-4,
                       what << ": the rotation is not a rotation");
  return X;
}

BopReader::BopReader(const std::string& dir) : dir_(dir) {
  SEEKSIM_THROW_UNLESS(fs::is_regular_file(fs::path(dir) / "dataset.json"),
                       "'" << dir << "' is not a complete dataset (no dataset.json)");
  request_ = ReadJson(fs::path(dir) / "dataset.json");
  objects_ = ReadJson(fs::path(dir) / "objects.json");
  // The dataset's camera.json: BOP's map of the intrinsics, read whole even though each frame's
  // scene_camera entry carries them, so that a damaged dataset is refused here.
  const std::string camera_file = (fs::path(dir) / "camera.json").string();
  const nlohmann::json camera = ReadJson(camera_file);
  SEEKSIM_THROW_UNLESS(camera.is_object(), camera_file << ": must be a JSON object");
  for (const char* f : {"fx", "fy", "cx", "cy", "depth_scale", "width", "height"}) {
    SEEKSIM_THROW_UNLESS(camera.contains(f) && camera[f].is_number(), camera_file << ": field '" << f << "' is missing or not a number");
  }
  SEEKSIM_THROW_UNLESS(request_.is_object(), dir << "/dataset.json: must be a JSON object");
  scene_ = BopWriter::SceneDir(dir, request_);
  camera_ = ReadJson(fs::path(scene_) / "scene_camera.json");
  gt_ = ReadJson(fs::path(scene_) / "scene_gt.json");
  for (const auto& [file, j] : {std::pair<std::string, const nlohmann::json*>{dir + "/objects.json", &objects_},
                                {scene_ + "/scene_camera.json", &camera_}, {scene_ + "/scene_gt.json", &gt_}}) {
    SEEKSIM_THROW_UNLESS(j->is_object(), file << ": must be a JSON object");
  }
  SEEKSIM_THROW_UNLESS(request_.contains("frames") && request_["frames"].is_number_integer() &&
                           request_["frames"].get<std::int64_t>() >= 0 && request_["frames"].get<std::int64_t>() <= 10000000,
                       dir << "/dataset.json: field 'frames' must be a whole number in [0, 10000000]");
  frames_ = request_["frames"];
  SEEKSIM_THROW_UNLESS(!request_.contains("shard"), dir << " is one shard of a dataset; merge the shards first");
  SEEKSIM_THROW_UNLESS(static_cast<int>(camera_.size()) == frames_ && static_cast<int>(gt_.size()) == frames_,
                       dir << ": scene_camera.json / scene_gt.json do not hold " << frames_ << " frames");
}

BopFrame BopReader::Frame(int index, bool masks) const {
  SEEKSIM_THROW_UNLESS(index >= 0 && index < frames_, dir_ << ": no frame " << index);
  try {
    return ReadFrame(index, masks);
  } catch (const nlohmann::json::exception& e) {
    // A field of the wrong kind or missing in scene_camera.json or scene_gt.json.
    SEEKSIM_THROW(dir_ << ": frame " << index << ": malformed scene_camera.json or scene_gt.json entry: " << e.what());
  }
}

BopFrame BopReader::ReadFrame(int index, bool masks) const {
  const std::string key = std::to_string(index), name = BopFrameName(index);
  const fs::path scene(scene_);
  BopFrame out;
  out.index = index;
  const nlohmann::json& cam = camera_.at(key);
  const cv::Mat bgr = sim::ReadImageFile((scene / "rgb" / (name + ".png")).string(), cv::IMREAD_COLOR, "colour image");
  const cv::Mat depth_mm = sim::ReadImageFile((scene / "depth" / (name + ".png")).string(), cv::IMREAD_UNCHANGED, "depth image");
  SEEKSIM_THROW_UNLESS(!bgr.empty() && depth_mm.type() == CV_16UC1 && depth_mm.size() == bgr.size(),
                       dir_ << ": frame " << index << ": rgb/depth missing or unreadable");
  cv::cvtColor(bgr, out.frame.rgb, cv::COLOR_BGR2RGB);
  const double scale = cam.at("depth_scale").get<double>() / 1000;
  SEEKSIM_THROW_UNLESS(std::isfinite(scale) && scale > 0, dir_ << ": frame " << key << ": depth_scale must be a number > 0");
  out.frame.depth.create(depth_mm.size(), CV_32FC1);
  for (int r = 0; r < depth_mm.rows; ++r) {
    const unsigned short* d = depth_mm.ptr<unsigned short>(r);
    float* z = out.frame.depth.ptr<float>(r);
    for (int c = 0; c < depth_mm.cols; ++c) z[c] = d[c] == 0 ? NAN : static_cast<float>(d[c] * scale);
  }
  const nlohmann::json& K = cam.at("cam_K");
  SEEKSIM_THROW_UNLESS(K.is_array() && K.size() == 9 && std::all_of(K.begin(), K.end(), [](const nlohmann::json& v) {
                         return v.is_number() && std::isfinite(v.get<double>());
                       }) && K[0].get<double>() > 0 && K[4].get<double>() > 0,
                       dir_ << ": frame " << key << ": cam_K must be 9 finite numbers with fx, fy > 0");
  out.frame.intrinsics.width = bgr.cols;
  out.frame.intrinsics.height = bgr.rows;
  out.frame.intrinsics.fx = K[0];
  out.frame.intrinsics.fy = K[4];
  out.frame.intrinsics.cx = K[2];
  out.frame.intrinsics.cy = K[5];
  const Eigen::Isometry3d X_CB = ParseBopPose(cam.at("cam_R_w2c"), cam.at("cam_t_w2c"), dir_ + ": frame " + key);
  out.frame.X_BC = X_CB.inverse();
  const nlohmann::json& gt = gt_.at(key);
  SEEKSIM_THROW_UNLESS(gt.is_array(), dir_ << ": frame " << key << ": scene_gt.json's entry must be a list of instances");
  for (size_t k = 0; k < gt.size(); ++k) {
    BopObjectInstance o;
    const nlohmann::json& obj_id = gt[k].at("obj_id");
    SEEKSIM_THROW_UNLESS(obj_id.is_number_integer(), dir_ << ": frame " << key << ": obj_id " << obj_id.dump() << " is not a whole number");
    const std::string id = obj_id.dump();
    SEEKSIM_THROW_UNLESS(objects_.contains(id), dir_ << ": frame " << key << ": obj_id " << id << " is not in objects.json");
    o.name = objects_[id].at("name");
    const Eigen::Isometry3d X_CM = ParseBopPose(gt[k].at("cam_R_m2c"), gt[k].at("cam_t_m2c"), dir_ + ": frame " + key);
    SEEKSIM_THROW_UNLESS(X_CM.translation().z() > 0, dir_ << "/scene_gt.json: frame " << key << " instance " << k << ": cam_t_m2c z = "
                                                          << ExactNumber(1000 * X_CM.translation().z()) << " mm puts the object behind the camera");
    o.X_BM = out.frame.X_BC * X_CM;
    if (masks) {
      o.mask = sim::ReadImageFile((scene / "mask_visib" / BopMaskName(index, static_cast<int>(k))).string(), cv::IMREAD_GRAYSCALE,
                                  "mask");
      SEEKSIM_THROW_UNLESS(!o.mask.empty(), dir_ << ": frame " << key << ": mask " << k << " missing");
      o.visible_pixels = cv::countNonZero(o.mask);
    }
    out.objects.push_back(std::move(o));
  }
  return out;
}

}  // namespace seeksim::scenarios

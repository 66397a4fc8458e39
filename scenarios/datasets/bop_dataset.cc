#include "scenarios/datasets/bop_dataset.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "scenarios/datasets/bop_models.h"
#include "scenarios/datasets/ply_header.h"
#include "sim/image_file.h"
#include "sim/pcd_file.h"
#include "sim/json_fields.h"
#include "sim/check.h"
#include "sim/frame_io.h"
#include "sim/point_cloud.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

using json::ReadOrderedFile;
using sim::ReadTextFile;

ojson Rows(const Eigen::Matrix3d& R) {
  ojson a = ojson::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.push_back(R(r, c));
  }
  return a;
}

ojson Millimetres(const Eigen::Vector3d& t) { return {1000 * t.x(), 1000 * t.y(), 1000 * t.z()}; }

ojson Box(const BopBox& b) { return {b[0], b[1], b[2], b[3]}; }

// A shard I/N of a dataset of `frames` frames holds exactly frames I, I+N, ... and each one's files.
void CheckShardFrames(const std::string& shard, const fs::path& scene, int index, int count, int frames, bool pcd) {
  const std::string camera_file = (scene / "scene_camera.json").string(), gt_file = (scene / "scene_gt.json").string();
  const ojson camera = ReadOrderedFile(camera_file), gt = ReadOrderedFile(gt_file);
  int expected = 0;
  for (int i = index; i < frames; i += count) {
    ++expected;
    const std::string key = std::to_string(i), name = BopFrameName(i);
    SEEKSIM_THROW_UNLESS(camera.contains(key) && gt.contains(key) && gt[key].is_array(),
                         "merge: " << camera_file << " or " << gt_file << " lacks frame " << i << " of shard " << index << "/" << count);
    std::vector<fs::path> files = {scene / "rgb" / (name + ".png"), scene / "depth" / (name + ".png")};
    if (pcd) files.push_back(scene / "cloud" / (name + ".pcd"));
    for (size_t k = 0; k < gt[key].size(); ++k) {
      for (const char* folder : {"mask", "mask_visib"}) files.push_back(scene / folder / BopMaskName(i, static_cast<int>(k)));
    }
    for (const fs::path& file : files) {
      std::error_code ec;
      SEEKSIM_THROW_UNLESS(fs::is_regular_file(file, ec) && fs::file_size(file, ec) > 0,
                           "merge: shard '" << shard << "' lacks " << file.string() << " (frame " << i << "); generate that shard again");
    }
  }
  SEEKSIM_THROW_UNLESS(static_cast<int>(camera.size()) == expected && static_cast<int>(gt.size()) == expected,
                       "merge: shard '" << shard << "' holds " << camera.size() << " frames where shard " << index << "/"
                                        << count << " of " << frames << " frames has " << expected);
}

void CheckComplete(const std::string& dir) {
  SEEKSIM_THROW_UNLESS(fs::is_regular_file(fs::path(dir) / "dataset.json"),
                       "'" << dir << "' is not a complete dataset (no dataset.json; rerun its generate to finish it)");
}

const char* const kImageFolders[] = {"rgb", "depth", "mask", "mask_visib", "cloud"};
// Files of the dataset's root that every shard writes alike.
const char* const kRootFiles[] = {"camera.json", "objects.json", "models"};

// A shard's file, read whole and checked before merge writes it: a PNG whole and of the dataset's size,
// a PCD or PLY whose header its data holds. Returns the bytes it checked, so that they are read once.
std::string CheckedShardFile(const fs::path& file, cv::Size size) {
  const std::string ext = file.extension().string(), path = file.string();
  std::string bytes = ReadTextFile(path, ext == ".pcd" ? "point cloud" : ext == ".ply" ? "model" : "file");
  if (ext == ".png") {
    const cv::Size s = sim::CheckPngBytes(bytes, path);
    SEEKSIM_THROW_UNLESS(s == size, path << ": the image is " << s.width << "x" << s.height << ", the dataset's frames " << size.width << "x" << size.height);
  } else if (ext == ".pcd") {
    sim::CheckPcdFile(bytes, path);
  } else if (ext == ".ply") {
    CheckPlyFile(bytes, path);
  }
  return bytes;
}

void CopyAtomically(const fs::path& from, const fs::path& to, const std::string& tmp) {
  const std::string part = sim::TemporaryPath(to.string(), tmp, ".tmp");
  fs::copy_file(from, part, fs::copy_options::overwrite_existing);
  fs::rename(part, to);
}

}  // namespace

std::string BopMaskName(int frame, int instance) { return BopFrameName(frame) + "_" + BopFrameName(instance) + ".png"; }

std::string BopFrameName(int index) {
  char s[16];
  std::snprintf(s, sizeof s, "%06d", index);
  return s;
}

std::string SplitOf(const ojson& request, const std::string& where) {
  SEEKSIM_THROW_UNLESS(request.contains("split") && request["split"].is_string(), where << ": no 'split' (a dataset of an older seeksim; generate it again)");
  const std::string split = request["split"];
  SEEKSIM_THROW_UNLESS(!split.empty() && split.size() <= 32 && split.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos,
                       where << ": split '" << split << "' must be 1-32 lower-case letters, digits or '_' (train, val, test, ...)");
  return split;
}

std::string BopWriter::SceneDir(const std::string& dir, const ojson& request) {
  return (fs::path(dir) / SplitOf(request, dir) / "000000").string();
}

ojson TestTargets(const ojson& gt, const ojson& info) {
  ojson targets = ojson::array();
  std::map<int, ojson> by_image;
  for (const auto& [key, instances] : gt.items()) {
    std::map<int, int> count;
    for (size_t k = 0; k < instances.size(); ++k) {
      if (info.at(key).at(k).at("visib_fract").get<double>() >= 0.1) ++count[instances[k].at("obj_id").get<int>()];
    }
    for (const auto& [obj, n] : count) by_image[std::stoi(key)].push_back({{"im_id", std::stoi(key)}, {"inst_count", n}, {"obj_id", obj}, {"scene_id", 0}});
  }
  for (const auto& [image, list] : by_image) {
    for (const ojson& t : list) targets.push_back(t);
  }
  return targets;
}
std::string BopWriter::ProgressDir(const std::string& dir) { return (fs::path(dir) / ".progress").string(); }
std::string BopWriter::RecordPath(const std::string& dir, int index) {
  return (fs::path(ProgressDir(dir)) / "frames" / (BopFrameName(index) + ".json")).string();
}

std::string FileHash(const std::string& path) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : ReadTextFile(path)) h = (h ^ c) * 0x100000001b3ull;
  char s[20];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
  return s;
}

BopWriter::BopWriter(const std::string& dir, const ojson& request, bool pcd)
    : dir_(dir), scene_(SceneDir(dir, request)), tmp_((fs::path(ProgressDir(dir)) / "tmp").string()), request_(request), pcd_(pcd) {
  const fs::path done_file = fs::path(dir) / "dataset.json";
  if (fs::is_regular_file(done_file)) {
    const ojson existing = ReadOrderedFile(done_file.string());
    SEEKSIM_THROW_UNLESS(existing == request_, "'" << dir << "' holds another dataset (" << done_file.string()
                                                   << " differs from this request); choose another --out");
    complete_ = true;
    return;
  }
  std::error_code ec;
  SEEKSIM_THROW_UNLESS(!fs::exists(dir) || fs::is_directory(dir), "--out '" << dir << "' is not a directory");
  const fs::path request_file = fs::path(ProgressDir(dir)) / "request.json";
  if (fs::is_regular_file(request_file)) {
    SEEKSIM_THROW_UNLESS(ReadOrderedFile(request_file.string()) == request_,
                         "'" << dir << "' holds an interrupted run of another request (" << request_file.string()
                             << "); choose another --out or remove it");
  } else if (fs::exists(dir) && !fs::is_empty(dir)) {
    SEEKSIM_THROW("--out '" << dir << "' is not empty and holds no dataset of this request; choose another");
  }
  fs::create_directories(fs::path(ProgressDir(dir)) / "frames");
  fs::remove_all(tmp_, ec);  // what an interrupted run was writing
  fs::create_directories(tmp_);
  for (const char* folder : kImageFolders) {
    if (std::string(folder) != "cloud" || pcd_) fs::create_directories(fs::path(scene_) / folder);
  }
  if (!fs::is_regular_file(request_file)) sim::WriteTextAtomically(request_.dump(2) + "\n", request_file.string(), tmp_);
  for (const auto& e : fs::directory_iterator(fs::path(ProgressDir(dir)) / "frames")) {
    if (e.path().extension() == ".json") done_.insert(std::stoi(e.path().stem().string()));
  }
}

void BopWriter::WriteFrame(int index, std::uint64_t seed, const SourceFrame& s) {
  const sim::RgbdFrame& f = s.frame;
  SEEKSIM_THROW_UNLESS(!f.rgb.empty() && s.depth_mm.size() == f.rgb.size() && !f.body_labels.empty(),
                       "dataset frame " << index << " is empty or has no labels");
  const std::string name = BopFrameName(index);
  const fs::path scene(scene_);
  cv::Mat bgr;
  cv::cvtColor(f.rgb, bgr, cv::COLOR_RGB2BGR);
  sim::WriteImageAtomically(bgr, (scene / "rgb" / (name + ".png")).string(), tmp_);
  sim::WriteImageAtomically(s.depth_mm, (scene / "depth" / (name + ".png")).string(), tmp_);
  if (pcd_) sim::SavePcd(*sim::CloudInBase(f), (scene / "cloud" / (name + ".pcd")).string(), tmp_);

  const Eigen::Isometry3d X_CB = f.X_BC.inverse();
  ojson camera;
  const Eigen::Matrix3d K = f.intrinsics.K();
  camera["cam_K"] = Rows(K);
  camera["depth_scale"] = 1.0;
  camera["cam_R_w2c"] = Rows(X_CB.linear());
  camera["cam_t_w2c"] = Millimetres(X_CB.translation());
  camera["seed"] = seed;
  camera["info"] = s.info;
  ojson gt = ojson::array(), info = ojson::array();
  for (size_t k = 0; k < s.instances.size(); ++k) {
    const BopInstance& in = s.instances[k];
    gt.push_back({{"obj_id", in.obj_id}, {"cam_R_m2c", Rows(in.X_CM.linear())}, {"cam_t_m2c", Millimetres(in.X_CM.translation())}});
    info.push_back({{"bbox_obj", Box(in.bbox_obj)}, {"bbox_visib", Box(in.bbox_visib)}, {"px_count_all", in.px_count_all},
                    {"px_count_valid", in.px_count_valid}, {"px_count_visib", in.px_count_visib}, {"visib_fract", in.visib_fract}});
    const std::string mask = BopMaskName(index, static_cast<int>(k));
    sim::WriteImageAtomically(in.mask, (scene / "mask" / mask).string(), tmp_);
    sim::WriteImageAtomically(in.mask_visib, (scene / "mask_visib" / mask).string(), tmp_);
  }
  const ojson record = {{"camera", camera}, {"gt", gt}, {"gt_info", info}};
  sim::WriteTextAtomically(record.dump() + "\n", RecordPath(dir_, index), tmp_);
  done_.insert(index);
}

void BopWriter::Finish(const std::vector<int>& indices, const std::vector<BopModel>& models) {
  ojson camera = ojson::object(), gt = ojson::object(), info = ojson::object();
  for (int i : indices) {
    const ojson record = ReadOrderedFile(RecordPath(dir_, i));
    const std::string key = std::to_string(i);
    camera[key] = record.at("camera");
    gt[key] = record.at("gt");
    info[key] = record.at("gt_info");
  }
  const fs::path scene(scene_), root(dir_);
  sim::WriteTextAtomically(camera.dump(2) + "\n", (scene / "scene_camera.json").string(), tmp_);
  sim::WriteTextAtomically(gt.dump(2) + "\n", (scene / "scene_gt.json").string(), tmp_);
  sim::WriteTextAtomically(info.dump(2) + "\n", (scene / "scene_gt_info.json").string(), tmp_);
  // The camera is the scenario's, the same in every frame: its K from the first frame's record.
  SEEKSIM_THROW_UNLESS(!indices.empty(), "dataset " << dir_ << ": no frames to finish");
  const ojson& K = camera[std::to_string(indices.front())]["cam_K"];
  const ojson camera_file = {{"cx", K[2]}, {"cy", K[5]}, {"depth_scale", 1.0}, {"fx", K[0]}, {"fy", K[4]},
                             {"height", request_.at("height")}, {"width", request_.at("width")}};
  sim::WriteTextAtomically(camera_file.dump(2) + "\n", (root / "camera.json").string(), tmp_);
  WriteBopModels(models, (root / "models").string(), tmp_);
  ojson objects = ojson::object();
  for (const BopModel& m : models) {
    objects[std::to_string(m.entry.id)] = {{"name", m.entry.name()}, {"body", m.entry.body}, {"scale", m.entry.scale}};
  }
  sim::WriteTextAtomically(objects.dump(2) + "\n", (root / "objects.json").string(), tmp_);
  if (SplitOf(request_, dir_) == "test" && !request_.contains("shard")) {
    sim::WriteTextAtomically(TestTargets(gt, info).dump(2) + "\n", (root / "test_targets_bop19.json").string(), tmp_);
  }
  // Last: the mark of a complete dataset.
  sim::WriteTextAtomically(request_.dump(2) + "\n", (root / "dataset.json").string(), tmp_);
  fs::remove_all(ProgressDir(dir_));
  complete_ = true;
}

void MergeBopDatasets(const std::vector<std::string>& shards, const std::string& out) {
  SEEKSIM_THROW_UNLESS(!shards.empty(), "merge: no shard datasets given");
  const int n = static_cast<int>(shards.size());
  std::vector<ojson> requests(n);
  std::vector<bool> seen(n, false);
  std::vector<int> shard_of(n, -1);
  ojson merged_request;
  for (int s = 0; s < n; ++s) {
    CheckComplete(shards[s]);
    ojson r = ReadOrderedFile((fs::path(shards[s]) / "dataset.json").string());
    SEEKSIM_THROW_UNLESS(r.contains("shard") && r["shard"].is_string(),
                         shards[s] << "/dataset.json: not a shard (no 'shard' field); merge takes the outputs of --shard I/N");
    const std::string shard = r["shard"];
    int index = -1, count = -1;
    SEEKSIM_THROW_UNLESS(std::sscanf(shard.c_str(), "%d/%d", &index, &count) == 2 && count == n && index >= 0 && index < n,
                         shards[s] << "/dataset.json: shard '" << shard << "' is not one of " << n << " shards given");
    SEEKSIM_THROW_UNLESS(!seen[index], "merge: shard " << shard << " is given twice");
    seen[index] = true;
    shard_of[s] = index;
    r.erase("shard");
    if (s == 0) merged_request = r;
    SEEKSIM_THROW_UNLESS(r == merged_request, shards[s] << ": a shard of another dataset (its dataset.json differs from "
                                                        << shards[0] << "'s beyond the shard)");
    for (const char* file : {"camera.json", "objects.json", "models/models_info.json"}) {
      SEEKSIM_THROW_UNLESS(ReadTextFile((fs::path(shards[s]) / file).string()) == ReadTextFile((fs::path(shards[0]) / file).string()),
                           shards[s] << ": " << file << " differs from " << shards[0] << "'s");
    }
    // The models: each whole, and the same in every shard.
    for (const auto& e : fs::directory_iterator(fs::path(shards[s]) / "models")) {
      if (e.path().extension() != ".ply") continue;
      const std::string mine = ReadTextFile(e.path().string(), "model");
      CheckPlyFile(mine, e.path().string());
      const fs::path first = fs::path(shards[0]) / "models" / e.path().filename();
      SEEKSIM_THROW_UNLESS(fs::is_regular_file(first) && ReadTextFile(first.string(), "model") == mine,
                           e.path().string() << " differs from " << first.string() << " (or is missing there)");
    }
  }
  // The output may hold what an interrupted merge (or a local run's workers, in .progress) left, nothing else.
  if (fs::exists(out)) {
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      SEEKSIM_THROW_UNLESS(name == ".progress" || name == SplitOf(merged_request, shards[0]) || name == "objects.json" ||
                               name == "camera.json" || name == "models" || name == "test_targets_bop19.json",
                           "merge: --out '" << out << "' holds '" << name << "'; merge into an empty directory");
    }
  }
  const std::string tmp = (fs::path(BopWriter::ProgressDir(out)) / "tmp").string();
  fs::create_directories(tmp);
  const fs::path scene(BopWriter::SceneDir(out, merged_request));
  std::map<int, ojson> camera, gt, info;
  const int frames = static_cast<int>(json::IntegerIn(merged_request, "frames", 1, 10000000, shards[0] + "/dataset.json"));
  const cv::Size size(static_cast<int>(json::IntegerIn(merged_request, "width", 1, 100000, shards[0] + "/dataset.json")),
                      static_cast<int>(json::IntegerIn(merged_request, "height", 1, 100000, shards[0] + "/dataset.json")));
  for (int s = 0; s < n; ++s) {
    CheckShardFrames(shards[s], BopWriter::SceneDir(shards[s], merged_request), shard_of[s], n, frames, merged_request.value("pcd", false));
  }
  for (const std::string& shard : shards) {
    const fs::path from(BopWriter::SceneDir(shard, merged_request));
    for (const char* folder : kImageFolders) {
      if (!fs::is_directory(from / folder)) continue;
      fs::create_directories(scene / folder);
      for (const auto& e : fs::directory_iterator(from / folder)) {
        sim::WriteTextAtomically(CheckedShardFile(e.path(), size), (scene / folder / e.path().filename()).string(), tmp);
      }
    }
    const ojson c = ReadOrderedFile((from / "scene_camera.json").string()), g = ReadOrderedFile((from / "scene_gt.json").string()),
                i = ReadOrderedFile((from / "scene_gt_info.json").string());
    for (const auto& [key, value] : c.items()) camera[std::stoi(key)] = value;
    for (const auto& [key, value] : g.items()) gt[std::stoi(key)] = value;
    for (const auto& [key, value] : i.items()) info[std::stoi(key)] = value;
  }
  auto Object = [](const std::map<int, ojson>& m) {
    ojson o = ojson::object();
    for (const auto& [k, v] : m) o[std::to_string(k)] = v;
    return o;
  };
  sim::WriteTextAtomically(Object(camera).dump(2) + "\n", (scene / "scene_camera.json").string(), tmp);
  sim::WriteTextAtomically(Object(gt).dump(2) + "\n", (scene / "scene_gt.json").string(), tmp);
  sim::WriteTextAtomically(Object(info).dump(2) + "\n", (scene / "scene_gt_info.json").string(), tmp);
  const ojson merged_gt = Object(gt), merged_info = Object(info);
  for (const char* file : kRootFiles) {
    const fs::path from = fs::path(shards[0]) / file, to = fs::path(out) / file;
    if (fs::is_directory(from)) {
      fs::create_directories(to);
      for (const auto& e : fs::directory_iterator(from)) CopyAtomically(e.path(), to / e.path().filename(), tmp);
    } else {
      CopyAtomically(from, to, tmp);
    }
  }
  if (SplitOf(merged_request, out) == "test") {
    sim::WriteTextAtomically(TestTargets(merged_gt, merged_info).dump(2) + "\n", (fs::path(out) / "test_targets_bop19.json").string(), tmp);
  }
  sim::WriteTextAtomically(merged_request.dump(2) + "\n", (fs::path(out) / "dataset.json").string(), tmp);
  fs::remove_all(tmp);
  std::error_code ec;
  fs::remove(BopWriter::ProgressDir(out), ec);  // when empty (a local run's workers are still in it)
}

}  // namespace seeksim::scenarios

#include "scenarios/datasets/bop_check.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "scenarios/datasets/bop_annotation.h"
#include "scenarios/datasets/bop_dataset.h"
#include "scenarios/datasets/bop_models.h"
#include "scenarios/datasets/bop_reader.h"
#include "scenarios/datasets/model_projection.h"
#include "scenarios/datasets/object_catalogue.h"
#include "sim/camera_model.h"
#include "sim/check.h"
#include "sim/image_file.h"
#include "sim/json_fields.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

const char* const kRules[] = {"layout", "types", "ids", "models", "camera", "poses", "masks", "counts", "visib_fract", "boxes", "model_mask", "model_depth", "test_targets"};

class Rules {
 public:
  Rules() {
    for (const char* r : kRules) rules_.push_back({r, 0, 0, ""});
  }
  // Counts one check of `rule`; when it fails, keeps the first description.
  bool Check(const std::string& rule, bool ok, const std::function<std::string()>& what) {
    BopRule& r = *std::find_if(rules_.begin(), rules_.end(), [&](const BopRule& x) { return x.name == rule; });
    ++r.checked;
    if (!ok) {
      ++r.violations;
      if (r.first.empty()) r.first = what();
    }
    return ok;
  }
  std::vector<BopRule> rules_;
};

// A JSON file, or a layout violation (and null).
ojson ReadJson(Rules& rules, const fs::path& path) {
  try {
    ojson j = json::ReadOrderedFile(path.string());
    rules.Check("layout", true, nullptr);
    return j;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    rules.Check("layout", false, [&] { return what; });
    return nullptr;
  }
}

// An image, or empty where it is missing or damaged (a layout violation the caller names).
cv::Mat ReadOrEmpty(const fs::path& path, int flags) {
  try {
    return sim::ReadImageFile(path.string(), flags);
  } catch (const Error&) {
    return cv::Mat();
  }
}

BopBox BoxOf(const ojson& j) {
  BopBox b{-2, -2, -2, -2};
  if (j.is_array() && j.size() == 4) {
    for (int k = 0; k < 4; ++k) b[k] = j[k].is_number_integer() ? j[k].get<int>() : -2;
  }
  return b;
}

// Every field of `entry` named in `numbers` is a number (`whole`: an integer), and every array field
// in `arrays` holds `size` numbers; the first field that is not is named.
std::string WrongTypes(const ojson& entry, std::initializer_list<const char*> whole, std::initializer_list<std::pair<const char*, size_t>> arrays,
                       std::initializer_list<const char*> numbers = {}) {
  if (!entry.is_object()) return "is " + std::string(entry.type_name()) + ", not an object";
  for (const char* f : whole) {
    if (!entry.contains(f) || !entry[f].is_number_integer()) return std::string("field '") + f + "' = " + (entry.contains(f) ? entry[f].dump() : "(missing)") + " is not a whole number";
  }
  for (const char* f : numbers) {
    if (!entry.contains(f) || !entry[f].is_number()) return std::string("field '") + f + "' = " + (entry.contains(f) ? entry[f].dump() : "(missing)") + " is not a number";
  }
  for (const auto& [f, size] : arrays) {
    const bool ok = entry.contains(f) && entry[f].is_array() && entry[f].size() == size &&
                    std::all_of(entry[f].begin(), entry[f].end(), [](const ojson& v) { return v.is_number() && std::isfinite(v.get<double>()); });
    if (!ok) return std::string("field '") + f + "' = " + (entry.contains(f) ? entry[f].dump().substr(0, 80) : "(missing)") + " is not " + std::to_string(size) + " finite numbers";
  }
  return "";
}

std::string BoxText(const BopBox& b) {
  std::ostringstream os;
  os << "[" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3] << "]";
  return os.str();
}

bool Inside(const BopBox& b, int width, int height) {
  return b[0] >= 0 && b[1] >= 0 && b[0] + b[2] < width && b[1] + b[3] < height;
}

bool Contains(const BopBox& outer, const BopBox& inner) {
  return inner[0] >= outer[0] && inner[1] >= outer[1] && inner[0] + inner[2] <= outer[0] + outer[2] &&
         inner[1] + inner[3] <= outer[1] + outer[3];
}

}  // namespace

long long BopCheckReport::violations() const {
  long long n = 0;
  for (const BopRule& r : rules) n += r.violations;
  return n;
}

std::string BopCheckReport::Table() const {
  std::ostringstream os;
  os << "frames " << frames << ", instances " << instances << ", objects " << objects << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-14s %10s %10s  %s\n", "rule", "checked", "violations", "first violation");
  os << line;
  for (const BopRule& r : rules) {
    std::snprintf(line, sizeof line, "%-14s %10lld %10lld  ", r.name.c_str(), r.checked, r.violations);
    os << line << r.first << "\n";
  }
  os << (violations() == 0 ? "no violation\n" : std::to_string(violations()) + " violations\n");
  return os.str();
}

nlohmann::json BopCheckReport::Json() const {
  nlohmann::json j = {{"frames", frames}, {"instances", instances}, {"objects", objects}, {"violations", violations()}};
  j["rules"] = nlohmann::json::object();
  for (const BopRule& r : rules) j["rules"][r.name] = {{"checked", r.checked}, {"violations", r.violations}, {"first", r.first}};
  return j;
}

BopCheckReport CheckBopDataset(const BopCheckOptions& o) {
  const fs::path root(o.dir);
  SEEKSIM_THROW_UNLESS(fs::is_regular_file(root / "dataset.json"), "'" << o.dir << "' is not a complete seeksim dataset (no dataset.json)");
  Rules rules;
  BopCheckReport report;
  auto finish = [&] {
    report.rules = rules.rules_;
    return report;
  };
  const ojson request = ReadJson(rules, root / "dataset.json");
  std::string scene_dir;
  try {
    scene_dir = BopWriter::SceneDir(o.dir, request);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    rules.Check("layout", false, [&] { return what; });
    return finish();
  }
  const fs::path scene(scene_dir);
  const ojson camera_file = ReadJson(rules, root / "camera.json"), objects = ReadJson(rules, root / "objects.json");
  const ojson models_info = ReadJson(rules, root / "models" / "models_info.json");
  const ojson cameras = ReadJson(rules, scene / "scene_camera.json"), gts = ReadJson(rules, scene / "scene_gt.json");
  const ojson infos = ReadJson(rules, scene / "scene_gt_info.json");
  // Each file an object of entries; a dataset holds frames and objects.
  bool objects_all = true;
  // (No structured bindings below: clang 14 cannot capture them in the lambdas.)
  for (const auto& entry : {std::pair<const char*, const ojson*>{"camera.json", &camera_file}, {"objects.json", &objects},
                            {"models/models_info.json", &models_info}, {"scene_camera.json", &cameras}, {"scene_gt.json", &gts},
                            {"scene_gt_info.json", &infos}}) {
    const char* file = entry.first;
    const ojson* j = entry.second;
    if (j->is_null()) {
      objects_all = false;  // unreadable: already a layout violation
      continue;
    }
    objects_all = rules.Check("types", j->is_object(), [&] { return std::string(file) + " is a JSON " + j->type_name() + ", not an object"; }) && objects_all;
  }
  if (!objects_all) return finish();
  rules.Check("layout", !objects.empty(), [&] { return std::string("objects.json holds no object"); });
  rules.Check("layout", !cameras.empty(), [&] { return std::string("scene_camera.json holds no frame"); });
  for (const char* f : {"fx", "fy", "cx", "cy", "depth_scale"}) {
    rules.Check("types", camera_file.contains(f) && camera_file[f].is_number(),
                [&] { return std::string("camera.json: field '") + f + "' is missing or not a number"; });
  }
  rules.Check("types", camera_file.contains("width") && camera_file["width"].is_number_integer() && camera_file.contains("height") &&
                           camera_file["height"].is_number_integer(),
              [&] { return std::string("camera.json: fields 'width' and 'height' must be whole numbers"); });
  // models_info.json: BOP's fields, numbers, with positive sizes and diameter.
  for (const auto& item : models_info.items()) {
    const ojson& m = item.value();
    const std::string where = "models_info.json: model " + item.key();
    const std::string wrong = WrongTypes(m, {}, {}, {"diameter", "min_x", "min_y", "min_z", "size_x", "size_y", "size_z"});
    if (!rules.Check("types", wrong.empty(), [&] { return where + ": " + wrong; })) continue;
    const double d = m["diameter"].get<double>();
    const bool positive = std::isfinite(d) && d > 0 && m["size_x"].get<double>() > 0 && m["size_y"].get<double>() > 0 && m["size_z"].get<double>() > 0;
    rules.Check("models", positive, [&] {
      return where + ": diameter " + m["diameter"].dump() + " and sizes " + m["size_x"].dump() + ", " + m["size_y"].dump() + ", " + m["size_z"].dump() +
             " must be > 0 mm";
    });
  }
  // Every frame's entries: numbers where BOP's format has numbers.
  bool typed = true;
  for (const auto& item : cameras.items()) {
    const std::string key = item.key();
    const ojson& cam = item.value();
    const std::string wrong = WrongTypes(cam, {}, {{"cam_K", 9}}, {"depth_scale"});
    typed = rules.Check("types", wrong.empty(), [&] { return "scene_camera.json: frame " + key + ": " + wrong; }) && typed;
    if (!wrong.empty()) continue;
    const double scale = cam["depth_scale"].get<double>();
    rules.Check("camera", std::isfinite(scale) && scale > 0,
                [&] { return "scene_camera.json: frame " + key + ": depth_scale " + cam["depth_scale"].dump() + " must be > 0 mm per unit"; });
    try {
      (void)std::stoi(key);
    } catch (const std::exception&) {
      typed = rules.Check("types", false, [&] { return "scene_camera.json: key '" + key + "' is not an image id"; }) && typed;
    }
  }
  for (const auto& entry : {std::pair<const char*, const ojson*>{"scene_gt.json", &gts}, {"scene_gt_info.json", &infos}}) {
    const char* file = entry.first;
    const bool gt = std::string(file) == "scene_gt.json";
    for (const auto& item : entry.second->items()) {
      const std::string key = item.key();
      const ojson& list = item.value();
      if (!rules.Check("types", list.is_array(), [&] { return std::string(file) + ": frame " + key + " is not a list of instances"; })) {
        typed = false;
        continue;
      }
      for (size_t g = 0; g < list.size(); ++g) {
        const std::string wrong = gt ? WrongTypes(list[g], {"obj_id"}, {{"cam_R_m2c", 9}, {"cam_t_m2c", 3}})
                                     : WrongTypes(list[g], {"px_count_all", "px_count_valid", "px_count_visib"}, {{"bbox_obj", 4}, {"bbox_visib", 4}}, {"visib_fract"});
        typed = rules.Check("types", wrong.empty(), [&] { return std::string(file) + ": frame " + key + " instance " + std::to_string(g) + ": " + wrong; }) && typed;
        if (gt && wrong.empty()) {
          const double z = list[g]["cam_t_m2c"][2].get<double>();
          rules.Check("poses", z > 0, [&] {
            return "scene_gt.json: frame " + key + " instance " + std::to_string(g) + ": cam_t_m2c z = " + ExactNumber(z) + " mm puts the object behind the camera";
          });
        }
      }
    }
  }
  if (!typed) return finish();
  // Objects: the catalogue's, each with its model.
  const ObjectCatalogue& catalogue = ObjectCatalogue::Default();
  std::map<int, PlyModel> models;
  for (const auto& item : objects.items()) {
    const std::string key = item.key();
    const ojson o = item.value();
    int id = -1;
    try {
      id = std::stoi(key);
    } catch (const std::exception&) {
      rules.Check("ids", false, [&] { return "objects.json: key '" + key + "' is not an obj_id"; });
      continue;
    }
    const CatalogueEntry* e = nullptr;
    for (const CatalogueEntry& c : catalogue.objects) {
      if (c.id == id) e = &c;
    }
    rules.Check("ids", e && o.value("name", "") == e->name() && o.value("body", "") == e->body &&
                           std::abs(o.value("scale", 0.0) - e->scale) < 1e-9 && models_info.contains(key),
                [&] { return "objects.json: obj_id " + key + " " + o.dump() + " is not the catalogue's " + (e ? e->name() : "(none)") + " or lacks models_info"; });
    try {
      models[id] = ReadPlyModel((root / "models" / ModelFileName(id)).string());
      rules.Check("layout", true, nullptr);
    } catch (const std::exception& ex) {
      const std::string what = ex.what();
      rules.Check("layout", false, [&] { return what; });
    }
  }
  report.objects = static_cast<int>(objects.size());
  const int frames = request.value("frames", -1), width = camera_file.value("width", 0), height = camera_file.value("height", 0);
  rules.Check("layout", static_cast<int>(cameras.size()) == frames && static_cast<int>(gts.size()) == frames && static_cast<int>(infos.size()) == frames,
              [&] { return "the scene files hold " + std::to_string(cameras.size()) + "/" + std::to_string(gts.size()) + "/" +
                           std::to_string(infos.size()) + " frames, dataset.json " + std::to_string(frames); });
  sim::CameraIntrinsics K;
  K.fx = camera_file.value("fx", 0.0), K.fy = camera_file.value("fy", 0.0), K.cx = camera_file.value("cx", 0.0), K.cy = camera_file.value("cy", 0.0);
  for (const auto& [key, cam] : cameras.items()) {
    ++report.frames;
    const std::string name = BopFrameName(std::stoi(key)), where = "frame " + key;
    const cv::Mat rgb = ReadOrEmpty(scene / "rgb" / (name + ".png"), cv::IMREAD_COLOR);
    const cv::Mat depth = ReadOrEmpty(scene / "depth" / (name + ".png"), cv::IMREAD_UNCHANGED);
    if (!rules.Check("layout", !rgb.empty() && depth.type() == CV_16UC1 && depth.size() == rgb.size(),
                     [&] { return where + ": rgb/depth missing, unreadable, of other sizes or depth not 16-bit"; })) {
      continue;
    }
    const ojson& k = cam.at("cam_K");
    rules.Check("camera", rgb.cols == width && rgb.rows == height && k.size() == 9 && std::abs(k[0].get<double>() - K.fx) < 1e-9 &&
                              std::abs(k[4].get<double>() - K.fy) < 1e-9 && std::abs(k[2].get<double>() - K.cx) < 1e-9 &&
                              std::abs(k[5].get<double>() - K.cy) < 1e-9,
                [&] { return where + ": cam_K " + k.dump() + " or size " + std::to_string(rgb.cols) + "x" + std::to_string(rgb.rows) + " differs from camera.json"; });
    const double depth_scale = cam.value("depth_scale", 1.0);
    if (!gts.contains(key) || !infos.contains(key) || gts[key].size() != infos[key].size()) {
      rules.Check("layout", false, [&] { return where + ": scene_gt and scene_gt_info differ in their instances"; });
      continue;
    }
    for (size_t g = 0; g < gts[key].size(); ++g) {
      ++report.instances;
      const ojson& gt = gts[key][g];
      const ojson& info = infos[key][g];
      const std::string inst = where + " instance " + std::to_string(g);
      const int id = gt.value("obj_id", -1);
      rules.Check("ids", objects.contains(std::to_string(id)), [&] { return inst + ": obj_id " + std::to_string(id) + " is not in objects.json"; });
      const std::string mask_name = BopMaskName(std::stoi(key), static_cast<int>(g));
      const cv::Mat mask = ReadOrEmpty(scene / "mask" / mask_name, cv::IMREAD_UNCHANGED);
      const cv::Mat visib = ReadOrEmpty(scene / "mask_visib" / mask_name, cv::IMREAD_UNCHANGED);
      if (!rules.Check("layout", !mask.empty() && !visib.empty(), [&] { return inst + ": mask/ or mask_visib/" + mask_name + " missing"; })) continue;
      const bool binary = mask.type() == CV_8UC1 && visib.type() == CV_8UC1 && mask.size() == rgb.size() && visib.size() == rgb.size() &&
                          cv::countNonZero((mask != 0) & (mask != 255)) == 0 && cv::countNonZero((visib != 0) & (visib != 255)) == 0;
      if (!rules.Check("masks", binary, [&] { return inst + ": a mask is not 8-bit 0/255 of the image's size"; })) continue;
      const int outside = cv::countNonZero(visib & ~mask);
      rules.Check("masks", outside == 0, [&] { return inst + ": " + std::to_string(outside) + " visible pixels outside the silhouette"; });
      const int all = info.value("px_count_all", -1), valid = info.value("px_count_valid", -1), n_visib = info.value("px_count_visib", -1);
      const int in_mask = cv::countNonZero(mask), in_visib = cv::countNonZero(visib), with_depth = cv::countNonZero(mask & (depth > 0));
      const BopBox bbox_obj = BoxOf(info.value("bbox_obj", ojson())), bbox_visib = BoxOf(info.value("bbox_visib", ojson()));
      rules.Check("counts", n_visib == in_visib, [&] { return inst + ": px_count_visib " + std::to_string(n_visib) + ", mask_visib " + std::to_string(in_visib); });
      rules.Check("counts", valid == with_depth, [&] { return inst + ": px_count_valid " + std::to_string(valid) + ", mask with depth " + std::to_string(with_depth); });
      const bool whole = in_visib > 0 && Inside(bbox_obj, width, height);
      rules.Check("counts", whole ? all == in_mask : all >= in_mask,
                  [&] { return inst + ": px_count_all " + std::to_string(all) + ", mask " + std::to_string(in_mask); });
      const double fract = info.value("visib_fract", -1.0);
      rules.Check("visib_fract", all > 0 && std::abs(fract - static_cast<double>(n_visib) / all) < 1e-9,
                  [&] { return inst + ": visib_fract " + std::to_string(fract) + " is not " + std::to_string(n_visib) + " / " + std::to_string(all); });
      rules.Check("boxes", bbox_visib == MaskBox(visib), [&] { return inst + ": bbox_visib " + BoxText(bbox_visib) + ", mask_visib's " + BoxText(MaskBox(visib)); });
      if (in_visib == 0) {
        rules.Check("boxes", bbox_obj == BopBox{-1, -1, -1, -1}, [&] { return inst + ": nothing visible but bbox_obj " + BoxText(bbox_obj); });
      } else {
        const BopBox of_mask = MaskBox(mask);
        rules.Check("boxes", whole ? bbox_obj == of_mask : Contains(bbox_obj, of_mask),
                    [&] { return inst + ": bbox_obj " + BoxText(bbox_obj) + ", mask's " + BoxText(of_mask); });
      }
      // The model posed by scene_gt against the mask and the depth.
      if (!models.count(id)) continue;
      Eigen::Isometry3d X_CM_mm;
      try {
        X_CM_mm = ParseBopPose(gt.at("cam_R_m2c"), gt.at("cam_t_m2c"), inst);
        X_CM_mm.translation() *= 1000;
      } catch (const std::exception& e) {
        const std::string what = e.what();
        rules.Check("layout", false, [&] { return what; });
        continue;
      }
      cv::Mat zbuf;
      const double on_mask = ProjectModel(models[id], X_CM_mm, K, mask, zbuf);
      rules.Check("model_mask", on_mask >= o.min_agreement, [&] {
        return inst + " (obj " + std::to_string(id) + "): " + std::to_string(100 * on_mask) + "% of the model's points on its mask";
      });
      long long compared = 0, agree = 0;
      double worst = 0;
      for (int r = 0; r < depth.rows; ++r) {
        const unsigned short* d = depth.ptr<unsigned short>(r);
        const unsigned char* v = visib.ptr<unsigned char>(r);
        const float* z = zbuf.ptr<float>(r);
        for (int c = 0; c < depth.cols; ++c) {
          if (!v[c] || !d[c] || z[c] == 0) continue;
          const double measured = d[c] * depth_scale, error = std::abs(measured - z[c]);
          ++compared;
          agree += error <= o.depth_tolerance_mm + o.depth_tolerance_rel * measured;
          worst = std::max(worst, error);
        }
      }
      if (compared > 0) {
        const double share = static_cast<double>(agree) / compared;
        rules.Check("model_depth", share >= o.min_agreement, [&] {
          return inst + " (obj " + std::to_string(id) + "): " + std::to_string(100 * share) + "% of " + std::to_string(compared) +
                 " visible pixels within tolerance of the model (worst " + std::to_string(worst) + " mm)";
        });
      }
    }
  }
  if (request.value("split", "") == "test") {
    const ojson targets = ReadJson(rules, root / "test_targets_bop19.json");
    if (!targets.is_null()) {
      rules.Check("test_targets", targets == TestTargets(gts, infos), [&] { return std::string("test_targets_bop19.json is not the instances >= 10% visible"); });
    }
  }
  return finish();
}

}  // namespace seeksim::scenarios

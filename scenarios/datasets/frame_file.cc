#include "scenarios/datasets/frame_file.h"

#include "scenarios/datasets/bop_dataset.h"
#include "scenarios/datasets/bop_reader.h"
#include "scenarios/datasets/frame_readers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "sim/check.h"
#include "sim/files.h"
#include "sim/image_file.h"
#include "sim/json_fields.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

namespace frame_readers {

// The intrinsics for a PNG frame at `frame_path`: --K, --intrinsics, or a file beside it.
IntrinsicsFile FindIntrinsics(const FrameFileOptions& o, const fs::path& frame_path) {
  if (o.K) {
    IntrinsicsFile in;
    in.K = *o.K;
    in.source = "--K";
    CheckIntrinsics(in.K, "--K");
    return in;
  }
  if (!o.intrinsics.empty()) return ReadIntrinsicsFile(o.intrinsics);
  // Beside the frame, or beside its folder where that is a sequence's rgb/ or depth/.
  std::vector<fs::path> dirs = {frame_path.parent_path()};
  const std::string folder = frame_path.parent_path().filename().string();
  if (folder == "rgb" || folder == "depth") dirs.push_back(frame_path.parent_path().parent_path());
  for (const fs::path& dir : dirs) {
    for (const char* name : {"intrinsics.xml", "camera.json"}) {
      const fs::path p = (dir.empty() ? fs::path(".") : dir) / name;
      if (fs::is_regular_file(p)) return ReadIntrinsicsFile(p.string());
    }
  }
  SEEKSIM_THROW(frame_path.string() << ": no intrinsics (no intrinsics.xml or camera.json beside it); give --K fx,fy,cx,cy "
                                       "or --intrinsics FILE");
}

sim::CameraIntrinsics MakeIntrinsics(const std::array<double, 4>& K, cv::Size size) {
  sim::CameraIntrinsics in;
  in.width = size.width;
  in.height = size.height;
  in.fx = K[0];
  in.fy = K[1];
  in.cx = K[2];
  in.cy = K[3];
  return in;
}

std::string KText(const std::array<double, 4>& K) {
  std::ostringstream os;
  os.precision(6);
  os << "fx " << K[0] << " fy " << K[1] << " cx " << K[2] << " cy " << K[3];
  return os.str();
}

}  // namespace frame_readers

namespace {

using frame_readers::FindIntrinsics;
using frame_readers::KText;
using frame_readers::MakeIntrinsics;


// Beyond this median depth a frame is not an RGB-D sensor's (their ranges end before 20 m): the
// depth scale is wrong.
constexpr double kMaxMedianDepthM = 50;

// Depth in metres from a 16-bit depth PNG at `units_per_m`, which `scale_source` gave.
cv::Mat DepthFromPng(const std::string& path, double units_per_m, const std::string& scale_source) {
  CheckDepthScale(units_per_m, scale_source);
  const cv::Mat raw = sim::ReadImageFile(path, cv::IMREAD_UNCHANGED, "depth image");
  SEEKSIM_THROW_UNLESS(raw.type() == CV_16UC1, path << ": a depth image must be 16-bit single-channel, this one has "
                                                    << raw.channels() << " channel(s) of " << 8 * raw.elemSize1() << " bits");
  cv::Mat depth(raw.size(), CV_32FC1);
  for (int r = 0; r < raw.rows; ++r) {
    const unsigned short* d = raw.ptr<unsigned short>(r);
    float* z = depth.ptr<float>(r);
    for (int c = 0; c < raw.cols; ++c) z[c] = d[c] == 0 ? NAN : static_cast<float>(d[c] / units_per_m);
  }
  std::vector<unsigned short> valid;
  for (int r = 0; r < raw.rows; r += 4) {
    for (int c = 0; c < raw.cols; c += 4) {
      if (raw.at<unsigned short>(r, c) != 0) valid.push_back(raw.at<unsigned short>(r, c));
    }
  }
  if (!valid.empty()) {
    std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
    const double median_m = valid[valid.size() / 2] / units_per_m;
    SEEKSIM_THROW_UNLESS(median_m <= kMaxMedianDepthM, path << ": at " << ExactNumber(units_per_m) << " depth units per metre (" << scale_source
                                                            << ") the median depth is " << ExactNumber(median_m) << " m, beyond any RGB-D sensor's "
                                                            << ExactNumber(kMaxMedianDepthM) << " m; is the depth scale right?");
  }
  return depth;
}

// An 8-bit image as OpenCV decodes it unchanged (grey, BGR or BGRA), as RGB.
cv::Mat RgbOf(const cv::Mat& decoded) {
  cv::Mat rgb;
  const int code = decoded.channels() == 1 ? cv::COLOR_GRAY2RGB : decoded.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB;
  cv::cvtColor(decoded, rgb, code);
  return rgb;
}

cv::Mat ColourFromPng(const std::string& path) {
  return RgbOf(sim::ReadImageFile(path, cv::IMREAD_COLOR, "colour image"));
}

// The depth PNG beside a colour PNG: X_rgb.png -> X_depth.png / X_depth_mm.png; rgb/T.png of a TUM
// sequence -> the depth file associations.txt pairs with it.
std::string DepthBeside(const fs::path& colour) {
  const std::string stem = colour.stem().string();
  const std::string suffix = "_rgb";
  if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string base = stem.substr(0, stem.size() - suffix.size());
    for (const char* tail : {"_depth.png", "_depth_mm.png"}) {
      const fs::path p = colour.parent_path() / (base + tail);
      if (fs::is_regular_file(p)) return p.string();
    }
  }
  const fs::path associations = colour.parent_path().parent_path() / "associations.txt";
  if (fs::is_regular_file(associations)) {
    std::istringstream in(sim::ReadTextFile(associations.string(), "associations file"));
    const std::string rgb_name = colour.parent_path().filename().string() + "/" + colour.filename().string();
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string t1, rgb, t2, depth;
      if ((fields >> t1 >> rgb >> t2 >> depth) && rgb == rgb_name) return (colour.parent_path().parent_path() / depth).string();
    }
  }
  return "";
}

CapturedFrame ReadPngFrame(const FrameFileOptions& o) {
  const cv::Mat probe = sim::ReadImageFile(o.path, cv::IMREAD_UNCHANGED, "frame image");
  CapturedFrame out;
  std::string depth_path, colour_path;
  if (probe.type() == CV_16UC1) {  // depth only
    SEEKSIM_THROW_UNLESS(o.depth.empty(), o.path << ": is a 16-bit depth image; give the colour image as --frame beside --depth");
    depth_path = o.path;
    out.has_colour = false;
  } else {
    SEEKSIM_THROW_UNLESS(probe.depth() == CV_8U && (probe.channels() == 3 || probe.channels() == 4 || probe.channels() == 1),
                         o.path << ": a colour image must be 8-bit grey, RGB or RGBA");
    colour_path = o.path;
    depth_path = o.depth.empty() ? DepthBeside(o.path) : o.depth;
    SEEKSIM_THROW_UNLESS(!depth_path.empty(), o.path << ": no depth image found beside it (X_rgb.png beside X_depth.png or "
                                                        "X_depth_mm.png, or a TUM associations.txt); give --depth FILE");
  }
  const IntrinsicsFile in = FindIntrinsics(o, depth_path);
  const double units = o.depth_scale > 0 ? o.depth_scale : in.units_per_m.value_or(1000.0);
  const std::string scale_source = o.depth_scale > 0 ? "--depth-scale" : in.units_per_m ? in.source : "the default, millimetres";
  out.frame.depth = DepthFromPng(depth_path, units, scale_source);
  if (out.has_colour) {
    out.frame.rgb = RgbOf(probe);  // the image read above, read once
    SEEKSIM_THROW_UNLESS(out.frame.rgb.size() == out.frame.depth.size(),
                         colour_path << " is " << out.frame.rgb.cols << "x" << out.frame.rgb.rows << " but " << depth_path << " is "
                                     << out.frame.depth.cols << "x" << out.frame.depth.rows << "; they must be the same size");
  } else {
    out.frame.rgb = cv::Mat(out.frame.depth.size(), CV_8UC3, cv::Scalar(128, 128, 128));
  }
  out.frame.intrinsics = MakeIntrinsics(in.K, out.frame.depth.size());
  out.frame.intrinsics.distortion = in.distortion;
  if (in.X_BC) {
    out.frame.X_BC = *in.X_BC;
    out.has_pose = true;
  }
  std::ostringstream d;
  d << (out.has_colour ? "colour " + colour_path + " + depth " : "depth-only ") << depth_path << " (" << units
    << " units/m), " << KText(in.K) << " from " << in.source;
  out.description = d.str();
  return out;
}

// The first existing image of a BOP scene's folder `sub` for image `id` (.png, .jpg, .tif).
std::string BopImage(const fs::path& scene, const char* sub, int id) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d", id);
  for (const char* ext : {".png", ".jpg", ".tif"}) {
    const fs::path p = scene / sub / (std::string(name) + ext);
    if (fs::is_regular_file(p)) return p.string();
  }
  return "";
}

CapturedFrame ReadBopScene(const FrameFileOptions& o, fs::path scene) {
  if (fs::is_regular_file(scene / "dataset.json")) {  // a seeksim dataset: its one scene
    scene = BopWriter::SceneDir(scene.string(), json::ReadOrderedFile((scene / "dataset.json").string()));
  }
  const std::string camera_file = (scene / "scene_camera.json").string();
  const nlohmann::json cameras = json::ReadFile(camera_file, "BOP scene camera file");
  SEEKSIM_THROW_UNLESS(cameras.is_object() && !cameras.empty(), camera_file << ": must be a JSON object of image ids");
  int id = o.image;
  if (id < 0) {
    id = INT32_MAX;
    for (const auto& [key, value] : cameras.items()) {
      try {
        id = std::min(id, std::stoi(key));
      } catch (const std::exception&) {
        SEEKSIM_THROW(camera_file << ": key '" << key << "' is not an image id");
      }
    }
  }
  const std::string key = std::to_string(id), where = camera_file + ": image " + key;
  SEEKSIM_THROW_UNLESS(cameras.contains(key), camera_file << ": no image " << key);
  const nlohmann::json& cam = cameras[key];
  SEEKSIM_THROW_UNLESS(cam.is_object(), where << ": must be a JSON object");
  const nlohmann::json& Kj = json::Array(cam, "cam_K", 9, where);
  const std::array<double, 4> K = {json::NumberIn(Kj[0], -1e6, 1e6, where + ": cam_K"), json::NumberIn(Kj[4], -1e6, 1e6, where + ": cam_K"),
                                   json::NumberIn(Kj[2], -1e6, 1e6, where + ": cam_K"), json::NumberIn(Kj[5], -1e6, 1e6, where + ": cam_K")};
  CheckIntrinsics(K, where);
  const double mm_per_unit = json::NumberOr(cam, "depth_scale", 1.0, 1e-9, 1e9, where);
  const std::string depth = BopImage(scene, "depth", id);
  SEEKSIM_THROW_UNLESS(!depth.empty(), scene.string() << ": no depth image for image " << key << " in depth/");
  std::string colour = BopImage(scene, "rgb", id);
  if (colour.empty()) colour = BopImage(scene, "gray", id);
  CapturedFrame out;
  out.frame.depth = DepthFromPng(depth, o.depth_scale > 0 ? o.depth_scale : 1000.0 / mm_per_unit,
                                 o.depth_scale > 0 ? "--depth-scale" : where + ": depth_scale " + ExactNumber(mm_per_unit) + " mm per unit");
  out.has_colour = !colour.empty();
  if (out.has_colour) {
    out.frame.rgb = ColourFromPng(colour);
    SEEKSIM_THROW_UNLESS(out.frame.rgb.size() == out.frame.depth.size(), colour << " and " << depth << " differ in size");
  } else {
    out.frame.rgb = cv::Mat(out.frame.depth.size(), CV_8UC3, cv::Scalar(128, 128, 128));
  }
  out.frame.intrinsics = MakeIntrinsics(K, out.frame.depth.size());
  if (cam.contains("cam_R_w2c")) {
    out.frame.X_BC = ParseBopPose(cam.at("cam_R_w2c"), json::Field(cam, "cam_t_w2c", where), where).inverse();
    out.has_pose = true;
  }
  out.description = "BOP scene " + scene.string() + ", image " + key + " (" + (colour.empty() ? "depth only" : colour) + "), " +
                    KText(K) + " from scene_camera.json" + (out.has_pose ? ", camera pose from cam_R_w2c" : "");
  return out;
}

// A seeksim frame folder: rgb.png, depth.png, camera.json (K, X_BC).
CapturedFrame ReadSeeksimFrame(const FrameFileOptions& o, const fs::path& dir) {
  FrameFileOptions png = o;
  png.path = (dir / "rgb.png").string();
  png.depth = (dir / "depth.png").string();
  if (!png.K && png.intrinsics.empty()) png.intrinsics = (dir / "camera.json").string();
  CapturedFrame out = ReadPngFrame(png);
  out.description = "seeksim frame " + dir.string() + ": " + out.description;
  return out;
}

}  // namespace

void FrameFileOptions::Validate() const {
  SEEKSIM_THROW_UNLESS(!path.empty(), "--frame: no frame file given");
  SEEKSIM_THROW_UNLESS(std::isfinite(depth_scale) && depth_scale >= 0,
                       "--depth-scale must be > 0 depth units per metre, got " << ExactNumber(depth_scale));
  if (depth_scale > 0) CheckDepthScale(depth_scale, "--depth-scale");
  if (K) CheckIntrinsics(*K, "--K");
}

CapturedFrame ReadFrameFile(const FrameFileOptions& o) {
  o.Validate();
  const fs::path path(o.path);
  SEEKSIM_THROW_UNLESS(fs::exists(path), o.path << ": no such file or folder");
  CapturedFrame out;
  if (fs::is_directory(path)) {
    if (fs::is_regular_file(path / "camera.json") && fs::is_regular_file(path / "rgb.png")) {
      out = ReadSeeksimFrame(o, path);
    } else if (fs::is_regular_file(path / "scene_camera.json") || fs::is_regular_file(path / "dataset.json")) {
      out = ReadBopScene(o, path);
    } else {
      SEEKSIM_THROW(o.path << ": a folder must be a BOP scene (scene_camera.json) or a seeksim frame (camera.json, rgb.png)");
    }
  } else {
    const std::string ext = path.extension().string();
    if (ext == ".pcd") {
      out = frame_readers::ReadPcdFrame(o);
    } else if (ext == ".png") {
      out = ReadPngFrame(o);
    } else {
      SEEKSIM_THROW(o.path << ": unknown frame file type '" << ext << "' (use .pcd, .png or a folder)");
    }
  }
  const cv::Mat& z = out.frame.depth;
  SEEKSIM_THROW_UNLESS(!z.empty() && z.cols > 1 && z.rows > 1, o.path << ": the frame is empty");
  SEEKSIM_THROW_UNLESS(cv::countNonZero(z == z) > 0, o.path << ": the frame has no valid depth");
  return out;
}

detector::graph::SegmentationOptions CapturedFrameSegmentation() {
  detector::graph::SegmentationOptions o;
  o.max_curvature = 0.03;
  o.merge_angle_deg = 5;
  o.split_remainder = true;
  return o;
}

}  // namespace seeksim::scenarios

#include "scenarios/datasets/camera_files.h"

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>

#include "sim/check.h"
#include "sim/files.h"
#include "sim/json_fields.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

namespace {

// PCL's intrinsics.xml (<rgb><focal_length_x>..</rgb><depth>..<z_multiplication_factor>..</depth>).
IntrinsicsFile ReadPclIntrinsicsXml(const std::string& path) {
  const std::string text = sim::ReadTextFile(path, "intrinsics file");
  auto section = [&](const std::string& name) -> std::string {
    std::smatch m;
    const std::regex re("<" + name + ">([\\s\\S]*?)</" + name + ">");
    return std::regex_search(text, m, re) ? m[1].str() : "";
  };
  auto number = [&](const std::string& block, const std::string& tag) -> std::optional<double> {
    std::smatch m;
    const std::regex re("<" + tag + ">\\s*([-+0-9.eE]+)\\s*</" + tag + ">");
    if (!std::regex_search(block, m, re)) return std::nullopt;
    try {
      return std::stod(m[1].str());
    } catch (const std::exception&) {  // "+", "e", or beyond a double's range
      return std::nullopt;
    }
  };
  std::string rgb = section("rgb");
  if (rgb.empty()) rgb = section("depth");
  SEEKSIM_THROW_UNLESS(!rgb.empty(), path << ": no <rgb> or <depth> section of intrinsics");
  IntrinsicsFile in;
  const char* tags[4] = {"focal_length_x", "focal_length_y", "principal_point_x", "principal_point_y"};
  for (int i = 0; i < 4; ++i) {
    const std::optional<double> v = number(rgb, tags[i]);
    SEEKSIM_THROW_UNLESS(v.has_value(), path << ": field '" << tags[i] << "' is missing or not a number");
    in.K[i] = *v;
  }
  if (const std::optional<double> f = number(section("depth"), "z_multiplication_factor")) {
    SEEKSIM_THROW_UNLESS(std::isfinite(*f) && *f > 0, path << ": field 'z_multiplication_factor' must be > 0, got " << ExactNumber(*f));
    in.units_per_m = 1.0 / *f;
    CheckDepthScale(*in.units_per_m, path + ": field 'z_multiplication_factor' = " + ExactNumber(*f) + " m per unit");
  }
  in.source = path;
  CheckIntrinsics(in.K, path);
  return in;
}

Eigen::Isometry3d RowsPose(const nlohmann::json& rows, const std::string& where) {
  SEEKSIM_THROW_UNLESS(rows.is_array() && rows.size() == 4, where << ": field 'X_BC' must be 4 rows of 4 numbers");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    SEEKSIM_THROW_UNLESS(rows[r].is_array() && rows[r].size() == 4, where << ": field 'X_BC' must be 4 rows of 4 numbers");
    for (int c = 0; c < 4; ++c) m(r, c) = json::NumberIn(rows[r][c], -1e6, 1e6, where + ": X_BC entry");
  }
  Eigen::Isometry3d X;
  X.matrix() = m;
  SEEKSIM_THROW_UNLESS((X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-4 && X.linear().determinant() > 0,
                       where << ": field 'X_BC' is not a rigid transform (its rotation is not orthonormal with determinant 1)");
  SEEKSIM_THROW_UNLESS(std::abs(m(3, 0)) + std::abs(m(3, 1)) + std::abs(m(3, 2)) + std::abs(m(3, 3) - 1) < 1e-9,
                       where << ": field 'X_BC' row 4 is [" << ExactNumber(m(3, 0)) << ", " << ExactNumber(m(3, 1)) << ", " << ExactNumber(m(3, 2))
                             << ", " << ExactNumber(m(3, 3)) << "]; a rigid transform's is [0, 0, 0, 1]");
  return X;
}

// A JSON or YAML intrinsics file: a seeksim camera.json (K rows, X_BC), or a map with fx, fy, cx, cy and
// optionally depth_scale in millimetres per depth unit (BOP's camera.json).
IntrinsicsFile ReadIntrinsicsMap(const std::string& path) {
  IntrinsicsFile in;
  in.source = path;
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    const YAML::Node map = yaml::LoadFile(path);
    yaml::CheckKeys(map, {"fx", "fy", "cx", "cy", "depth_scale", "width", "height"}, path);
    const char* keys[4] = {"fx", "fy", "cx", "cy"};
    for (int i = 0; i < 4; ++i) in.K[i] = yaml::NumberIn(map, keys[i], -1e6, 1e6, path);
    if (map["depth_scale"]) {
      const double mm = yaml::NumberIn(map, "depth_scale", 1e-9, 1e9, path);
      in.units_per_m = 1000.0 / mm;
      CheckDepthScale(*in.units_per_m, path + ": field 'depth_scale' = " + ExactNumber(mm) + " mm per unit");
    }
  } else {
    const nlohmann::json j = json::ReadFile(path, "intrinsics file");
    SEEKSIM_THROW_UNLESS(j.is_object(), path << ": must be a JSON object");
    if (j.contains("K")) {  // seeksim camera.json
      const nlohmann::json& K = j["K"];
      SEEKSIM_THROW_UNLESS(K.is_array() && K.size() == 3 && K[0].is_array() && K[0].size() == 3 && K[1].is_array() &&
                               K[1].size() == 3,
                           path << ": field 'K' must be 3 rows of 3 numbers");
      in.K = {json::NumberIn(K[0][0], -1e6, 1e6, path + ": K"), json::NumberIn(K[1][1], -1e6, 1e6, path + ": K"),
              json::NumberIn(K[0][2], -1e6, 1e6, path + ": K"), json::NumberIn(K[1][2], -1e6, 1e6, path + ": K")};
      if (j.contains("X_BC")) in.X_BC = RowsPose(j["X_BC"], path);
      if (j.contains("distortion")) {
        const nlohmann::json& d = j["distortion"];
        SEEKSIM_THROW_UNLESS(d.is_array() && d.size() == 5, path << ": field 'distortion' must be 5 numbers (k1, k2, p1, p2, k3)");
        const std::string what = path + ": distortion";
        in.distortion = {json::NumberIn(d[0], -1, 1, what), json::NumberIn(d[1], -1, 1, what), json::NumberIn(d[2], -0.1, 0.1, what),
                         json::NumberIn(d[3], -0.1, 0.1, what), json::NumberIn(d[4], -1, 1, what)};
      }
      in.units_per_m = 1000.0;  // seeksim depth PNGs are millimetres
    } else {
      const char* keys[4] = {"fx", "fy", "cx", "cy"};
      for (int i = 0; i < 4; ++i) in.K[i] = json::NumberIn(j, keys[i], -1e6, 1e6, path);
      if (j.contains("depth_scale")) {
        const double mm = json::NumberAbove(j, "depth_scale", 0, 1e9, path);
        in.units_per_m = 1000.0 / mm;
        CheckDepthScale(*in.units_per_m, path + ": field 'depth_scale' = " + ExactNumber(mm) + " mm per unit");
      }
    }
  }
  CheckIntrinsics(in.K, path);
  return in;
}

}  // namespace

void CheckIntrinsics(const std::array<double, 4>& K, const std::string& where) {
  for (double v : K) SEEKSIM_THROW_UNLESS(std::isfinite(v), where << ": intrinsics must be finite, got " << ExactNumber(v));
  SEEKSIM_THROW_UNLESS(K[0] > 0 && K[1] > 0, where << ": focal lengths must be > 0, got fx " << ExactNumber(K[0]) << ", fy " << ExactNumber(K[1]));
  const char* names[4] = {"fx", "fy", "cx", "cy"};
  for (int i = 0; i < 4; ++i) {
    SEEKSIM_THROW_UNLESS(std::abs(K[i]) <= kMaxIntrinsicsPx, where << ": " << names[i] << " = " << ExactNumber(K[i]) << " is beyond "
                                                                   << ExactNumber(kMaxIntrinsicsPx) << " px, the limit of a camera's intrinsics");
  }
}

void CheckDepthScale(double units_per_m, const std::string& where) {
  SEEKSIM_THROW_UNLESS(std::isfinite(units_per_m) && units_per_m >= kMinDepthUnitsPerM && units_per_m <= kMaxDepthUnitsPerM,
                       where << ": a depth scale of " << ExactNumber(units_per_m) << " depth units per metre is outside ["
                             << ExactNumber(kMinDepthUnitsPerM) << ", " << ExactNumber(kMaxDepthUnitsPerM)
                             << "] (1000 for millimetres, 5000 for TUM, 8000 for the SR305)");
}

IntrinsicsFile ReadIntrinsicsFile(const std::string& path) {
  sim::CheckInputFile(path, "intrinsics file");
  return fs::path(path).extension() == ".xml" ? ReadPclIntrinsicsXml(path) : ReadIntrinsicsMap(path);
}

Eigen::Isometry3d ReadCameraPose(const std::string& path) {
  const nlohmann::json j = json::ReadFile(path, "camera pose file");
  SEEKSIM_THROW_UNLESS(j.is_object() && j.contains("X_BC"), path << ": a camera pose file must be a JSON object with field 'X_BC'");
  return RowsPose(j["X_BC"], path);
}

std::array<double, 4> ParseIntrinsicsList(const std::string& text) {
  std::array<double, 4> K{};
  std::istringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    SEEKSIM_THROW_UNLESS(used > 0 && used == item.size() && n < 4, "--K '" << text << "': give four numbers fx,fy,cx,cy");
    K[n++] = v;
  }
  SEEKSIM_THROW_UNLESS(n == 4, "--K '" << text << "': give four numbers fx,fy,cx,cy");
  CheckIntrinsics(K, "--K '" + text + "'");
  return K;
}

}  // namespace seeksim::scenarios

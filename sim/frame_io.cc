#include "sim/frame_io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"
#include "sim/point_cloud.h"

namespace seeksim::sim {
namespace fs = std::filesystem;

cv::Mat DepthToMillimetres(const cv::Mat& depth) {
  SEEKSIM_THROW_UNLESS(depth.type() == CV_32FC1 && !depth.empty(), "depth image must be non-empty float32");
  cv::Mat mm(depth.size(), CV_16UC1);
  for (int r = 0; r < depth.rows; ++r) {
    const float* z = depth.ptr<float>(r);
    uint16_t* out = mm.ptr<uint16_t>(r);
    for (int c = 0; c < depth.cols; ++c) {
      const double v = std::isfinite(z[c]) ? std::round(z[c] * 1000.0) : 0.0;
      out[c] = (v > 0 && v <= 65535) ? static_cast<uint16_t>(v) : 0;
    }
  }
  return mm;
}

cv::Mat LabelsToPng16(const cv::Mat& geom_labels) {
  SEEKSIM_THROW_UNLESS(geom_labels.type() == CV_32SC1 && !geom_labels.empty(),
                       "label image must be non-empty int32");
  cv::Mat out(geom_labels.size(), CV_16UC1);
  for (int r = 0; r < geom_labels.rows; ++r) {
    const int* g = geom_labels.ptr<int>(r);
    uint16_t* o = out.ptr<uint16_t>(r);
    for (int c = 0; c < geom_labels.cols; ++c) {
      SEEKSIM_THROW_UNLESS(g[c] >= -1 && g[c] < 65535, "geom label " << g[c] << " does not fit 16 bits");
      o[c] = static_cast<uint16_t>(g[c] + 1);
    }
  }
  return out;
}

nlohmann::json VectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json MatrixRowsJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json CameraJson(const RgbdFrame& frame, const nlohmann::json& metadata) {
  nlohmann::json j = metadata.is_object() ? metadata : nlohmann::json::object();
  j["schema_version"] = kCameraJsonSchemaVersion;
  j["camera"] = frame.camera;
  j["width"] = frame.width();
  j["height"] = frame.height();
  j["K"] = MatrixRowsJson(frame.intrinsics.K());
  j["distortion"] = frame.intrinsics.distortion.coefficients();  // OpenCV's k1, k2, p1, p2, k3
  j["X_BC"] = MatrixRowsJson(frame.X_BC.matrix());
  j["time_s"] = frame.time;
  j["depth_unit_m"] = 0.001;
  return j;
}

cv::Mat DepthPreview(const cv::Mat& depth) {
  SEEKSIM_THROW_UNLESS(depth.type() == CV_32FC1 && !depth.empty(), "depth image must be non-empty float32");
  const cv::Mat valid = depth == depth;
  double lo = 0, hi = 1;
  cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, valid);
  cv::Mat scaled;
  depth.convertTo(scaled, CV_8UC1, -255.0 / std::max(hi - lo, 1e-6), 255.0 * hi / std::max(hi - lo, 1e-6));
  cv::Mat colour;
  cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar::all(0), ~valid);
  return colour;
}

cv::Mat LabelPreview(const cv::Mat& geom_labels) {
  SEEKSIM_THROW_UNLESS(geom_labels.type() == CV_32SC1 && !geom_labels.empty(), "label image must be int32");
  cv::Mat colour(geom_labels.size(), CV_8UC3);
  for (int r = 0; r < geom_labels.rows; ++r) {
    const int* g = geom_labels.ptr<int>(r);
    cv::Vec3b* out = colour.ptr<cv::Vec3b>(r);
    for (int c = 0; c < geom_labels.cols; ++c) {
      // A fixed hash spreads neighbouring ids over the colour cube.
      const uint32_t h = static_cast<uint32_t>(g[c] + 1) * 2654435761u;
      out[c] = g[c] < 0 ? cv::Vec3b(0, 0, 0) : cv::Vec3b(64 + (h >> 8) % 192, 64 + (h >> 16) % 192, 64 + (h >> 24) % 192);
    }
  }
  return colour;
}

WrittenFrame WriteFrame(const RgbdFrame& frame, const std::string& directory,
                        const nlohmann::json& metadata, bool with_cloud) {
  SEEKSIM_THROW_UNLESS(!frame.rgb.empty() && !frame.depth.empty(),
                       "frame of camera '" << frame.camera << "' is empty");
  std::error_code ec;
  fs::create_directories(directory, ec);
  SEEKSIM_THROW_UNLESS(fs::is_directory(directory),
                       "cannot create output directory '" << directory << "': " << ec.message());
  const fs::path dir(directory);
  WrittenFrame out{(dir / "rgb.png").string(), (dir / "depth.png").string(),
                   (dir / "labels.png").string(), with_cloud ? (dir / "cloud.pcd").string() : "",
                   (dir / "camera.json").string()};
  cv::Mat bgr;
  cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
  WriteImageAtomically(bgr, out.rgb);
  WriteImageAtomically(DepthToMillimetres(frame.depth), out.depth);
  if (!frame.geom_labels.empty()) {
    WriteImageAtomically(LabelsToPng16(frame.geom_labels), out.labels);
  } else {
    out.labels.clear();
  }
  if (with_cloud) SavePcd(*CloudInBase(frame), out.cloud);
  WriteTextAtomically(CameraJson(frame, metadata).dump(2) + "\n", out.camera);
  return out;
}

}  // namespace seeksim::sim

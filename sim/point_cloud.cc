#include "sim/point_cloud.h"

#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <tbb/parallel_for.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>

#include "sim/check.h"
#include "sim/files.h"
#include "sim/pcd_file.h"
#include "sim/lens_distortion.h"
#include "sim/frame_io.h"

namespace seeksim::sim {
namespace {

void FillCloud(const SensorFrame& frame, const Eigen::Isometry3d& X, PointCloud& cloud) {
  // A distorted frame's cloud is organized on the pinhole grid of its K.
  if (frame.intrinsics.distortion.any()) return FillCloud(Undistorted(frame), X, cloud);
  SEEKSIM_THROW_UNLESS(!frame.depth.empty() && frame.depth.size == frame.rgb.size,
                       "frame of camera '" << frame.camera << "' has an empty or mismatched depth image");
  const CameraIntrinsics& k = frame.intrinsics;
  const int w = frame.depth.cols, h = frame.depth.rows;
  if (cloud.width != static_cast<unsigned>(w) || cloud.height != static_cast<unsigned>(h)) {
    cloud.resize(static_cast<unsigned>(w), static_cast<unsigned>(h));
  }
  cloud.is_dense = false;
  const Eigen::Matrix3f R = X.linear().cast<float>();
  const Eigen::Vector3f t = X.translation().cast<float>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inv_fx = static_cast<float>(1 / k.fx), inv_fy = static_cast<float>(1 / k.fy);
  const float cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
  tbb::parallel_for(0, h, [&](int v) {
    const float* z = frame.depth.ptr<float>(v);
    const unsigned char* rgb = frame.rgb.ptr<unsigned char>(v);
    pcl::PointXYZRGB* out = &cloud(0, v);
    for (int u = 0; u < w; ++u, ++out, rgb += 3) {
      out->r = rgb[0];
      out->g = rgb[1];
      out->b = rgb[2];
      if (!std::isfinite(z[u])) {
        out->x = out->y = out->z = nan;
        continue;
      }
      const Eigen::Vector3f p_C((u - cx) * z[u] * inv_fx, (v - cy) * z[u] * inv_fy, z[u]);
      out->getVector3fMap() = R * p_C + t;
    }
  });
}

}  // namespace

PointCloud::Ptr CloudInCamera(const SensorFrame& frame) {
  auto cloud = std::make_shared<PointCloud>();
  FillCloud(frame, Eigen::Isometry3d::Identity(), *cloud);
  return cloud;
}

PointCloud::Ptr CloudInBase(const SensorFrame& frame) {
  auto cloud = std::make_shared<PointCloud>();
  FillCloud(frame, frame.X_BC, *cloud);
  return cloud;
}

void CloudInBase(const SensorFrame& frame, PointCloud& cloud) { FillCloud(frame, frame.X_BC, cloud); }

void SavePcd(const PointCloud& cloud, const std::string& path, const std::string& tmp_dir) {
  const std::string tmp = OutputTemporaryPath(path, tmp_dir, ".tmp");
  bool written = false;
  std::string cause;
  try {
    written = pcl::io::savePCDFileBinary(tmp, cloud) == 0;
  } catch (const pcl::PCLException& e) {
    cause = e.detailedMessage();
  }
  if (!written) {  // a full disk is named as such, whatever PCL's own words were
    // PCL allocates the whole file first: a disk with less free than that is full for this cloud.
    const std::uintmax_t needed = cloud.size() * (4 * sizeof(float)) + 1024;
    const std::string disk = WriteFailureCause(std::filesystem::path(tmp).parent_path().string(), needed);
    if (cause.empty() || disk == std::strerror(ENOSPC)) cause = disk;
  }
  CommitTemporaryFile(tmp, path, written, cause);
}

void LoadPcd(const std::string& path, pcl::PCLPointCloud2& blob) {
  const std::string bytes = ReadTextFile(path, "point cloud");
  blob = DecodePcd(bytes, CheckPcdFile(bytes, path), path);
}

PointCloud::Ptr LoadPcd(const std::string& path) {
  pcl::PCLPointCloud2 blob;
  LoadPcd(path, blob);
  auto cloud = std::make_shared<PointCloud>();
  pcl::fromPCLPointCloud2(blob, *cloud);
  return cloud;
}

}  // namespace seeksim::sim

#pragma once
// Organized point clouds (width x height, NaN where depth is invalid) from an
// SensorFrame, in the camera optical frame or the robot base frame, and PCD I/O.
// This header, point_cloud.cc and pcd_file.h/.cc are the only sim/ files that include PCL.

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

#include "sim/rgbd_frame.h"

namespace seeksim::sim {

using PointCloud = pcl::PointCloud<pcl::PointXYZRGB>;

// Points p_C in the optical frame C (x right, y down, z forward), metres.
PointCloud::Ptr CloudInCamera(const SensorFrame& frame);
// Points p_B = X_BC * p_C in the base frame B (x forward, y left, z up).
PointCloud::Ptr CloudInBase(const SensorFrame& frame);
// The same into an existing cloud, reusing its storage when the size matches.
void CloudInBase(const SensorFrame& frame, PointCloud& cloud);

// Writes a binary PCD atomically (temporary name, then rename). Throws naming the path.
void SavePcd(const PointCloud& cloud, const std::string& path, const std::string& tmp_dir = "");
// Reads a PCD file (pcd_file.h: checked, then decoded). Throws seeksim::Error naming the file, field and value.
void LoadPcd(const std::string& path, pcl::PCLPointCloud2& blob);
PointCloud::Ptr LoadPcd(const std::string& path);

}  // namespace seeksim::sim

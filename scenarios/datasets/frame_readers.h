#pragma once
// The frame readers' shared parts (frame_file.h is the interface): the intrinsics a frame is read
// with, and the PCD reader, which alone includes PCL (pcd_frame.cc).

#include <array>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "scenarios/datasets/camera_files.h"
#include "scenarios/datasets/frame_file.h"
#include "sim/camera_model.h"

namespace seeksim::scenarios::frame_readers {

// The intrinsics for a frame at `frame_path`: --K, --intrinsics, or an intrinsics.xml or camera.json
// beside it (or beside its sequence's rgb/ or depth/ folder). Throws naming the frame when none is found.
IntrinsicsFile FindIntrinsics(const FrameFileOptions& options, const std::filesystem::path& frame_path);
// fx, fy, cx, cy for an image of `size`.
sim::CameraIntrinsics MakeIntrinsics(const std::array<double, 4>& K, cv::Size size);
// "fx .. fy .. cx .. cy ..", for descriptions.
std::string KText(const std::array<double, 4>& K);

// An organized PCD in the camera's optical frame (frame_file.h says what it takes).
CapturedFrame ReadPcdFrame(const FrameFileOptions& options);

}  // namespace seeksim::scenarios::frame_readers

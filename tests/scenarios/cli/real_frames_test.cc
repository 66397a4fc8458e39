// The detectors on real frames (../shared/real/, skipped where absent), through the CLI a user runs:
// seeksim segment / detect --frame / fit-noise with their --json figures.

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <set>
#include <nlohmann/json.hpp>

#include "sim/json_fields.h"
#include "tests/support/cli_run.h"
#include "tests/support/real_frames.h"

namespace seeksim::testing {
namespace {

// A real frame with the options it needs (intrinsics and depth units of the PNG frames).
struct RealFrame {
  const char* name;
  const char* args;
};

const RealFrame kFrames[] = {
    {"office", "pcl_office1/office1.pcd"},
    {"boxes0", "mosd_boxes_table/test0.pcd"},
    {"boxes16", "mosd_boxes_table/test16.pcd"},
    {"kinect_pcd", "pcl_kinect_grabber/frame_20121214T142255.814212.pcd"},
    {"kinect_png", "pcl_kinect_grabber/frame_20121214T142256.332395_rgb.png"},
    {"mug_stereo", "pcl_table_mug_stereo/table_scene_mug_stereo_textured.pcd"},
    {"tum_desk", "tum_fr1_xyz/rgb/1305031102.175304.png --K 525,525,319.5,239.5 --depth-scale 5000"},
    {"tum_top", "tum_fr1_xyz/rgb/1305031128.747363.png --K 525,525,319.5,239.5 --depth-scale 5000"},
    {"sr305_open_hand", "sr305_hands_depth/20210326-230536_30.png --K 476.007,476.007,313.683,242.755 --depth-scale 8000"},
    {"sr305_hand", "sr305_hands_depth/20210326-231615_0.png --K 476.007,476.007,313.683,242.755 --depth-scale 8000"},
};

nlohmann::json RunJson(const std::string& verb, const std::string& args, const std::string& tag) {
  const std::string json = ::testing::TempDir() + "/real_" + tag + ".json";
  const CliRun run = Seeksim(verb + " " + args + " --json " + json);
  EXPECT_EQ(run.status, 0) << run.output;
  return run.status == 0 ? json::ReadFile(json) : nlohmann::json::object();
}

TEST(RealFrames, SegmentationCoversEveryFrameAndFindsTheLabelledTable) {
  SEEKSIM_REAL_FRAMES_OR_SKIP(real);
  for (const RealFrame& f : kFrames) {
    const nlohmann::json j = RunJson("segment", "--frame " + real + "/" + f.args, f.name);
    EXPECT_GE(j.value("coverage", 0.0), 0.8) << f.name;
    if (std::string(f.name).rfind("boxes", 0) == 0) {
      EXPECT_GE(j.value("table_iou", 0.0), 0.95) << f.name;
      EXPECT_GE(j.value("object_iou_median", 0.0), 0.7) << f.name;
    }
  }
}

TEST(RealFrames, TheBoxTemplateFindsTheLabelledBoxes) {
  SEEKSIM_REAL_FRAMES_OR_SKIP(real);
  int found = 0, objects = 0, detections = 0, true_detections = 0;
  for (const char* frame : {"test0", "test16"}) {
    const nlohmann::json j = RunJson("detect", "--target box --frame " + real + "/mosd_boxes_table/" + frame + ".pcd", frame);
    const int n = j.value("labelled_objects", 0), d = static_cast<int>(j.value("detections", nlohmann::json::array()).size());
    objects += n;
    found += static_cast<int>(std::lround(j.value("recall", 0.0) * n));
    detections += d;
    true_detections += static_cast<int>(std::lround(j.value("precision", 0.0) * d));
  }
  ASSERT_EQ(objects, 5);
  EXPECT_GE(static_cast<double>(found) / objects, 0.8);
  EXPECT_GE(static_cast<double>(true_detections) / std::max(1, detections), 0.9);
}

TEST(RealFrames, NoPointingHandWhereNoOneIsPointing) {
  SEEKSIM_REAL_FRAMES_OR_SKIP(real);
  for (const RealFrame& f : kFrames) {
    const nlohmann::json j = RunJson("detect", "--target pointing_hand --frame " + real + "/" + f.args, std::string(f.name) + "_hand");
    EXPECT_EQ(j.value("detections", nlohmann::json::array()).size(), 0u) << f.name;
    // Without a robot's base frame the location constraints are left out, and the JSON says so.
    EXPECT_EQ(j.value("constraints_left_out", nlohmann::json::array()).size(), 2u) << f.name;
  }
}

// The office's cupboard handles, marked by hand on office1_rgb.png (full-resolution pixels): the
// upper cupboards' pair (one behind a clothes hanger), the middle pair, a small one at the left
// door's top, the tall left door's faint pair, the right wardrobe's pair. Other handles in view (the
// room door's lever, the desk pedestal's drawers) count as true if found, not as missed.
constexpr double kCupboardHandles[][2] = {{507, 59}, {517, 52}, {432, 132}, {438, 129}, {398, 149}, {434, 286}, {542, 316}, {560, 321}};
constexpr double kOtherHandles[][2] = {{269, 272}, {87, 423}, {86, 433}, {87, 442}, {85, 452}};

// 3-4 m away a Kinect's depth steps hide a bar's relief; cupboard_door finds the handles by colour.
// Every handle it finds is a handle, 5 of the cupboards' 8 handles are found, on both fronts, and no
// other real frame (no cupboard in view) gives any.
TEST(RealFrames, CupboardHandlesAreFoundByColour) {
  SEEKSIM_REAL_FRAMES_OR_SKIP(real);
  const nlohmann::json j = RunJson("detect", "--target cupboard_door --frame " + real + "/pcl_office1/office1.pcd", "cupboards");
  const nlohmann::json handles = j.value("handles", nlohmann::json::array());
  std::set<int> found, surfaces;
  for (const nlohmann::json& h : handles) {
    const double u = h["pixel"][0], v = h["pixel"][1];
    auto near = [&](const double (&p)[2]) { return std::hypot(p[0] - u, p[1] - v) <= 6; };
    bool labelled = false;
    for (size_t i = 0; i < std::size(kCupboardHandles); ++i) {
      if (!near(kCupboardHandles[i])) continue;
      labelled = true;
      found.insert(static_cast<int>(i));
      surfaces.insert(h.value("surface", -1));
    }
    for (const auto& p : kOtherHandles) labelled = labelled || near(p);
    EXPECT_TRUE(labelled) << "a handle where there is none: " << h.dump();
  }
  EXPECT_GE(found.size(), 5u) << handles.dump();
  EXPECT_GE(surfaces.size(), 2u) << handles.dump();
  for (const RealFrame& f : kFrames) {
    if (std::string(f.name) == "office") continue;
    const nlohmann::json other = RunJson("detect", "--target cupboard_door --frame " + real + "/" + f.args, std::string(f.name) + "_door");
    EXPECT_EQ(other.value("handles", nlohmann::json::array()).size(), 0u) << f.name;
  }
}

TEST(RealFrames, UpIsTheFloorOrTheTable) {
  SEEKSIM_REAL_FRAMES_OR_SKIP(real);
  // The office camera is held at a person's height over the floor, the Kinect looks down at a carpet
  // from about 0.7 m, and the labelled table is 0.59 m below its camera.
  for (const auto& [frame, height] : {std::pair{"pcl_office1/office1.pcd", 1.34},
                                      std::pair{"pcl_kinect_grabber/frame_20121214T142255.814212.pcd", 0.69},
                                      std::pair{"mosd_boxes_table/test0.pcd", 0.59}}) {
    const nlohmann::json j = RunJson("segment", std::string("--frame ") + real + "/" + frame, "up");
    EXPECT_EQ(j["up"].value("source", ""), "plane") << frame;
    EXPECT_NEAR(j["up"].value("camera_height_m", 0.0), height, 0.05) << frame;
  }
}

// Each sensor's frames fitted alone (fit-noise fits one sensor). At the 2 px lag (the residual the
// earlier white-noise fit used) the fitted model (sigma(z), lateral smoothing, quantization)
// reproduces the residuals within 20% at every depth on every sensor with large planes, the office's
// 2-5 m included. At every lag (1-4 px) it does so on the two Kinect-class sensors with large near
// planes, with a smoothing of 1.4-1.9 px; not on the others (TUM 27.5%, the stereo rig 23.6%, the
// office 39.4%: docs/measured.md).
TEST(RealFrames, FittedNoiseReproducesTheMeasuredResiduals) {
  SEEKSIM_REAL_FRAMES_OR_SKIP(real);
  const std::string tum = "tum_fr1_xyz/rgb/";
  struct Sensor {
    std::string frames;
    bool every_lag;
  };
  const Sensor sensors[] = {
      {"pcl_kinect_grabber/frame_20121214T142255.814212.pcd", true},
      {"mosd_boxes_table/test0.pcd --frame REAL/mosd_boxes_table/test16.pcd", true},
      {tum + "1305031102.175304.png --frame REAL/" + tum + "1305031108.843264.png --frame REAL/" + tum +
           "1305031128.747363.png --K 525,525,319.5,239.5 --depth-scale 5000",
       false},
      {"pcl_table_mug_stereo/table_scene_mug_stereo_textured.pcd", false},
      {"pcl_office1/office1.pcd", false},
  };
  for (const Sensor& sensor : sensors) {
    std::string args = "--frame " + real + "/" + sensor.frames;
    for (size_t at; (at = args.find("REAL")) != std::string::npos;) args.replace(at, 4, real);
    const nlohmann::json j = RunJson("fit-noise", args, "noise");
    EXPECT_GE(j.value("bins", nlohmann::json::array()).size(), 4u) << sensor.frames;
    EXPECT_LT(j.value("residual_error_by_lag", std::vector<double>{1, 1, 1, 1}).at(1), 0.2) << sensor.frames;
    EXPECT_GT(j.value("lateral_length_px", 0.0), 1.0) << sensor.frames;
    EXPECT_LT(j.value("lateral_length_px", 9.0), 2.5) << sensor.frames;
    if (!sensor.every_lag) continue;
    EXPECT_LT(j.value("residual_error", 1.0), 0.2) << sensor.frames;
    EXPECT_LT(j.value("max_relative_error", 1.0), 0.2) << sensor.frames;
    EXPECT_GT(j.value("sigma_quadratic", 0.0), 0.001) << sensor.frames;  // a Kinect: about 1.5 mm at 1 m, growing with z^2
    EXPECT_LT(j.value("sigma_quadratic", 1.0), 0.002) << sensor.frames;
  }
}

}  // namespace
}  // namespace seeksim::testing

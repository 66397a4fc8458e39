#include "scenarios/cli/render_command.h"

#include <filesystem>

#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/scene_frames.h"
#include "sim/check.h"
#include "sim/frame_io.h"
#include "sim/ground_truth.h"

namespace seeksim::scenarios {
namespace {

// objects.json: every top-level body's pose, box and visible pixels in this frame.
nlohmann::json GroundTruthJson(const sim::World& world, const sim::RgbdFrame& frame,
                               const nlohmann::json& metadata) {
  nlohmann::json j = metadata;
  j["schema_version"] = 1;
  j["frame"] = "base (x forward, y left, z up), metres";
  j["objects"] = nlohmann::json::array();
  for (const sim::VisibleTruth& v : sim::VisibleObjects(world, frame)) {
    const sim::ObjectTruth& o = v.object;
    nlohmann::json corners = nlohmann::json::array();
    for (const Eigen::Vector3d& c : o.BoxCornersInBase()) corners.push_back(sim::VectorJson(c));
    j["objects"].push_back({{"name", o.name},
                            {"X_BO", sim::MatrixRowsJson(o.X_BO.matrix())},
                            {"box_center_O", sim::VectorJson(o.box_center_O)},
                            {"box_half_extents", sim::VectorJson(o.box_half_extents)},
                            {"box_corners_B", corners},
                            {"visible_pixels", v.visible_pixels},
                            {"bbox_xywh", {v.bbox.x, v.bbox.y, v.bbox.width, v.bbox.height}}});
  }
  return j;
}

}  // namespace

RenderReport RenderToDirectory(const RenderRequest& request) {
  SceneFrames scene(request.scene, request.seed);
  SEEKSIM_THROW_UNLESS(!request.out.empty(), "--out: an output directory is required");
  const std::string camera = scene.Camera(request.camera);
  const std::string noise = scene.Noise(request.noise);
  const sim::RgbdFrame frame = scene.Render(camera, request.width, request.height, noise);
  const SceneInfo& info = scene.info();

  nlohmann::json metadata = {{"scene", info.name.empty() ? info.path : info.name},
                             {"scene_file", info.path},
                             {"seed", request.seed},
                             {"noise", noise},
                             {"git_revision", kGitRevision}};
  RenderReport report;
  report.scene_path = info.path;
  report.camera = camera;
  report.noise = noise;
  report.gl = scene.gl();
  report.files = sim::WriteFrame(frame, request.out, metadata);
  report.ground_truth = (std::filesystem::path(request.out) / "objects.json").string();
  sim::WriteTextAtomically(GroundTruthJson(scene.world(), frame, metadata).dump(2) + "\n", report.ground_truth);
  if (request.previews) {
    sim::WriteImageAtomically(sim::DepthPreview(frame.depth), request.out + "/depth_preview.png");
    sim::WriteImageAtomically(sim::LabelPreview(frame.geom_labels), request.out + "/labels_preview.png");
  }
  report.valid_depth_pixels = cv::countNonZero(frame.depth == frame.depth);
  return report;
}

}  // namespace seeksim::scenarios

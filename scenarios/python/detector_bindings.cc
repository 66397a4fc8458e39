// The two detectors on a Frame, with the records the CLI writes: GraphDetector (seed 000: the scene
// graph of the frame, then the target's templates in their checking order) gives detections.json's
// "detections"; FusionDetector (seed 001: colour, shape and texture fused) judges a workspace region
// seen in the frame, as the closed loop's analyzer does.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "detector/fusion/fusion_detector.h"
#include "detector/graph/scene_graph.h"
#include "detector/graph/target_detector.h"
#include "planner/region.h"
#include "scenarios/cli/detect_command.h"
#include "scenarios/python/bindings.h"
#include "scenarios/python/frame.h"
#include "sim/check.h"

namespace seeksim::python {
namespace {

py::object Detect(const detector::graph::TargetDetector& detector, const Frame& frame) {
  const detector::graph::SceneGraph graph = detector::graph::SceneGraph::Build(*frame.frame, detector::graph::SegmentationOptions{});
  nlohmann::json j = scenarios::DetectionsJson(detector.Detect(graph));
  j["segment_ms"] = graph.segmentation_ms;
  j["surfaces"] = graph.nodes().size();
  return ToPython(j);
}

py::object Judge(const detector::fusion::FusionDetector& detector, const Frame& frame, const Eigen::Vector2d& centre,
                 const Eigen::Vector2d& half, double floor_z) {
  SEEKSIM_THROW_UNLESS(centre.allFinite() && half.allFinite() && std::isfinite(floor_z),
                       "FusionDetector.judge: the region's centre, half extents and floor_z must be finite");
  SEEKSIM_THROW_UNLESS(half.minCoeff() > 0, "FusionDetector.judge: the region's half extents must be positive");
  const sim::SensorFrame& f = *frame.frame;
  SEEKSIM_THROW_UNLESS(!f.rgb.empty(), "FusionDetector.judge: the frame has no colour image");
  planner::Region region;
  region.centre = centre;
  region.half = half;
  auto prepared = detector.Prepare(f, f.X_BC);
  const detector::fusion::ImageRegion roi = planner::RegionRoi(region, floor_z, f.intrinsics, f.X_BC);
  const auto judged = detector.Judge(prepared, roi);
  nlohmann::json j = {{"given_present", judged.evidence.given_present},
                      {"given_absent", judged.evidence.given_absent},
                      {"scores", {{"colour", judged.scores.colour}, {"shape", judged.scores.shape}, {"texture", judged.scores.texture},
                                  {"visible", judged.scores.visible}, {"shape_read", judged.scores.shape_read},
                                  {"texture_read", judged.scores.texture_read}}},
                      {"candidates", prepared.candidates.size()}};
  if (judged.candidate) {
    if (const auto l = detector.Locate(prepared, prepared.candidates[*judged.candidate])) {
      j["estimate"] = {{"x", l->centre_B.x()}, {"y", l->centre_B.y()}, {"z", l->centre_B.z()}, {"yaw", l->yaw}, {"from_depth", l->from_depth}};
    }
  }
  return ToPython(j);
}

}  // namespace

void BindDetectors(py::module_& m) {
  py::class_<detector::graph::TargetDetector>(m, "GraphDetector", "Seed 000's graph-constraint detector of a target")
      .def(py::init([](const std::string& target, const std::string& order) { return detector::graph::TargetDetector::Load(target, order); }),
           py::arg("template"), py::arg("order") = "",
           "template: a shipped template (handle_drawer, pointing_hand, ...) or a YAML file; order: a learned order (JSON) or '' (file order)")
      .def("detect", &Detect, py::arg("frame"), "the detections, as detections.json of `seeksim detect` holds them")
      .def_property_readonly("order", &detector::graph::TargetDetector::order);

  py::class_<detector::fusion::FusionDetector>(m, "FusionDetector", "Seed 001's fusion detector of the green box")
      .def(py::init([](const std::string& model) { return detector::fusion::FusionDetector(detector::fusion::FusionModel::Load(model)); }),
           py::arg("model"), "model: a trained detector's directory (seeksim train-cpt --out)")
      .def("judge", &Judge, py::arg("frame"), py::arg("centre"), py::arg("half"), py::arg("floor_z") = 0.0,
           "the evidence for the floor region at centre (x, y) with half extents, seen in frame (its X_BC as the pose): "
           "likelihoods, sensor scores and the box's estimate where a candidate stands there");
}

}  // namespace seeksim::python

#include "scenarios/cli/frame_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "detector/graph/has_handle.h"
#include "detector/graph/target_detector.h"
#include "detector/graph/up_direction.h"
#include "scenarios/cli/detect_command.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/trials/segmentation_scoring.h"
#include "sim/check.h"
#include "sim/files.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

namespace {

struct PreparedFrame {
  CapturedFrame captured;
  sim::SensorFrame frame;       // with the base frame chosen
  bool robot_base = false;      // X_BC is a robot's (or a dataset's) base: location constraints apply
  std::string up_line;
  nlohmann::json up_json;
  graph::SceneGraph graph;
  cv::Mat segments;             // CV_32SC1 at the frame's resolution, -1 = none: the graph's planes
  cv::Mat with_clusters;        // the same with the non-planar rest's clusters numbered after the planes
  int clusters = 0;
};

// The frame segmented once, on the graph's grid; the scene graph is then built from those segments in
// the chosen base frame (and, to estimate up, first in the camera's own frame: the segmentation does
// not depend on the pose).
PreparedFrame Prepare(const FrameRequest& r) {
  PreparedFrame p;
  p.captured = ReadFrameFile(r.file);
  p.frame = p.captured.frame;
  r.segmentation.Validate();
  const graph::GridSegmentation grid = graph::SegmentOnGrid(p.frame, r.segmentation);
  const int ds = grid.options.downsample;
  sim::SensorFrame small = grid.frame;
  const graph::PlaneSegments& planes = grid.planes;
  const double segmentation_ms = grid.ms;
  if (r.up == "auto" || (r.up.empty() && !p.captured.has_pose)) {
    sim::SensorFrame in_camera = small;
    in_camera.X_BC = Eigen::Isometry3d::Identity();
    const graph::UpEstimate up = graph::EstimateUp(graph::SceneGraph::FromLabels(in_camera, planes.labels, planes.count));
    p.frame.X_BC = up.X_BC;
    p.up_line = up.Describe();
    const Eigen::Vector3d up_C = up.up_C;
    p.up_json = {{"source", up.from_plane ? "plane" : "level_camera"},
                 {"plane_fraction", up.fraction},
                 {"camera_up_angle_deg", up.camera_up_angle_deg},
                 {"camera_height_m", up.height},
                 {"up_C", sim::VectorJson(up_C)}};
  } else if (r.up.empty()) {
    p.robot_base = true;
    p.up_line = "up: the file's camera pose";
    p.up_json = {{"source", "file"}};
  } else {
    p.frame.X_BC = ReadCameraPose(r.up);
    p.robot_base = true;
    p.up_line = "up: the camera pose in " + r.up;
    p.up_json = {{"source", r.up}};
  }
  p.up_json["X_BC"] = sim::MatrixRowsJson(p.frame.X_BC.matrix());
  small.X_BC = p.frame.X_BC;
  const auto t1 = std::chrono::steady_clock::now();
  p.graph = graph::SceneGraph::FromLabels(small, planes.labels, planes.count);
  p.graph.AttachFullFrame(p.frame, ds);
  p.graph.segmentation_ms = segmentation_ms;
  p.graph.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  p.segments = graph::UpsampleLabels(p.graph.labels(), p.frame.depth.size(), ds);
  const graph::PlaneSegments all = graph::ClusterRemainder(small, planes, r.clusters);
  p.clusters = all.count - planes.count;
  p.with_clusters = graph::UpsampleLabels(all.labels, p.frame.depth.size(), ds);
  return p;
}

nlohmann::json CommonJson(const FrameRequest& r, const PreparedFrame& p) {
  return {{"schema_version", 1},
          {"git_revision", kGitRevision},
          {"frame", r.file.path},
          {"description", p.captured.description},
          {"up", p.up_json},
          {"segment_ms", p.graph.segmentation_ms},
          {"graph_ms", p.graph.build_ms}};
}

void WriteImages(const FrameRequest& r, const PreparedFrame& p) {
  std::filesystem::create_directories(r.out);
  sim::WriteImageAtomically(DrawSegments(p.frame.rgb, p.with_clusters), r.out + "/segments.png");
}

std::string Fixed(double v, int digits = 3) {
  char s[32];
  std::snprintf(s, sizeof s, "%.*f", digits, v);
  return s;
}

// The pixels of a detection's surfaces at the frame's resolution.
cv::Mat DetectionMask(const PreparedFrame& p, const std::vector<int>& nodes) {
  cv::Mat mask(p.segments.size(), CV_8UC1, cv::Scalar(0));
  for (int n : nodes) mask.setTo(255, p.segments == n);
  return mask;
}

}  // namespace

cv::Mat DrawSegments(const cv::Mat& rgb, const cv::Mat& segments) {
  cv::Mat image;
  cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  image *= 0.4;
  for (int r = 0; r < segments.rows; ++r) {
    for (int c = 0; c < segments.cols; ++c) {
      const int s = segments.at<int>(r, c);
      if (s < 0) continue;
      cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((s * 37) % 180, 200, 255)), bgr;
      cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
      image.at<cv::Vec3b>(r, c) = 0.4 * image.at<cv::Vec3b>(r, c) + 0.6 * bgr.at<cv::Vec3b>(0, 0);
    }
  }
  return image;
}

FrameReport RunSegmentFrame(const FrameRequest& r) {
  const PreparedFrame p = Prepare(r);
  const SegmentationScore score = ScoreSegmentation(p.segments, p.frame.depth, p.captured.labels);
  const SegmentationScore all = ScoreSegmentation(p.with_clusters, p.frame.depth, cv::Mat());
  FrameReport report;
  std::ostringstream os;
  os << "frame: " << p.captured.description << "\n" << p.up_line << "\n";
  os << "planes " << score.segments << " cover " << Fixed(score.coverage) << " of the valid pixels; with " << p.clusters
     << " non-planar clusters, " << Fixed(all.coverage) << "; segmentation " << Fixed(p.graph.segmentation_ms, 1) << " ms\n";
  report.json = CommonJson(r, p);
  report.json["planes"] = score.segments;
  report.json["clusters"] = p.clusters;
  report.json["segments"] = all.segments;
  report.json["plane_coverage"] = score.coverage;
  report.json["coverage"] = all.coverage;
  if (score.table_iou) {
    os << "table IoU " << Fixed(*score.table_iou) << "\n";
    report.json["table_iou"] = *score.table_iou;
  }
  nlohmann::json objects = nlohmann::json::array();
  for (const LabelledObjectScore& o : score.objects) {
    os << "object " << o.object << ": " << o.pixels << " px, best segment " << o.best_segment << ", IoU " << Fixed(o.best_iou) << "\n";
    objects.push_back({{"object", o.object}, {"pixels", o.pixels}, {"segment", o.best_segment}, {"iou", o.best_iou}});
  }
  if (score.object_iou_median) {
    os << "object IoU median " << Fixed(*score.object_iou_median) << "\n";
    report.json["object_iou_median"] = *score.object_iou_median;
    report.json["objects"] = objects;
  }
  if (!r.out.empty()) WriteImages(r, p);
  report.table = os.str();
  return report;
}

// Every handle that the target's has_handle constraints find on the detected objects' surfaces
// (a door holds two, a front of several doors more), as found: full-resolution pixel (by colour) or
// grid pixel (by depth), base-frame position, length and width.
nlohmann::json HandlesJson(const graph::TargetTemplates& target, const graph::SceneGraph& g, const graph::GraphDetections& d,
                           std::ostream& table) {
  nlohmann::json handles = nlohmann::json::array();
  for (const std::vector<int>& object : d.objects) {
    for (int s : object) {
      for (const graph::TemplateConstraint& c : target.constraints) {
        const auto* has_handle = dynamic_cast<const graph::HasHandleConstraint*>(c.constraint.get());
        if (!has_handle) continue;
        for (const graph::FoundHandle& h : has_handle->FindHandles(g, g.node(s))) {
          handles.push_back({{"surface", s},
                             {"constraint", c.name},
                             {"pixel", {h.pixel.x, h.pixel.y}},
                             {"position_B", sim::VectorJson(h.centre_B)},
                             {"length_m", h.length},
                             {"width_m", h.width}});
          table << "handle on surface " << s << " (" << c.name << ") at pixel (" << Fixed(h.pixel.x, 0) << ", " << Fixed(h.pixel.y, 0)
                << "), " << Fixed(h.length) << " x " << Fixed(h.width) << " m\n";
        }
      }
    }
  }
  return handles;
}

FrameReport RunDetectFrame(const FrameRequest& r) {
  SEEKSIM_THROW_UNLESS(!r.target.empty(), "detect --frame: give --target NAME or a template file");
  graph::TargetDetector detector = graph::TargetDetector::Load(r.target, r.order_file);
  const PreparedFrame p = Prepare(r);
  std::ostringstream os;
  os << "frame: " << p.captured.description << "\n" << p.up_line << "\n";
  std::vector<std::string> dropped;
  if (!p.robot_base) dropped = detector.DropConstraints("location");
  if (!dropped.empty()) {
    os << detector.target().target << ": left out";
    for (const std::string& name : dropped) os << " " << name;
    os << ": location constraints are in a robot's base frame and this frame has none (give --up X_BC_FILE)\n";
  }
  const graph::GraphDetections d = detector.Detect(p.graph);
  os << DetectTable(detector.target().target, p.graph, detector.target(), d);
  FrameReport report;
  report.json = CommonJson(r, p);
  report.json.update(DetectionsJson(d));
  report.json["constraints_left_out"] = dropped;
  report.json["handles"] = HandlesJson(detector.target(), p.graph, d, os);
  if (!p.captured.labels.empty()) {
    std::vector<cv::Mat> masks;
    for (const graph::DrawerDetection& x : d.drawers) masks.push_back(DetectionMask(p, {x.top, x.front}));
    for (const graph::PointingDetection& x : d.pointing) masks.push_back(DetectionMask(p, {x.arm, x.hand}));
    for (const std::vector<int>& o : d.objects) masks.push_back(DetectionMask(p, o));
    const DetectionScore score = ScoreDetections(masks, p.captured.labels);
    os << "against the labels: " << score.true_detections << " of " << score.detections << " detections true, " << score.found
       << " of " << score.objects << " labelled objects found (precision " << Fixed(score.precision()) << ", recall "
       << Fixed(score.recall()) << ")\n";
    report.json["precision"] = score.precision();
    report.json["recall"] = score.recall();
    report.json["labelled_objects"] = score.objects;
  }
  if (!r.out.empty()) {
    WriteImages(r, p);
    sim::WriteImageAtomically(DrawDetections(p.frame, p.graph, d), r.out + "/overlay.png");
    sim::WriteTextAtomically(report.json.dump(2) + "\n", r.out + "/detections.json");
  }
  report.table = os.str();
  return report;
}

}  // namespace seeksim::scenarios

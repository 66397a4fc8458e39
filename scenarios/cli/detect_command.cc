#include "scenarios/cli/detect_command.h"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "scenarios/experiments/build_info.h"
#include "scenarios/report/overlay_drawing.h"
#include "scenarios/experiments/scene_frames.h"
#include "sim/check.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios {
namespace graph = detector::graph;

cv::Mat DrawDetections(const sim::SensorFrame& frame, const graph::SceneGraph& g, const graph::GraphDetections& d) {
  const int downsample = g.grid_step();
  cv::Mat image;
  cv::cvtColor(frame.rgb, image, cv::COLOR_RGB2BGR);
  cv::Mat tint = image.clone();
  for (const graph::SurfaceNode& n : g.nodes()) {
    // A fixed colour per surface index (golden-angle hues).
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar((n.id * 37) % 180, 200, 255)), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    for (const cv::Point& p : n.pixels) {
      const cv::Rect cell(p.x * downsample, p.y * downsample, downsample, downsample);
      tint(cell & cv::Rect(0, 0, image.cols, image.rows)).setTo(cv::Scalar(c[0], c[1], c[2]));
    }
  }
  cv::addWeighted(image, 0.55, tint, 0.45, 0, image);
  for (int id : d.matched_nodes) {
    std::vector<cv::Point> contour;
    for (const cv::Point& p : g.nodes()[id].contour) contour.emplace_back(p.x * downsample, p.y * downsample);
    cv::polylines(image, std::vector<std::vector<cv::Point>>{contour}, true, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  }
  for (const graph::DrawerDetection& x : d.drawers) {
    const Eigen::Vector3d o = x.X_BD.translation();
    Line3d(image, frame, o, o + 0.15 * x.X_BD.linear().col(0), cv::Scalar(0, 0, 255), 2);
    Line3d(image, frame, o, o + 0.15 * x.X_BD.linear().col(1), cv::Scalar(0, 255, 0), 2);
    Line3d(image, frame, o, o + 0.15 * x.X_BD.linear().col(2), cv::Scalar(255, 0, 0), 2);
    if (x.handle_B) {
      if (const auto p = ProjectToImage(frame, *x.handle_B)) cv::circle(image, *p, 6, cv::Scalar(0, 255, 255), 2);
    }
  }
  for (const graph::PointingDetection& x : d.pointing) {
    Line3d(image, frame, x.fingertip_B, x.fingertip_B + 0.6 * x.direction_B, cv::Scalar(0, 255, 255), 2);
    if (const auto p = ProjectToImage(frame, x.fingertip_B)) cv::circle(image, *p, 5, cv::Scalar(0, 0, 255), -1);
  }
  return image;
}

nlohmann::json DetectionsJson(const graph::GraphDetections& d) {
  nlohmann::json list = nlohmann::json::array();
  for (const graph::DrawerDetection& x : d.drawers) {
    nlohmann::json j = {{"top_node", x.top},
                        {"front_node", x.front},
                        {"X_BD", sim::MatrixRowsJson(x.X_BD.matrix())},
                        {"front_normal_B", sim::VectorJson(x.front_normal_B)}};
    j["handle_B"] = x.handle_B ? sim::VectorJson(*x.handle_B) : nlohmann::json(nullptr);
    list.push_back(j);
  }
  for (const graph::PointingDetection& x : d.pointing) {
    list.push_back({{"arm_node", x.arm}, {"hand_node", x.hand}, {"fingertip_B", sim::VectorJson(x.fingertip_B)},
                    {"direction_B", sim::VectorJson(x.direction_B)}});
  }
  for (const std::vector<int>& o : d.objects) list.push_back({{"nodes", o}});
  return {{"target", d.target}, {"detections", list}, {"check_ms", 1000 * d.match.stats.total_seconds}};
}

namespace {

// The robot camera's frame of the scene, through the sensor model `noise` seeded with `seed`.
// The template nodes surface `n` can still play, or per node its first failing node constraint
// ("NODE: edges" where it passed them all and lost its role to an edge).
std::string Roles(const graph::SceneGraph& g, const graph::SurfaceNode& n, const graph::TargetTemplates& t,
                  const graph::GraphDetections& d) {
  std::string roles;
  for (size_t v = 0; v < t.node_ids.size(); ++v) {
    if (d.match.candidates[n.id] & (1u << v)) roles += (roles.empty() ? "" : ",") + t.node_ids[v];
  }
  if (!roles.empty()) return roles;
  std::string failed;
  for (size_t v = 0; v < t.node_ids.size(); ++v) {
    std::string first;
    for (const graph::TemplateConstraint& c : t.constraints) {
      if (!c.is_edge() && c.node == static_cast<int>(v) && !c.constraint->Check(g, n.id)) {
        first = c.name;
        break;
      }
    }
    failed += (failed.empty() ? "" : ", ") + (first.empty() ? t.node_ids[v] + ": edges" : first);
  }
  return "- (" + failed + ")";
}

}  // namespace

std::string DetectTable(const std::string& target, const graph::SceneGraph& g, const graph::TargetTemplates& t,
                        const graph::GraphDetections& d) {
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %d surfaces, segmentation %.1f ms, graph %.1f ms, checking %.2f ms\n", target.c_str(),
                g.size(), g.segmentation_ms, g.build_ms, 1000 * d.match.stats.total_seconds);
  os << line;
  std::snprintf(line, sizeof line, "%4s %7s %7s %7s  %-22s %s\n", "node", "pixels", "len(m)", "wid(m)", "centre (base, m)",
                "can be / first failed check");
  os << line;
  for (const graph::SurfaceNode& n : g.nodes()) {
    std::snprintf(line, sizeof line, "%4d %7zu %7.3f %7.3f  (%6.3f %6.3f %6.3f) %.120s\n", n.id, n.pixels.size(), n.extent1,
                  n.extent2, n.centre_B.x(), n.centre_B.y(), n.centre_B.z(), Roles(g, n, t, d).c_str());
    os << line;
  }
  for (const graph::DrawerDetection& x : d.drawers) {
    const Eigen::Vector3d o = x.X_BD.translation();
    std::snprintf(line, sizeof line, "drawer: top %d front %d, top centre (%.3f %.3f %.3f)", x.top, x.front, o.x(), o.y(), o.z());
    os << line;
    if (x.handle_B) {
      std::snprintf(line, sizeof line, ", handle (%.3f %.3f %.3f)", x.handle_B->x(), x.handle_B->y(), x.handle_B->z());
      os << line;
    }
    os << "\n";
  }
  for (const graph::PointingDetection& x : d.pointing) {
    std::snprintf(line, sizeof line, "pointing hand: arm %d hand %d, fingertip (%.3f %.3f %.3f), direction (%.3f %.3f %.3f)\n",
                  x.arm, x.hand, x.fingertip_B.x(), x.fingertip_B.y(), x.fingertip_B.z(), x.direction_B.x(),
                  x.direction_B.y(), x.direction_B.z());
    os << line;
  }
  for (const std::vector<int>& o : d.objects) {
    os << target << ": surfaces";
    for (int s : o) os << " " << s;
    os << "\n";
  }
  if (d.count() == 0) os << "no " << target << " detected\n";
  return os.str();
}

DetectReport RunDetect(const DetectRequest& r) {
  SceneFrames frames(r.scene, r.seed);
  const SceneInfo& scene = frames.info();
  SEEKSIM_THROW_UNLESS(!scene.robot_camera.empty(), "detect: scene '" << r.scene << "' has no robot camera");
  const std::string target = r.target.empty() ? scene.graph_target : r.target;
  SEEKSIM_THROW_UNLESS(!target.empty(), "detect: scene '" << r.scene << "' has no graph target; give --target");
  const graph::TargetDetector detector = graph::TargetDetector::Load(target, r.order_file);
  const std::string noise = r.noise.empty() ? scene.default_noise : r.noise;
  const sim::RgbdFrame frame = frames.Render(scene.robot_camera, r.width, r.height, noise);
  const graph::SegmentationOptions segmentation;
  const graph::SceneGraph g = graph::SceneGraph::Build(frame, segmentation);
  DetectReport report;
  report.detections = detector.Detect(g);
  report.table = DetectTable(target, g, detector.target(), report.detections);
  report.json = DetectionsJson(report.detections);
  report.json["schema_version"] = 1;
  report.json["git_revision"] = kGitRevision;
  report.json["scene"] = scene.name.empty() ? scene.path : scene.name;
  report.json["seed"] = r.seed;
  report.json["noise"] = noise;
  report.json["segment_ms"] = g.segmentation_ms;
  if (!r.out.empty()) {
    std::filesystem::create_directories(r.out);
    cv::Mat rgb;
    cv::cvtColor(frame.rgb, rgb, cv::COLOR_RGB2BGR);
    sim::WriteImageAtomically(rgb, r.out + "/rgb.png");
    sim::WriteImageAtomically(DrawDetections(frame, g, report.detections), r.out + "/overlay.png");
    sim::WriteTextAtomically(report.json.dump(2) + "\n", r.out + "/detections.json");
  }
  return report;
}

}  // namespace seeksim::scenarios

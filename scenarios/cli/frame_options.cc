#include "scenarios/cli/frame_options.h"

#include <map>
#include <string>

namespace seeksim::scenarios::cli {

void AddFrameOptions(CLI::App& c, FrameRequest& r, std::string& K_text, bool frame_required) {
  CLI::Option* frame = c.add_option("--frame", r.file.path,
                                    "captured frame: organized .pcd, colour or 16-bit depth .png, BOP scene folder, seeksim frame folder");
  if (frame_required) frame->required();
  c.add_option("--depth", r.file.depth, "16-bit depth PNG of a colour --frame (default: found beside it)");
  c.add_option("--K", K_text, "intrinsics fx,fy,cx,cy in pixels");
  c.add_option("--intrinsics", r.file.intrinsics, "intrinsics file: PCL intrinsics.xml, camera.json, or JSON/YAML with fx fy cx cy");
  c.add_option("--depth-scale", r.file.depth_scale, "depth units per metre (1000 mm, 5000 TUM, 8000 SR305; default 1000)")
      ->check(Positive());
  c.add_option("--image", r.file.image, "BOP scene: image id (default: the first)")->check(WholeIn(0, 2147483647));
  c.add_option("--up", r.up, "auto (from the floor or table plane) or a camera pose file (JSON with X_BC); default: the file's pose, else auto");
  c.add_option("--max-curvature", r.segmentation.max_curvature, "segmentation: largest surface curvature that starts a plane")
      ->check(Positive());
  const std::map<std::string, detector::graph::SegmentationMethod> backends = {
      {"pcl", detector::graph::SegmentationMethod::kPcl},
      {"cells", detector::graph::SegmentationMethod::kCells},
      {"opencv", detector::graph::SegmentationMethod::kOpenCv}};
  c.add_option("--backend", r.segmentation.method,
               "plane segmentation: pcl (OrganizedMultiPlaneSegmentation, the default) | cells (CAPE-class) | opencv (RgbdPlane)")
      ->transform(CLI::CheckedTransformer(backends, CLI::ignore_case))
      ->option_text("pcl|cells|opencv");
}

void FinishFrameOptions(FrameRequest& r, const std::string& K_text) {
  if (!K_text.empty()) r.file.K = ParseIntrinsicsList(K_text);
}

}  // namespace seeksim::scenarios::cli

#include "scenarios/datasets/bop_annotation.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

// The link's geom sizes and positions: what a uniform rescaling multiplies.
std::vector<double> GeometryOf(const mjModel& m, const sim::RigidLink& l) {
  std::vector<double> v;
  for (int g : l.geoms) {
    for (int k = 0; k < 3; ++k) v.push_back(m.geom_size[3 * g + k]);
    for (int k = 0; k < 3; ++k) v.push_back(m.geom_pos[3 * g + k]);
  }
  return v;
}

bool Textured(const mjModel& m, int g) { return m.geom_matid[g] >= 0 && m.mat_texid[m.geom_matid[g]] >= 0; }

// BopModel's symmetries of `link` at `scale` (see there).
void FindSymmetries(const sim::World& world, const sim::RigidLink& link, double scale, BopModel& model) {
  const mjModel& m = world.model();
  for (int g : link.geoms) {
    if (Textured(m, g)) return;
  }
  const Eigen::Isometry3d X_first = sim::GeomInLink(m, link, link.geoms.front());
  if (link.geoms.size() == 1 && m.geom_type[link.geoms.front()] == mjGEOM_BOX) {
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Matrix3d R = X_first.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::Unit(axis)).toRotationMatrix() *
                                X_first.linear().transpose();
      const Eigen::Vector3d c = scale * X_first.translation();
      Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
      S.linear() = R;
      S.translation() = c - R * c;
      model.discrete.push_back(S);
    }
    return;
  }
  for (int g : link.geoms) {
    const int type = m.geom_type[g];
    const mjtNum* size = m.geom_size + 3 * g;
    const bool round = type == mjGEOM_CYLINDER || type == mjGEOM_CAPSULE || type == mjGEOM_SPHERE ||
                       (type == mjGEOM_ELLIPSOID && std::abs(size[0] - size[1]) < 1e-9);
    const Eigen::Isometry3d X = sim::GeomInLink(m, link, g);
    const bool upright = type == mjGEOM_SPHERE || std::abs(X.linear()(2, 2)) > 1 - 1e-9;
    const bool on_axis = std::abs(X.translation().x() - X_first.translation().x()) < 1e-9 &&
                         std::abs(X.translation().y() - X_first.translation().y()) < 1e-9;
    if (!round || !upright || !on_axis) return;
  }
  model.continuous_z.push_back(scale * Eigen::Vector3d(X_first.translation().x(), X_first.translation().y(), 0));
}

// Corners nearer than this to the camera plane make the projected box unbounded: the whole canvas is drawn.
constexpr double kMinDepth = 0.02;

}  // namespace

BopBox MaskBox(const cv::Mat& mask, cv::Point origin) {
  if (cv::countNonZero(mask) == 0) return {-1, -1, -1, -1};
  const cv::Rect r = cv::boundingRect(mask);
  return {r.x + origin.x, r.y + origin.y, r.width - 1, r.height - 1};
}

BopAnnotator::BopAnnotator(const sim::World& world, const ObjectCatalogue& catalogue, const std::string& where)
    : catalogue_(catalogue), where_(where) {
  const mjModel& m = world.model();
  for (const sim::RigidLink& link : sim::RigidLinks(world)) {
    const std::string root = world.name_of(mjOBJ_BODY, link.root);
    if (catalogue.IsRobot(root)) continue;
    const std::vector<const CatalogueEntry*> entries = catalogue.OfBody(link.name);
    SEEKSIM_THROW_UNLESS(!entries.empty(), where << ": body '" << link.name << "' (of '" << root << "') is not in the object catalogue "
                                                 << ObjectCatalogue::DefaultPath() << "; add it as a new object, or its top-level body as a robot");
    Link l;
    l.link = link;
    l.nominal_sizes = GeometryOf(m, link);
    const sim::TriangleMesh mesh = sim::LinkMesh(world, link);
    for (const Eigen::Vector3d& v : mesh.vertices) l.box.extend(v);
    for (const CatalogueEntry* e : entries) {
      BopModel model{*e, mesh.Scaled(e->scale), {0, 0, 0}, {}, {}};
      FindSymmetries(world, link, e->scale, model);
      // Into the model frame: centred on the bounding box, the symmetries conjugated to match.
      Eigen::AlignedBox3d box;
      for (const Eigen::Vector3d& v : model.mesh.vertices) box.extend(v);
      model.centre = box.center();
      for (Eigen::Vector3d& v : model.mesh.vertices) v -= model.centre;
      for (Eigen::Vector3d& o : model.continuous_z) o -= Eigen::Vector3d(model.centre.x(), model.centre.y(), 0);
      for (Eigen::Isometry3d& S : model.discrete) S.translation() += S.linear() * model.centre - model.centre;
      models_.push_back(std::move(model));
    }
    links_.push_back(std::move(l));
  }
  std::sort(models_.begin(), models_.end(), [](const BopModel& a, const BopModel& b) { return a.entry.id < b.entry.id; });
}

double BopAnnotator::ScaleOf(const sim::World& world, const Link& l) const {
  const std::vector<double> now = GeometryOf(world.model(), l.link);
  double s = 0;
  for (size_t k = 0; k < now.size() && s == 0; ++k) {
    if (std::abs(l.nominal_sizes[k]) > 1e-9) s = now[k] / l.nominal_sizes[k];
  }
  for (size_t k = 0; k < now.size(); ++k) {
    SEEKSIM_THROW_UNLESS(std::abs(now[k] - s * l.nominal_sizes[k]) <= 1e-9 + 1e-9 * std::abs(now[k]),
                         where_ << ": the geometry of '" << l.link.name << "' changed other than by a uniform scale; it has no rigid model");
  }
  return s;
}

std::vector<BopInstance> BopAnnotator::Annotate(sim::World& world, sim::Renderer& renderer, const sim::RgbdFrame& f,
                                                const cv::Mat& depth_mm) const {
  const int W = f.rgb.cols, H = f.rgb.rows;
  SEEKSIM_THROW_UNLESS(W > 0 && H > 0 && depth_mm.size() == f.rgb.size() && depth_mm.type() == CV_16UC1,
                       where_ << ": a frame to annotate needs colour and a 16-bit depth of one size");
  const int camera = world.camera_id(f.camera);
  const Eigen::Isometry3d X_CB = f.X_BC.inverse();
  const cv::Rect canvas(-W, -H, 3 * W, 3 * H), image(0, 0, W, H);
  std::vector<BopInstance> out;
  for (const Link& l : links_) {
    const double s = ScaleOf(world, l);
    const CatalogueEntry* e = catalogue_.Find(l.link.name, s);
    SEEKSIM_THROW_UNLESS(e, where_ << ": '" << l.link.name << "' is drawn at scale " << s << ", which the object catalogue "
                                   << ObjectCatalogue::DefaultPath() << " lacks (each scale is an object of its own)");
    const Eigen::Isometry3d X_CL = X_CB * world.body_pose(l.link.body);
    // The window to draw: the projected box of its model, or the whole canvas when the box reaches behind the camera.
    cv::Rect window = canvas;
    double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
    bool bounded = true;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d p = X_CL * (s * l.box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
      if (p.z() < kMinDepth) {
        bounded = false;
        break;
      }
      const Eigen::Vector2d uv = *f.intrinsics.Project(p);
      u0 = std::min(u0, uv.x()), v0 = std::min(v0, uv.y()), u1 = std::max(u1, uv.x()), v1 = std::max(v1, uv.y());
    }
    if (bounded) {
      if (u1 < canvas.x || v1 < canvas.y || u0 > canvas.br().x || v0 > canvas.br().y) continue;
      const int x0 = static_cast<int>(std::floor(std::max(u0, -1.0 * W))) - 1, y0 = static_cast<int>(std::floor(std::max(v0, -1.0 * H))) - 1;
      const int x1 = static_cast<int>(std::ceil(std::min(u1, 2.0 * W))) + 2, y1 = static_cast<int>(std::ceil(std::min(v1, 2.0 * H))) + 2;
      window = cv::Rect(x0, y0, x1 - x0, y1 - y0) & canvas;
    }
    if (window.empty()) continue;
    cv::Mat model_depth;
    const cv::Mat silhouette = renderer.RenderSilhouette(world, camera, W, H, window, l.link.geoms, &model_depth);
    BopInstance in;
    in.px_count_all = cv::countNonZero(silhouette);
    if (in.px_count_all == 0) continue;
    in.obj_id = e->id;
    const auto model = std::find_if(models_.begin(), models_.end(), [&](const BopModel& m) { return m.entry.id == e->id; });
    SEEKSIM_THROW_UNLESS(model != models_.end(), where_ << ": no model of obj_id " << e->id);
    in.X_CM = X_CL * Eigen::Translation3d(model->centre);
    in.mask = cv::Mat::zeros(H, W, CV_8UC1);
    const cv::Rect inside = window & image;
    if (!inside.empty()) silhouette(inside - window.tl()).copyTo(in.mask(inside));
    // BOP's visibility (bop19): a silhouette pixel is visible unless the depth image holds a surface
    // more than kVisibilityDelta in front of the object's own, along the pixel's ray.
    in.mask_visib = cv::Mat::zeros(H, W, CV_8UC1);
    for (int r = inside.y; r < inside.br().y; ++r) {
      const unsigned short* z = depth_mm.ptr<unsigned short>(r);
      const unsigned char* sil = in.mask.ptr<unsigned char>(r);
      const float* model = model_depth.ptr<float>(r - window.y) - window.x;
      unsigned char* visib = in.mask_visib.ptr<unsigned char>(r);
      const double dv = (r - f.intrinsics.cy) / f.intrinsics.fy;
      for (int c = inside.x; c < inside.br().x; ++c) {
        if (!sil[c]) continue;
        in.px_count_valid += z[c] > 0;
        const double du = (c - f.intrinsics.cx) / f.intrinsics.fx, ray = std::sqrt(1 + du * du + dv * dv);
        if (z[c] == 0 || (1000.0 * model[c] - z[c]) * ray <= kVisibilityDelta_mm) visib[c] = 255;
      }
    }
    in.px_count_visib = cv::countNonZero(in.mask_visib);
    in.visib_fract = static_cast<double>(in.px_count_visib) / in.px_count_all;
    if (in.px_count_visib > 0) {
      in.bbox_obj = MaskBox(silhouette, window.tl());
      in.bbox_visib = MaskBox(in.mask_visib);
    }
    out.push_back(std::move(in));
  }
  return out;
}

}  // namespace seeksim::scenarios

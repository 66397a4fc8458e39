#include "sim/renderer.h"

#include <cmath>
#include <future>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include "sim/check.h"
#include "sim/framebuffers.h"
#include "sim/gl_context.h"

namespace seeksim::sim {
namespace {

// Drops the model geoms whose bounding sphere lies wholly outside the view frustum of `camera`
// (a label pass at `aspect` = width / height): they draw no pixel, yet llvmpipe transforms their
// every vertex. Decor and planes (no bounding sphere) stay. Keeps the order.
void CullOutsideFrustum(mjvScene& scene, double aspect) {
  const mjvGLCamera& c = scene.camera[0];
  const Eigen::Vector3f pos(c.pos), forward(c.forward), up(c.up);
  const Eigen::Vector3f right = forward.cross(up);
  const float n = c.frustum_near, half_w = 0.5f * (c.frustum_top - c.frustum_bottom) * static_cast<float>(aspect);
  // Side planes through the eye: x = slope * z (left, right) and y = slope * z (bottom, top).
  const float left = (c.frustum_center - half_w) / n, right_slope = (c.frustum_center + half_w) / n;
  const float bottom = c.frustum_bottom / n, top = c.frustum_top / n;
  auto beyond = [](float coord, float z, float slope, float r, float sign) {
    return sign * (coord - slope * z) > r * std::sqrt(1 + slope * slope);
  };
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& g = scene.geoms[i];
    const float r = g.modelrbound;
    if (g.objtype == mjOBJ_GEOM && r > 0) {
      const Eigen::Vector3f d = Eigen::Vector3f(g.pos) - pos;
      const float z = d.dot(forward), x = d.dot(right), y = d.dot(up);
      if (z < n - r || z > c.frustum_far + r || beyond(x, z, left, r, -1) || beyond(x, z, right_slope, r, 1) ||
          beyond(y, z, bottom, r, -1) || beyond(y, z, top, r, 1)) {
        continue;
      }
    }
    scene.geoms[kept++] = g;
  }
  scene.ngeom = kept;
}

}  // namespace

struct Renderer::Impl {
  const mjModel* model = nullptr;
  GlContext* gl = nullptr;
  mjvScene scene;
  mjrContext context;
  mjvOption option;
  mjvCamera camera;
  PixelReader reader;
  std::unique_ptr<LabelFramebuffer> label_buffer;
  GlPixels colour_pass;
  GlPixels label_pass;  // decoded on a worker while the colour pass draws
  std::vector<int> geom_of_segment, body_of_segment;
  std::vector<mjvGeom> all_geoms;  // the scene's geoms, kept across the label pass's cull

  explicit Impl(const mjModel& m) : model(&m), gl(&SharedGlContext()) {
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    // Sites are markers for code, not things a camera sees.
    for (int i = 0; i < mjNGROUP; ++i) option.sitegroup[i] = 0;
    mjv_makeScene(&m, &scene, 4000);
    mjr_makeContext(&m, &context, mjFONTSCALE_100);
    SEEKSIM_THROW_UNLESS(context.offFBO != 0,
                         "offscreen framebuffer could not be created (GL: " << gl->renderer_string()
                                                                           << ")");
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    SEEKSIM_THROW_UNLESS(context.currentBuffer == mjFB_OFFSCREEN,
                         "offscreen framebuffer is incomplete (GL: " << gl->renderer_string() << ")");
    reader = PixelReader(*gl, context);
    label_buffer = std::make_unique<LabelFramebuffer>(*gl);
  }
  ~Impl() {
    gl->MakeCurrent();
    label_buffer.reset();
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }

  void Check(const World& world, int camera_id, int width, int height) const {
    SEEKSIM_THROW_UNLESS(&world.model() == model,
                         "world '" << world.source() << "' is not the model this Renderer was made for");
    SEEKSIM_THROW_UNLESS(camera_id >= 0 && camera_id < model->ncam,
                         "camera id " << camera_id << " is not in [0, " << model->ncam << ")");
    SEEKSIM_THROW_UNLESS(width > 0 && height > 0 && width <= context.offWidth &&
                             height <= context.offHeight,
                         "image size " << width << "x" << height << " exceeds the offscreen buffer "
                                       << context.offWidth << "x" << context.offHeight << " of '"
                                       << world.source()
                                       << "' (raise <visual><global offwidth offheight>)");
  }

  void UpdateScene(World& world, int camera_id) {
    gl->MakeCurrent();
    // The process's Renderers share one GL context, and mjr_render draws into whichever buffer is
    // bound: another Renderer's, when it drew last (or was made since).
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = camera_id;
    mjv_updateScene(model, &world.data(), &option, nullptr, &camera, mjCAT_ALL, &scene);
  }

  // Flat colours that encode the scene geom index + 1, while alive. Shadows, reflections and the
  // skybox change no label: their passes are skipped, and restored after.
  struct LabelPass {
    mjvScene& s;
    const mjtByte saved[3];
    explicit LabelPass(mjvScene& scene)
        : s(scene), saved{scene.flags[mjRND_SHADOW], scene.flags[mjRND_REFLECTION], scene.flags[mjRND_SKYBOX]} {
      s.flags[mjRND_SHADOW] = s.flags[mjRND_REFLECTION] = s.flags[mjRND_SKYBOX] = 0;
      s.flags[mjRND_SEGMENT] = s.flags[mjRND_IDCOLOR] = 1;
    }
    ~LabelPass() {
      s.flags[mjRND_SEGMENT] = s.flags[mjRND_IDCOLOR] = 0;
      s.flags[mjRND_SHADOW] = saved[0];
      s.flags[mjRND_REFLECTION] = saved[1];
      s.flags[mjRND_SKYBOX] = saved[2];
    }
  };

  // Depth-buffer values in [0, 1] as metres along the optical axis; `none` for d = 1 (the cleared far plane).
  struct MetricDepth {
    float near, k;
    float operator()(float d, float none) const { return d >= 1.0f ? none : near / (1.0f - d * k); }
  };
  MetricDepth metric_depth() const {
    const float near = static_cast<float>(model->stat.extent * model->vis.map.znear);
    const float far = static_cast<float>(model->stat.extent * model->vis.map.zfar);
    return {near, 1.0f - near / far};
  }

  void DrawScene(World& world, int camera_id, int width, int height, double light_scale) {
    UpdateScene(world, camera_id);
    DrawColour(mjrRect{0, 0, width, height}, light_scale);
  }

  // The colour pass of the scene as UpdateScene left it.
  void DrawColour(const mjrRect& viewport, double light_scale) {
    if (light_scale != 1.0) {
      for (int i = 0; i < scene.nlight; ++i) {
        for (int c = 0; c < 3; ++c) {
          scene.lights[i].ambient[c] *= static_cast<float>(light_scale);
          scene.lights[i].diffuse[c] *= static_cast<float>(light_scale);
          scene.lights[i].specular[c] *= static_cast<float>(light_scale);
        }
      }
    }
    scene.flags[mjRND_SEGMENT] = 0;
    scene.flags[mjRND_IDCOLOR] = 0;
    mjr_render(viewport, &scene, &context);
  }

  // The segmentation pass of the scene as UpdateScene left it (which it leaves as it found it),
  // read; the returned future fills frame.geom_labels and body_labels from it. Each pixel's colour
  // is its scene geom's segid + 1: segid -> model geom and body, -1 for decor.
  std::future<void> DrawLabels(const mjrRect& viewport, RgbdFrame& frame) {
    const int w = viewport.width, h = viewport.height;
    geom_of_segment.assign(scene.ngeom, -1);
    body_of_segment.assign(scene.ngeom, -1);
    for (int i = 0; i < scene.ngeom; ++i) {
      const mjvGeom& g = scene.geoms[i];
      if (g.objtype == mjOBJ_GEOM && g.segid >= 0 && g.segid < scene.ngeom) {
        geom_of_segment[g.segid] = g.objid;
        body_of_segment[g.segid] = model->geom_bodyid[g.objid];
      }
    }
    all_geoms.assign(scene.geoms, scene.geoms + scene.ngeom);
    {
      const LabelPass labels(scene);
      CullOutsideFrustum(scene, static_cast<double>(w) / h);
      label_buffer->Bind(w, h);
      mjr_render(viewport, &scene, &context);
      label_buffer->Read(label_pass, context.offFBO);
    }
    std::copy(all_geoms.begin(), all_geoms.end(), scene.geoms);
    scene.ngeom = static_cast<int>(all_geoms.size());
    frame.geom_labels.create(h, w, CV_32SC1);
    frame.body_labels.create(h, w, CV_32SC1);
    return std::async(std::launch::async, [this, &frame, w, h] {
      const int segments = static_cast<int>(geom_of_segment.size());
      tbb::parallel_for(0, h, [&](int row) {
        const unsigned char* px = label_pass.colour_at(static_cast<size_t>(h - 1 - row) * w);
        int* geom = frame.geom_labels.ptr<int>(row);
        int* body = frame.body_labels.ptr<int>(row);
        for (int col = 0; col < w; ++col, px += label_pass.channels()) {
          const int id = px[0] + 256 * px[1] + 65536 * px[2];
          const bool known = id > 0 && id <= segments;
          geom[col] = known ? geom_of_segment[id - 1] : -1;
          body[col] = known ? body_of_segment[id - 1] : -1;
        }
      });
    });
  }
};

Renderer::Renderer(const World& world) : impl_(std::make_unique<Impl>(world.model())) {}
Renderer::~Renderer() = default;

int Renderer::max_width() const { return impl_->context.offWidth; }
int Renderer::max_height() const { return impl_->context.offHeight; }
std::string Renderer::gl_renderer() const {
  return GlBackendName(impl_->gl->backend()) + ": " + impl_->gl->renderer_string();
}

RgbdFrame Renderer::Render(World& world, const std::string& camera, const RenderOptions& options) {
  return Render(world, world.camera_id(camera), options);
}

void Renderer::RenderRaw(World& world, int camera_id, int width, int height, unsigned char* rgb,
                         float* depth_buffer) {
  impl_->Check(world, camera_id, width, height);
  impl_->DrawScene(world, camera_id, width, height, 1.0);
  mjr_readPixels(rgb, depth_buffer, mjrRect{0, 0, width, height}, &impl_->context);
}

cv::Mat Renderer::RenderSilhouette(World& world, int camera_id, int width, int height, const cv::Rect& window,
                                   const std::vector<int>& geoms, cv::Mat* depth) {
  Impl& r = *impl_;
  r.Check(world, camera_id, width, height);
  SEEKSIM_THROW_UNLESS(!window.empty() && static_cast<double>(window.area()) <= 16.0 * width * height,
                       "silhouette window " << window.width << "x" << window.height << " must be non-empty and at most 16x the image");
  const mjModel& m = *r.model;
  std::vector<char> keep(m.ngeom, 0);
  for (int g : geoms) {
    SEEKSIM_THROW_UNLESS(g >= 0 && g < m.ngeom, "geom id " << g << " is not in [0, " << m.ngeom << ")");
    keep[g] = 1;
  }
  r.UpdateScene(world, camera_id);
  int kept = 0;
  for (int i = 0; i < r.scene.ngeom; ++i) {
    const mjvGeom& g = r.scene.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && keep[g.objid]) r.scene.geoms[kept++] = g;
  }
  r.scene.ngeom = kept;
  const Impl::LabelPass labels(r.scene);
  // The image plane at the near distance: pixel column u spans [u - W/2, u + 1 - W/2] / f (the
  // principal point at (W - 1) / 2, camera_model.h), row v spans [H/2 - v - 1, H/2 - v] / f upwards.
  const double f = CameraIntrinsics::FromFovy(m.cam_fovy[camera_id] * M_PI / 180.0, width, height).fy;
  const double near = r.scene.camera[0].frustum_near;
  cv::Mat mask(window.size(), CV_8UC1, cv::Scalar(0));
  if (depth) *depth = cv::Mat::zeros(window.size(), CV_32FC1);
  const Impl::MetricDepth metres = r.metric_depth();
  const int tile_w = r.context.offWidth, tile_h = r.context.offHeight;
  for (int y0 = window.y; y0 < window.br().y; y0 += tile_h) {
    for (int x0 = window.x; x0 < window.br().x; x0 += tile_w) {
      const int tw = std::min(tile_w, window.br().x - x0), th = std::min(tile_h, window.br().y - y0);
      const double left = near * (x0 - 0.5 * width) / f, right = near * (x0 + tw - 0.5 * width) / f;
      const double top = near * (0.5 * height - y0) / f, bottom = near * (0.5 * height - y0 - th) / f;
      for (mjvGLCamera& c : r.scene.camera) {
        c.frustum_center = static_cast<float>(0.5 * (left + right));
        c.frustum_top = static_cast<float>(top);
        c.frustum_bottom = static_cast<float>(bottom);
      }
      const mjrRect viewport{0, 0, tw, th};
      mjr_render(viewport, &r.scene, &r.context);
      GlPixels& px = r.label_pass;
      r.reader.Read(viewport, depth != nullptr, r.context, px);
      for (int row = 0; row < th; ++row) {
        const size_t src = static_cast<size_t>(th - 1 - row) * tw;
        unsigned char* out = mask.ptr<unsigned char>(y0 - window.y + row) + (x0 - window.x);
        for (int col = 0; col < tw; ++col) {
          const unsigned char* c = px.colour_at(src + col);
          out[col] = (c[0] | c[1] | c[2]) ? 255 : 0;
        }
        if (!depth) continue;
        float* z = depth->ptr<float>(y0 - window.y + row) + (x0 - window.x);
        for (int col = 0; col < tw; ++col) z[col] = out[col] ? metres(px.depth01(src + col), 0.0f) : 0.0f;
      }
    }
  }
  return mask;
}

RgbdFrame Renderer::Render(World& world, int camera_id, const RenderOptions& options) {
  RgbdFrame frame;
  Render(world, camera_id, options, frame);
  return frame;
}

void Renderer::Render(World& world, int camera_id, const RenderOptions& options, RgbdFrame& frame,
                      const OverlapFn& overlap) {
  Impl& r = *impl_;
  const int w = options.width, h = options.height;
  r.Check(world, camera_id, w, h);
  SEEKSIM_THROW_UNLESS(std::isfinite(options.light_scale) && options.light_scale >= 0,
                       "light scale " << options.light_scale << " must be finite and >= 0");
  const mjModel& m = *r.model;
  const mjrRect viewport{0, 0, w, h};
  r.UpdateScene(world, camera_id);

  // The label pass first: its colours are decoded on a worker while GL draws the colour pass,
  // which is several times dearer (shadows, lights, textures).
  std::future<void> labelled;
  if (options.labels) {
    labelled = r.DrawLabels(viewport, frame);
  } else {
    frame.geom_labels.release();
    frame.body_labels.release();
  }

  // Colour and depth pass.
  r.DrawColour(viewport, options.light_scale);
  const GlPixels& colour = r.colour_pass;
  r.reader.Read(viewport, options.depth, r.context, r.colour_pass);

  frame.camera = world.name_of(mjOBJ_CAMERA, camera_id);
  frame.time = world.time();
  frame.intrinsics = CameraIntrinsics::FromFovy(m.cam_fovy[camera_id] * M_PI / 180.0, w, h);
  frame.X_BC = world.camera_pose_mujoco(camera_id) * MujocoCameraToOptical();
  {
    // The camera's velocity in its own frame (MuJoCo's axes: x right, y up, z back), to the optical axes.
    mjtNum v[6];
    mj_objectVelocity(&m, &world.data(), mjOBJ_CAMERA, camera_id, v, 1);
    const Eigen::Vector3d flip(1, -1, -1);
    frame.V_C << flip.x() * v[0], flip.y() * v[1], flip.z() * v[2], flip.x() * v[3], flip.y() * v[4], flip.z() * v[5];
  }

  // MuJoCo reads back bottom row first: flip once here, row 0 = top from now on.
  frame.rgb.create(h, w, CV_8UC3);
  if (options.depth) {
    frame.depth.create(h, w, CV_32FC1);
  } else {
    frame.depth.release();
  }
  const Impl::MetricDepth metres = r.metric_depth();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  tbb::parallel_for(0, h, [&](int row) {
    const size_t src = static_cast<size_t>(h - 1 - row) * w;
    unsigned char* rgb = frame.rgb.ptr<unsigned char>(row);
    if (colour.channels() == 3) {
      std::copy_n(colour.colour_at(src), 3 * w, rgb);
    } else {
      cv::cvtColor(cv::Mat(1, w, CV_8UC4, const_cast<unsigned char*>(colour.colour_at(src))),
                   cv::Mat(1, w, CV_8UC3, rgb), cv::COLOR_RGBA2RGB);
    }
    if (!options.depth) return;
    float* z = frame.depth.ptr<float>(row);
    for (int col = 0; col < w; ++col) z[col] = metres(colour.depth01(src + col), nan);
  });
  if (overlap) overlap(frame);
  if (labelled.valid()) labelled.get();
}

}  // namespace seeksim::sim

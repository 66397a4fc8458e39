#pragma once
// sim::Renderer draws a World's MJCF cameras headlessly (see gl_context.h for
// the back-ends) into RgbdFrames: RGB, metric depth along the optical axis,
// per-pixel geom/body labels from MuJoCo's segmentation pass, K, X_BC, time.
//
// A Renderer is bound to the model it was made for (MuJoCo uploads the
// model's textures into its context); render only Worlds of that model.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/rgbd_frame.h"
#include "sim/world.h"

namespace seeksim::sim {

struct RenderOptions {
  int width = 640;
  int height = 480;
  // Run the segmentation pass and fill geom_labels / body_labels.
  bool labels = true;
  // Read the depth buffer into `depth` (metres). A colour-only camera measures none: false leaves
  // `depth` empty and skips its read and conversion.
  bool depth = true;
  // Multiplies every light's ambient, diffuse and specular colour (luminosity).
  double light_scale = 1.0;
};

class Renderer {
 public:
  // Makes (or reuses) the process GL context and MuJoCo's render context for
  // this model. Throws when no GL back-end is available.
  explicit Renderer(const World& world);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders camera `camera` of `world` in its current state (call Forward()
  // first after changing qpos). Throws on an unknown camera, a size above the
  // model's offscreen buffer (<visual><global offwidth offheight>), a
  // non-finite or non-positive light scale, or a world of another model.
  RgbdFrame Render(World& world, const std::string& camera, const RenderOptions& options = {});
  RgbdFrame Render(World& world, int camera_id, const RenderOptions& options = {});
  // The same into an existing frame, reusing its image buffers when the size
  // matches (streaming loops avoid reallocating four images per frame).
  // The label pass is drawn first, into a buffer of the image's size, and
  // decoded on a worker while GL draws the colour pass. `overlap`, when
  // given, runs on the calling thread as soon as RGB, depth, K and X_BC are
  // in `frame`, while the labels may still be decoding (do not read them
  // there): e.g. building the point cloud. Both have finished when Render
  // returns.
  using OverlapFn = std::function<void(const RgbdFrame&)>;
  void Render(World& world, int camera_id, const RenderOptions& options, RgbdFrame& frame,
              const OverlapFn& overlap = nullptr);

  // The silhouette of the model geoms `geoms` alone (nothing else is drawn) as camera `camera_id`
  // sees them in an image of width x height, over `window`: a rectangle of that image's pixel grid
  // that may reach beyond the image (a truncated object's whole silhouette). CV_8UC1 of the
  // window's size, 255 where one of the geoms is drawn; a window larger than the offscreen buffer
  // is drawn in tiles. With `depth`, also their depth along the optical axis (CV_32FC1, metres,
  // 0 where none). Throws on an empty window or one above 16x the image's area.
  cv::Mat RenderSilhouette(World& world, int camera_id, int width, int height, const cv::Rect& window,
                           const std::vector<int>& geoms, cv::Mat* depth = nullptr);

  // The bare MuJoCo cost, for benchmarks: mjv_updateScene, mjr_render and
  // mjr_readPixels of RGB and raw depth, with no conversion or flip.
  void RenderRaw(World& world, int camera_id, int width, int height, unsigned char* rgb,
                 float* depth_buffer);

  int max_width() const;
  int max_height() const;
  // GL_RENDERER and GL_VERSION of the context in use.
  std::string gl_renderer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seeksim::sim

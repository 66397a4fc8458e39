#pragma once
// The GL buffers behind sim::Renderer: reading a pass's pixels back, and the label pass's own
// framebuffer. Internal to the renderer (renderer.cc); they use the current GL context.

#include <mujoco/mujoco.h>

#include <cstdint>
#include <vector>

#include "sim/gl_context.h"

namespace seeksim::sim {

// One pass's pixels as GL holds them, bottom row first: RGBA and packed depth when read directly,
// RGB and float depth through mjr_readPixels.
struct GlPixels {
  std::vector<unsigned char> colour;
  std::vector<float> depth;        // in [0, 1], from mjr_readPixels
  std::vector<uint32_t> packed;    // depth << 8 | stencil, from the direct read
  bool direct = false;

  int channels() const { return direct ? 4 : 3; }
  const unsigned char* colour_at(size_t pixel) const { return &colour[channels() * pixel]; }
  // The depth-buffer value in [0, 1] (Mesa's own conversion of a 24-bit depth, bit for bit).
  float depth01(size_t pixel) const { return direct ? Unpack(packed[pixel]) : depth[pixel]; }
  static float Unpack(uint32_t packed) {
    return static_cast<float>(static_cast<int32_t>(packed >> 8) * (1.0 / 0xffffff));
  }
};

// Reads MuJoCo's offscreen buffer. Directly, as RGBA and depth packed with the stencil, where the
// buffer is single-sampled with a 24-bit depth and 8-bit stencil: on llvmpipe that takes 0.2 ms of
// a 640x480 frame, where mjr_readPixels' RGB and float depth take 0.9 ms. Elsewhere (e.g. a
// multisampled buffer) through mjr_readPixels.
class PixelReader {
 public:
  PixelReader() = default;
  PixelReader(const GlContext& gl, const mjrContext& context);
  // The pass just drawn over `viewport`: colour, and depth unless `with_depth` is false.
  void Read(const mjrRect& viewport, bool with_depth, mjrContext& context, GlPixels& out) const;

 private:
  using BindFramebufferFn = void (*)(unsigned, unsigned);
  using ReadBufferFn = void (*)(unsigned);
  using ReadPixelsFn = void (*)(int, int, int, int, unsigned, unsigned, void*);
  unsigned fbo_ = 0;
  bool direct_ = false;
  BindFramebufferFn bind_ = nullptr;
  ReadBufferFn read_buffer_ = nullptr;
  ReadPixelsFn read_ = nullptr;
};

// A framebuffer of the image's own size for the label pass. MuJoCo's offscreen buffer is the
// model's offwidth x offheight (1280x960 in the shipped scenes), and llvmpipe's clearing and
// binning cost grows with the buffer, not the viewport: an empty 640x480 pass costs 1.04 ms in the
// large buffer, 0.59 ms in its own. It is also single-sampled whatever the model's offsamples, so
// no label is blended at an edge. Throws when the context lacks framebuffer objects.
class LabelFramebuffer {
 public:
  explicit LabelFramebuffer(const GlContext& gl);
  ~LabelFramebuffer();
  LabelFramebuffer(const LabelFramebuffer&) = delete;
  LabelFramebuffer& operator=(const LabelFramebuffer&) = delete;

  // Binds it for drawing at width x height, made or remade as needed.
  void Bind(int width, int height);
  // Its RGBA pixels, bottom row first; then binds MuJoCo's buffer `offscreen` again.
  void Read(GlPixels& out, unsigned offscreen) const;

 private:
  void Make(int width, int height);
  using GenFn = void (*)(int, unsigned*);
  using DeleteFn = void (*)(int, const unsigned*);
  using BindFn = void (*)(unsigned, unsigned);
  using StorageFn = void (*)(unsigned, unsigned, int, int);
  using AttachFn = void (*)(unsigned, unsigned, unsigned, unsigned);
  using StatusFn = unsigned (*)(unsigned);
  using ReadPixelsFn = void (*)(int, int, int, int, unsigned, unsigned, void*);
  using ReadBufferFn = void (*)(unsigned);
  GenFn gen_framebuffers_, gen_renderbuffers_;
  DeleteFn delete_framebuffers_, delete_renderbuffers_;
  BindFn bind_framebuffer_, bind_renderbuffer_;
  StorageFn storage_;
  AttachFn attach_;
  StatusFn status_;
  ReadPixelsFn read_pixels_;
  ReadBufferFn read_buffer_;
  unsigned fbo_ = 0, renderbuffers_[2] = {0, 0};
  int width_ = 0, height_ = 0;
};

}  // namespace seeksim::sim

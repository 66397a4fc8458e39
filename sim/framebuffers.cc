#include "sim/framebuffers.h"

#include <GL/gl.h>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

template <typename Fn>
Fn Required(const GlContext& gl, const char* name) {
  auto fn = reinterpret_cast<Fn>(gl.proc(name));
  SEEKSIM_THROW_UNLESS(fn != nullptr, "GL entry point " << name << " is missing (GL: " << gl.renderer_string() << ")");
  return fn;
}

}  // namespace

PixelReader::PixelReader(const GlContext& gl, const mjrContext& context) : fbo_(context.offFBO) {
  using AttachmentParameterFn = void (*)(GLenum, GLenum, GLenum, GLint*);
  using GetErrorFn = GLenum (*)();
  bind_ = reinterpret_cast<BindFramebufferFn>(gl.proc("glBindFramebuffer"));
  read_buffer_ = reinterpret_cast<ReadBufferFn>(gl.proc("glReadBuffer"));
  read_ = reinterpret_cast<ReadPixelsFn>(gl.proc("glReadPixels"));
  auto attachment = reinterpret_cast<AttachmentParameterFn>(gl.proc("glGetFramebufferAttachmentParameteriv"));
  auto get_error = reinterpret_cast<GetErrorFn>(gl.proc("glGetError"));
  if (!bind_ || !read_buffer_ || !read_ || !attachment || !get_error || context.offSamples != 0) return;
  while (get_error() != GL_NO_ERROR) {
  }
  GLint depth_bits = 0, stencil_bits = 0;
  bind_(GL_READ_FRAMEBUFFER, fbo_);
  attachment(GL_READ_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits);
  attachment(GL_READ_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil_bits);
  direct_ = get_error() == GL_NO_ERROR && depth_bits == 24 && stencil_bits == 8;
}

void PixelReader::Read(const mjrRect& viewport, bool with_depth, mjrContext& context, GlPixels& out) const {
  const size_t n = static_cast<size_t>(viewport.width) * viewport.height;
  out.direct = direct_;
  out.colour.resize(out.channels() * n);
  if (!direct_) {
    if (with_depth) out.depth.resize(n);
    mjr_readPixels(out.colour.data(), with_depth ? out.depth.data() : nullptr, viewport, &context);
    return;
  }
  bind_(GL_READ_FRAMEBUFFER, fbo_);
  read_buffer_(GL_COLOR_ATTACHMENT0);
  read_(viewport.left, viewport.bottom, viewport.width, viewport.height, GL_RGBA, GL_UNSIGNED_BYTE, out.colour.data());
  if (!with_depth) return;
  out.packed.resize(n);
  read_(viewport.left, viewport.bottom, viewport.width, viewport.height, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8,
        out.packed.data());
}

LabelFramebuffer::LabelFramebuffer(const GlContext& gl)
    : gen_framebuffers_(Required<GenFn>(gl, "glGenFramebuffers")),
      gen_renderbuffers_(Required<GenFn>(gl, "glGenRenderbuffers")),
      delete_framebuffers_(Required<DeleteFn>(gl, "glDeleteFramebuffers")),
      delete_renderbuffers_(Required<DeleteFn>(gl, "glDeleteRenderbuffers")),
      bind_framebuffer_(Required<BindFn>(gl, "glBindFramebuffer")),
      bind_renderbuffer_(Required<BindFn>(gl, "glBindRenderbuffer")),
      storage_(Required<StorageFn>(gl, "glRenderbufferStorage")),
      attach_(Required<AttachFn>(gl, "glFramebufferRenderbuffer")),
      status_(Required<StatusFn>(gl, "glCheckFramebufferStatus")),
      read_pixels_(Required<ReadPixelsFn>(gl, "glReadPixels")),
      read_buffer_(Required<ReadBufferFn>(gl, "glReadBuffer")) {}

LabelFramebuffer::~LabelFramebuffer() {
  if (fbo_ == 0) return;
  delete_framebuffers_(1, &fbo_);
  delete_renderbuffers_(2, renderbuffers_);
}

void LabelFramebuffer::Bind(int width, int height) {
  if (fbo_ == 0 || width != width_ || height != height_) Make(width, height);
  bind_framebuffer_(GL_FRAMEBUFFER, fbo_);
}

void LabelFramebuffer::Read(GlPixels& out, unsigned offscreen) const {
  out.direct = true;
  out.colour.resize(out.channels() * static_cast<size_t>(width_) * height_);
  bind_framebuffer_(GL_FRAMEBUFFER, fbo_);
  read_buffer_(GL_COLOR_ATTACHMENT0);
  read_pixels_(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out.colour.data());
  bind_framebuffer_(GL_FRAMEBUFFER, offscreen);
}

void LabelFramebuffer::Make(int width, int height) {
  if (fbo_ == 0) {
    gen_framebuffers_(1, &fbo_);
    gen_renderbuffers_(2, renderbuffers_);
  }
  bind_renderbuffer_(GL_RENDERBUFFER, renderbuffers_[0]);
  storage_(GL_RENDERBUFFER, GL_RGBA8, width, height);
  bind_renderbuffer_(GL_RENDERBUFFER, renderbuffers_[1]);
  storage_(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  bind_framebuffer_(GL_FRAMEBUFFER, fbo_);
  attach_(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
  attach_(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
  const GLenum status = status_(GL_FRAMEBUFFER);
  SEEKSIM_THROW_UNLESS(status == GL_FRAMEBUFFER_COMPLETE, "the label pass's " << width << "x" << height
                                                             << " framebuffer is incomplete (status " << status << ")");
  width_ = width;
  height_ = height;
}

}  // namespace seeksim::sim

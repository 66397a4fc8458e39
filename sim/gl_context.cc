#include "sim/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <vector>

#include "sim/check.h"

// Both back-ends are opened with dlopen, never linked: a process that only
// uses OSMesa does not pull in EGL (and the reverse), so MuJoCo's own GL
// loader sees exactly one provider, and a missing library is a clear error.

namespace seeksim::sim {
namespace {

constexpr GLenum kGlRenderer = 0x1F01;
constexpr GLenum kGlVersion = 0x1F02;
using GetStringFn = const unsigned char* (*)(GLenum);

void* OpenLibrary(const std::vector<const char*>& names, const char* what) {
  std::string tried;
  for (const char* name : names) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_GLOBAL)) return handle;
    tried += std::string(tried.empty() ? "" : ", ") + name;
  }
  SEEKSIM_THROW("cannot open " << what << " (tried " << tried
                                             << "); install it or choose another SEEKSIM_GL");
}

template <typename Fn>
Fn Symbol(void* library, const char* name) {
  auto fn = reinterpret_cast<Fn>(dlsym(library, name));
  SEEKSIM_THROW_UNLESS(fn != nullptr, "GL library lacks the symbol " << name);
  return fn;
}

void* OpenOsmesa() {
  return OpenLibrary({"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"},
                     "OSMesa (Debian package libosmesa6)");
}
void* OpenEgl() { return OpenLibrary({"libEGL.so.1", "libEGL.so"}, "EGL (Debian package libegl1)"); }

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext()
      : GlContext(reinterpret_cast<ProcAddressFn>(dlsym(OpenOsmesa(), "OSMesaGetProcAddress"))) {
    library_ = OpenOsmesa();
    auto create = Symbol<decltype(&OSMesaCreateContextExt)>(library_, "OSMesaCreateContextExt");
    make_current_ = Symbol<decltype(&OSMesaMakeCurrent)>(library_, "OSMesaMakeCurrent");
    destroy_ = Symbol<decltype(&OSMesaDestroyContext)>(library_, "OSMesaDestroyContext");
    context_ = create(OSMESA_RGBA, 24, 8, 0, nullptr);
    SEEKSIM_THROW_UNLESS(context_ != nullptr, "OSMesaCreateContextExt failed (RGBA, 24-bit depth)");
    // MuJoCo renders into its own offscreen framebuffer; this buffer only backs the context.
    buffer_.resize(kSide * kSide * 4);
    MakeCurrent();
  }
  ~OsmesaContext() override {
    if (context_) destroy_(context_);
  }
  GlBackend backend() const override { return GlBackend::kOsmesa; }
  void MakeCurrent() override {
    SEEKSIM_THROW_UNLESS(make_current_(context_, buffer_.data(), 0x1401 /*GL_UNSIGNED_BYTE*/,
                                       kSide, kSide),
                         "OSMesaMakeCurrent failed");
  }

 private:
  static constexpr int kSide = 16;
  void* library_ = nullptr;
  OSMesaContext context_ = nullptr;
  decltype(&OSMesaMakeCurrent) make_current_ = nullptr;
  decltype(&OSMesaDestroyContext) destroy_ = nullptr;
  std::vector<unsigned char> buffer_;
};

class EglContext final : public GlContext {
 public:
  EglContext()
      : GlContext(reinterpret_cast<ProcAddressFn>(dlsym(OpenEgl(), "eglGetProcAddress"))) {
    library_ = OpenEgl();
    auto get_proc = Symbol<PFNEGLGETPROCADDRESSPROC>(library_, "eglGetProcAddress");
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(get_proc("eglQueryDevicesEXT"));
    auto platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(get_proc("eglGetPlatformDisplayEXT"));
    SEEKSIM_THROW_UNLESS(query_devices && platform_display,
                         "EGL lacks EGL_EXT_device_enumeration / EGL_EXT_platform_device: "
                         "no EGL device can be used (set SEEKSIM_GL=osmesa)");
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    SEEKSIM_THROW_UNLESS(query_devices(16, devices, &count) && count > 0,
                         "no EGL device found (set SEEKSIM_GL=osmesa for software rendering)");
    auto initialize = Symbol<PFNEGLINITIALIZEPROC>(library_, "eglInitialize");
    auto choose = Symbol<PFNEGLCHOOSECONFIGPROC>(library_, "eglChooseConfig");
    auto bind_api = Symbol<PFNEGLBINDAPIPROC>(library_, "eglBindAPI");
    auto create = Symbol<PFNEGLCREATECONTEXTPROC>(library_, "eglCreateContext");
    make_current_ = Symbol<PFNEGLMAKECURRENTPROC>(library_, "eglMakeCurrent");
    // Take the first device that initializes and offers an OpenGL config.
    std::string failures;
    for (EGLint i = 0; i < count && context_ == EGL_NO_CONTEXT; ++i) {
      display_ = platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      EGLint major = 0, minor = 0;
      if (display_ == EGL_NO_DISPLAY || !initialize(display_, &major, &minor)) {
        failures += " device " + std::to_string(i) + ": eglInitialize failed;";
        continue;
      }
      const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                   EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                   EGL_NONE};
      EGLConfig config;
      EGLint configs = 0;
      if (!choose(display_, attributes, &config, 1, &configs) || configs < 1 ||
          !bind_api(EGL_OPENGL_API)) {
        failures += " device " + std::to_string(i) + ": no RGBA8/depth24 OpenGL config;";
        continue;
      }
      context_ = create(display_, config, EGL_NO_CONTEXT, nullptr);
      if (context_ == EGL_NO_CONTEXT) failures += " device " + std::to_string(i) + ": no context;";
    }
    SEEKSIM_THROW_UNLESS(context_ != EGL_NO_CONTEXT,
                         "no EGL device gives an OpenGL context:" << failures
                                                                  << " (set SEEKSIM_GL=osmesa)");
    MakeCurrent();
  }
  GlBackend backend() const override { return GlBackend::kEgl; }
  void MakeCurrent() override {
    // Surfaceless: MuJoCo draws into its own framebuffer object.
    SEEKSIM_THROW_UNLESS(make_current_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_),
                         "eglMakeCurrent (surfaceless) failed");
  }

 private:
  void* library_ = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  PFNEGLMAKECURRENTPROC make_current_ = nullptr;
};

}  // namespace

GlBackend ParseGlBackend(const std::string& name) {
  if (name == "osmesa") return GlBackend::kOsmesa;
  if (name == "egl") return GlBackend::kEgl;
  SEEKSIM_THROW("SEEKSIM_GL='" << name << "' is not a GL backend (use osmesa or egl)");
}

GlBackend GlBackendFromEnvironment() {
  const char* value = std::getenv("SEEKSIM_GL");
  return (value == nullptr || *value == '\0') ? GlBackend::kOsmesa : ParseGlBackend(value);
}

std::string GlBackendName(GlBackend backend) {
  return backend == GlBackend::kEgl ? "egl" : "osmesa";
}

GlContext::GlProc GlContext::proc(const char* name) const { return get_proc_ ? get_proc_(name) : nullptr; }

std::string GlContext::renderer_string() const {
  auto get_string = reinterpret_cast<GetStringFn>(proc("glGetString"));
  if (get_string == nullptr) return "unknown";
  const unsigned char* renderer = get_string(kGlRenderer);
  const unsigned char* version = get_string(kGlVersion);
  return std::string(renderer ? reinterpret_cast<const char*>(renderer) : "?") + ", GL " +
         (version ? reinterpret_cast<const char*>(version) : "?");
}

std::unique_ptr<GlContext> MakeGlContext(GlBackend backend) {
  if (backend == GlBackend::kEgl) return std::make_unique<EglContext>();
  return std::make_unique<OsmesaContext>();
}

GlContext& SharedGlContext() {
  static std::unique_ptr<GlContext> context = MakeGlContext(GlBackendFromEnvironment());
  context->MakeCurrent();
  return *context;
}

}  // namespace seeksim::sim

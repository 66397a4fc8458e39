#pragma once
// A headless OpenGL context for MuJoCo's renderer: OSMesa (software, always
// available) or EGL (a GPU, or Mesa's software device). Chosen at run time by
// SEEKSIM_GL=osmesa|egl (default osmesa). One context per process is made on
// first use and reused by every Renderer on the creating thread. A process
// uses one back-end only: MuJoCo resolves its GL entry points once.
// On a machine without a GPU, Mesa's EGL offers a software device
// (llvmpipe), so SEEKSIM_GL=egl also works there.

#include <memory>
#include <string>

namespace seeksim::sim {

enum class GlBackend { kOsmesa, kEgl };

// Parses "osmesa" / "egl"; throws seeksim::Error on anything else.
GlBackend ParseGlBackend(const std::string& name);
// The backend SEEKSIM_GL asks for (osmesa when unset).
GlBackend GlBackendFromEnvironment();
std::string GlBackendName(GlBackend backend);

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  virtual GlBackend backend() const = 0;
  // Makes the context current on the calling thread.
  virtual void MakeCurrent() = 0;
  // GL_RENDERER and GL_VERSION strings (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
  std::string renderer_string() const;
  // The back-end's entry point `name` (e.g. "glReadPixels"), or nullptr.
  using GlProc = void (*)();
  GlProc proc(const char* name) const;

 protected:
  using ProcAddressFn = void (*(*)(const char*))();
  explicit GlContext(ProcAddressFn get_proc) : get_proc_(get_proc) {}

 private:
  ProcAddressFn get_proc_;
};

// The process-wide context for the backend SEEKSIM_GL names, made current.
// Throws seeksim::Error with one clear sentence when the backend is unavailable
// (no OSMesa library, no EGL device, no suitable config).
GlContext& SharedGlContext();

// A fresh context of the given backend (tests of the failure messages).
std::unique_ptr<GlContext> MakeGlContext(GlBackend backend);

}  // namespace seeksim::sim

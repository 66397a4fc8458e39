#include "sim/video_file.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::sim {
namespace {

using OpenFn = void* (*)(const char*, double, int, int);
using WriteFn = int (*)(void*, const cv::Mat*);
using CloseFn = void (*)(void*);

struct Plugin {
  OpenFn open = nullptr;
  WriteFn write = nullptr;
  CloseFn close = nullptr;
  std::string error;  // why it could not be loaded, or empty
};

// Loaded once per process, and kept (videoio's libraries are not made to be unloaded).
const Plugin& LoadPlugin() {
  static Plugin plugin;
  static std::once_flag once;
  std::call_once(once, [] {
    void* handle = dlopen(SEEKSIM_VIDEO_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = dlerror();
      plugin.error = why ? why : "dlopen failed";
      return;
    }
    plugin.open = reinterpret_cast<OpenFn>(dlsym(handle, "seeksim_video_open"));
    plugin.write = reinterpret_cast<WriteFn>(dlsym(handle, "seeksim_video_write"));
    plugin.close = reinterpret_cast<CloseFn>(dlsym(handle, "seeksim_video_close"));
    if (!plugin.open || !plugin.write || !plugin.close) plugin.error = "it lacks the seeksim_video_* functions";
  });
  return plugin;
}

}  // namespace

struct VideoFile::Impl {
  const Plugin* plugin = nullptr;
  void* writer = nullptr;
  std::string path, partial;
  cv::Size size;
};

std::string VideoFile::PluginPath() { return SEEKSIM_VIDEO_PLUGIN; }

VideoFile::VideoFile(const std::string& path, double fps, cv::Size size) : impl_(std::make_unique<Impl>()) {
  const Plugin& plugin = LoadPlugin();
  SEEKSIM_THROW_UNLESS(plugin.error.empty(), "cannot write the video " << path << ": the video plugin "
                                                 << SEEKSIM_VIDEO_PLUGIN << " cannot be loaded (" << plugin.error << ")");
  SEEKSIM_THROW_UNLESS(fps > 0 && size.width > 0 && size.height > 0,
                       "cannot write the video " << path << " at " << fps << " fps, " << size.width << "x" << size.height);
  impl_->plugin = &plugin;
  impl_->path = path;
  impl_->partial = OutputTemporaryPath(path, "", ".partial.mp4");
  impl_->size = size;
  impl_->writer = plugin.open(impl_->partial.c_str(), fps, size.width, size.height);
  SEEKSIM_THROW_UNLESS(impl_->writer != nullptr,
                       "cannot write the video " << impl_->partial << " (OpenCV's FFMPEG back-end refused it)");
}

VideoFile::~VideoFile() {
  if (impl_->writer == nullptr) return;
  impl_->plugin->close(impl_->writer);
  std::error_code ec;
  std::filesystem::remove(impl_->partial, ec);  // unfinished: never left behind
}

void VideoFile::Write(const cv::Mat& bgr) {
  SEEKSIM_THROW_UNLESS(impl_->writer != nullptr, "video " << impl_->path << " is already finished");
  SEEKSIM_THROW_UNLESS(bgr.type() == CV_8UC3 && bgr.size() == impl_->size,
                       "video " << impl_->path << ": a frame must be BGR of " << impl_->size.width << "x"
                                << impl_->size.height);
  SEEKSIM_THROW_UNLESS(impl_->plugin->write(impl_->writer, &bgr) == 0, "video " << impl_->partial << ": the encoder failed");
}

void VideoFile::Finish() {
  SEEKSIM_THROW_UNLESS(impl_->writer != nullptr, "video " << impl_->path << " is already finished");
  impl_->plugin->close(impl_->writer);
  impl_->writer = nullptr;
  CommitTemporaryFile(impl_->partial, impl_->path, true, "the encoder left no video");
}

}  // namespace seeksim::sim

#pragma once
// sim::VideoFile writes an MP4 video frame by frame under PATH.partial.mp4 and renames it to PATH
// when finished; a video left unfinished (an error, a stopped session) is removed.
//
// The encoder is OpenCV's videoio (its FFmpeg back-end), which this process loads only when it
// first opens a video: from the seeksim_video plugin (video_plugin.cc), built beside the
// executable. Linked in, videoio brings 243 shared libraries and about 0.3 s to the start of every
// seeksim process (CLI tests, dataset workers), though only interaction sessions write video.

#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace seeksim::sim {

class VideoFile {
 public:
  // Throws seeksim::Error naming the file when the plugin cannot be loaded or the encoder refuses
  // the file, the rate (> 0) or the size.
  VideoFile(const std::string& path, double fps, cv::Size size);
  ~VideoFile();
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;

  // One BGR frame of the size given.
  void Write(const cv::Mat& bgr);
  // Closes the file and renames it to its path.
  void Finish();

  // The plugin's path (for messages and tests).
  static std::string PluginPath();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace seeksim::sim

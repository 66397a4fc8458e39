// The seeksim_video plugin: OpenCV's video writer behind three C functions, loaded by
// sim::VideoFile (video_file.cc) with dlopen, so that only a process that writes video loads
// videoio and the libraries it needs.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

extern "C" {

// An open writer, or nullptr when the encoder refuses the file, rate or size.
void* seeksim_video_open(const char* path, double fps, int width, int height) {
  try {
    auto* writer = new cv::VideoWriter(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                                       cv::Size(width, height));
    if (writer->isOpened()) return writer;
    delete writer;
  } catch (const cv::Exception&) {
  }
  return nullptr;
}

// 0 on success, -1 when the encoder threw.
int seeksim_video_write(void* writer, const cv::Mat* bgr) {
  try {
    static_cast<cv::VideoWriter*>(writer)->write(*bgr);
    return 0;
  } catch (const cv::Exception&) {
    return -1;
  }
}

void seeksim_video_close(void* writer) { delete static_cast<cv::VideoWriter*>(writer); }
}

#include "sim/rgbd_frame.h"

#include "sim/check.h"

namespace seeksim::sim {

SensorFrame CropFrame(const SensorFrame& frame, const cv::Rect& roi) {
  const cv::Rect r = roi & cv::Rect(0, 0, frame.width(), frame.height());
  SEEKSIM_THROW_UNLESS(!r.empty(), "crop: region " << roi << " lies outside the " << frame.width() << "x" << frame.height() << " frame");
  SensorFrame c = frame;
  c.rgb = frame.rgb(r);
  c.depth = frame.depth(r);
  c.intrinsics.width = r.width;
  c.intrinsics.height = r.height;
  c.intrinsics.cx -= r.x;
  c.intrinsics.cy -= r.y;
  return c;
}

}  // namespace seeksim::sim

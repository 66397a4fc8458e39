#include <pcl/PCLPointCloud2.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

#include "scenarios/datasets/frame_readers.h"
#include "sim/check.h"
#include "sim/point_cloud.h"

namespace seeksim::scenarios::frame_readers {
namespace {

// A field's value of point i as a double (x, y, z) or its raw 32 bits (colour, label).
struct PcdField {
  int offset = -1;
  std::uint8_t datatype = 0;
  bool present() const { return offset >= 0; }
};

PcdField FindField(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  for (const pcl::PCLPointField& f : cloud.fields) {
    if (f.name == name) return {static_cast<int>(f.offset), f.datatype};
  }
  return {};
}

// Least squares u = f * a + c over the valid points; returns {f, c, rms px}.
std::array<double, 3> FitAxis(const std::vector<std::array<double, 2>>& samples) {
  double n = 0, sa = 0, su = 0, saa = 0, sau = 0;
  for (const auto& [a, u] : samples) {
    n += 1;
    sa += a;
    su += u;
    saa += a * a;
    sau += a * u;
  }
  const double det = n * saa - sa * sa;
  if (n < 10 || std::abs(det) < 1e-12) return {0, 0, INFINITY};
  const double f = (n * sau - sa * su) / det, c = (su - f * sa) / n;
  double e = 0;
  for (const auto& [a, u] : samples) e += (f * a + c - u) * (f * a + c - u);
  return {f, c, std::sqrt(e / n)};
}

}  // namespace

CapturedFrame ReadPcdFrame(const FrameFileOptions& o) {
  pcl::PCLPointCloud2 cloud;
  sim::LoadPcd(o.path, cloud);
  SEEKSIM_THROW_UNLESS(cloud.height > 1 && cloud.width > 1,
                       o.path << ": the cloud is not organized (" << cloud.width << " x " << cloud.height
                              << " points); a frame needs one point per pixel");
  const PcdField x = FindField(cloud, "x"), y = FindField(cloud, "y"), z = FindField(cloud, "z");
  SEEKSIM_THROW_UNLESS(x.present() && y.present() && z.present(), o.path << ": the cloud has no x, y and z fields");
  for (const PcdField& f : {x, y, z}) {
    SEEKSIM_THROW_UNLESS(f.datatype == pcl::PCLPointField::FLOAT32, o.path << ": x, y and z must be 32-bit floats");
  }
  PcdField colour = FindField(cloud, "rgba");
  if (!colour.present()) colour = FindField(cloud, "rgb");
  const PcdField label = FindField(cloud, "label");
  for (const PcdField& f : {x, y, z, colour, label}) {
    SEEKSIM_THROW_UNLESS(!f.present() || f.offset + 4 <= static_cast<int>(cloud.point_step),
                         o.path << ": a field lies past the point's " << cloud.point_step << " bytes");
  }
  const int W = static_cast<int>(cloud.width), H = static_cast<int>(cloud.height);
  SEEKSIM_THROW_UNLESS(cloud.data.size() >= static_cast<size_t>(W) * H * cloud.point_step, o.path << ": the cloud's data is truncated");
  CapturedFrame out;
  out.has_colour = colour.present();
  out.frame.depth = cv::Mat(H, W, CV_32FC1);
  out.frame.rgb = cv::Mat(H, W, CV_8UC3, cv::Scalar(128, 128, 128));
  if (label.present()) out.labels = cv::Mat(H, W, CV_32SC1);
  std::vector<std::array<double, 2>> us, vs;
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      const std::uint8_t* p = cloud.data.data() + (static_cast<size_t>(r) * W + c) * cloud.point_step;
      float px, py, pz;
      std::memcpy(&px, p + x.offset, 4);
      std::memcpy(&py, p + y.offset, 4);
      std::memcpy(&pz, p + z.offset, 4);
      const bool valid = std::isfinite(px) && std::isfinite(py) && std::isfinite(pz) && pz > 0;
      out.frame.depth.at<float>(r, c) = valid ? pz : NAN;
      if (valid && (r % 4 == 0) && (c % 4 == 0)) {
        us.push_back({px / pz, static_cast<double>(c)});
        vs.push_back({py / pz, static_cast<double>(r)});
      }
      if (colour.present()) {
        std::uint32_t bits;
        std::memcpy(&bits, p + colour.offset, 4);
        out.frame.rgb.at<cv::Vec3b>(r, c) = cv::Vec3b((bits >> 16) & 0xff, (bits >> 8) & 0xff, bits & 0xff);
      }
      if (label.present()) {
        std::uint32_t l;
        std::memcpy(&l, p + label.offset, 4);
        out.labels.at<int>(r, c) = static_cast<int>(l);
      }
    }
  }
  SEEKSIM_THROW_UNLESS(!us.empty(), o.path << ": the cloud has no valid point (every z is NaN or <= 0)");
  std::array<double, 4> K;
  std::string source;
  if (o.K || !o.intrinsics.empty()) {
    const IntrinsicsFile in = FindIntrinsics(o, o.path);
    K = in.K;
    source = in.source;
  } else {
    const std::array<double, 3> fu = FitAxis(us), fv = FitAxis(vs);
    const double rms = std::max(fu[2], fv[2]);
    SEEKSIM_THROW_UNLESS(rms < 0.5 && fu[0] > 0 && fv[0] > 0,
                         o.path << ": the points are not a pinhole projection of their pixels in the optical frame (fit rms "
                                << ExactNumber(rms) << " px); a cloud in another frame (a seeksim cloud.pcd is in the robot's base "
                                                "frame) needs --K fx,fy,cx,cy, or read the frame folder instead");
    K = {fu[0], fv[0], fu[1], fv[1]};
    std::ostringstream s;
    s.precision(3);
    s << "a fit to the points (rms " << rms << " px)";
    source = s.str();
  }
  out.frame.intrinsics = MakeIntrinsics(K, cv::Size(W, H));
  std::ostringstream d;
  d << "organized PCD " << o.path << " (" << W << "x" << H << (colour.present() ? ", colour" : ", no colour")
    << (label.present() ? ", labels" : "") << "), " << KText(K) << " from " << source;
  out.description = d.str();
  return out;
}

}  // namespace seeksim::scenarios::frame_readers

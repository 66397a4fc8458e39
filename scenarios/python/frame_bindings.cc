// Frame: rgb (H x W x 3 uint8), depth (H x W float32, metres, NaN = no return) and labels (H x W int32,
// body ids, -1 = background; renders only) as read-only NumPy arrays over the frame's own memory; K,
// X_BC, the camera's name and time; cloud() the valid points. A Frame is also made from a user's
// arrays (copied and checked), for the detectors.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include <cmath>
#include <string>

#include "scenarios/python/bindings.h"
#include "scenarios/python/frame.h"
#include "sim/check.h"
#include "sim/point_cloud.h"

namespace seeksim::python {
namespace {

// `image` as a read-only array whose base is the Python Frame `owner` (its memory stays alive with it).
py::array Share(const cv::Mat& image, py::dtype dtype, int channels, py::handle owner, const char* what) {
  SEEKSIM_THROW_UNLESS(!image.empty(), "Frame." << what << ": this frame has none");
  std::vector<py::ssize_t> shape{image.rows, image.cols};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(image.step[0]), static_cast<py::ssize_t>(image.step[1])};
  if (channels > 1) {
    shape.push_back(channels);
    strides.push_back(static_cast<py::ssize_t>(image.elemSize1()));
  }
  py::array a(dtype, shape, strides, image.data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// `array` checked as `what` of `dtype` with `dims` dimensions (the last of size `last` when given), C-ordered.
py::array Checked(const py::array& array, const py::dtype& dtype, int dims, int last, const char* what) {
  SEEKSIM_THROW_UNLESS(array.dtype().kind() == dtype.kind() && array.dtype().itemsize() == dtype.itemsize(),
                       "Frame: " << what << " must be of dtype " << dtype.attr("name").cast<std::string>() << ", not "
                                 << array.dtype().attr("name").cast<std::string>());
  SEEKSIM_THROW_UNLESS(array.ndim() == dims, "Frame: " << what << " must have " << dims << " dimensions, not " << array.ndim());
  if (last > 0) {
    SEEKSIM_THROW_UNLESS(array.shape(dims - 1) == last,
                         "Frame: " << what << "'s last dimension must be " << last << ", not " << array.shape(dims - 1));
  }
  SEEKSIM_THROW_UNLESS(array.shape(0) > 0 && array.shape(1) > 0, "Frame: " << what << " is empty");
  return py::array::ensure(array, py::array::c_style);
}

Frame FromArrays(const py::array& rgb, const py::array& depth, const Eigen::Matrix3d& K, const Eigen::Matrix4d& X_BC,
                 const std::string& camera, double time) {
  const py::array c = Checked(rgb, py::dtype::of<std::uint8_t>(), 3, 3, "rgb");
  const py::array d = Checked(depth, py::dtype::of<float>(), 2, 0, "depth");
  SEEKSIM_THROW_UNLESS(c.shape(0) == d.shape(0) && c.shape(1) == d.shape(1),
                       "Frame: rgb is " << c.shape(1) << " x " << c.shape(0) << " pixels but depth " << d.shape(1) << " x " << d.shape(0));
  SEEKSIM_THROW_UNLESS(K.allFinite() && K(0, 0) > 0 && K(1, 1) > 0 && K(2, 2) == 1 && K(1, 0) == 0 && K(2, 0) == 0 && K(2, 1) == 0,
                       "Frame: K must be [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0");
  SEEKSIM_THROW_UNLESS(X_BC.allFinite() && X_BC.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)) &&
                           (X_BC.topLeftCorner<3, 3>().transpose() * X_BC.topLeftCorner<3, 3>()).isApprox(Eigen::Matrix3d::Identity(), 1e-6),
                       "Frame: X_BC must be a rigid transform (a rotation, a translation, bottom row [0 0 0 1])");
  SEEKSIM_THROW_UNLESS(std::isfinite(time), "Frame: time must be finite");
  sim::SensorFrame f;
  const int h = static_cast<int>(c.shape(0)), w = static_cast<int>(c.shape(1));
  f.rgb = cv::Mat(h, w, CV_8UC3, const_cast<void*>(c.data())).clone();
  f.depth = cv::Mat(h, w, CV_32FC1, const_cast<void*>(d.data())).clone();
  f.intrinsics.width = w;
  f.intrinsics.height = h;
  f.intrinsics.fx = K(0, 0);
  f.intrinsics.fy = K(1, 1);
  f.intrinsics.cx = K(0, 2);
  f.intrinsics.cy = K(1, 2);
  f.X_BC.matrix() = X_BC;
  f.camera = camera;
  f.time = time;
  return Frame::Sensor(f);
}

py::array Cloud(const Frame& self, const std::string& in) {
  SEEKSIM_THROW_UNLESS(in == "camera" || in == "base", "Frame.cloud: frame must be 'camera' or 'base', not '" << in << "'");
  const sim::PointCloud::Ptr cloud = in == "camera" ? sim::CloudInCamera(*self.frame) : sim::CloudInBase(*self.frame);
  std::vector<float> xyz;
  xyz.reserve(cloud->size() * 3);
  for (const auto& p : cloud->points) {
    if (!std::isfinite(p.z)) continue;
    xyz.insert(xyz.end(), {p.x, p.y, p.z});
  }
  py::array_t<float> out({static_cast<py::ssize_t>(xyz.size() / 3), static_cast<py::ssize_t>(3)});
  std::copy(xyz.begin(), xyz.end(), out.mutable_data());
  return out;
}

}  // namespace

void BindFrame(py::module_& m) {
  py::class_<Frame>(m, "Frame", "An RGB-D frame; its images are read-only NumPy arrays over the frame's memory")
      .def(py::init(&FromArrays), py::arg("rgb"), py::arg("depth"), py::arg("K"), py::arg("X_BC") = Eigen::Matrix4d(Eigen::Matrix4d::Identity()),
           py::arg("camera") = "", py::arg("time") = 0.0,
           "A frame of a user's images (copied): rgb H x W x 3 uint8 (R, G, B), depth H x W float32 metres (NaN = none)")
      .def_property_readonly("rgb", [](py::object self) {
        return Share(self.cast<const Frame&>().frame->rgb, py::dtype::of<std::uint8_t>(), 3, self, "rgb");
      })
      .def_property_readonly("depth", [](py::object self) {
        return Share(self.cast<const Frame&>().frame->depth, py::dtype::of<float>(), 1, self, "depth");
      })
      .def_property_readonly("labels", [](py::object self) {
        const Frame& f = self.cast<const Frame&>();
        SEEKSIM_THROW_UNLESS(f.has_labels, "Frame.labels: a sensor frame has no labels (ground truth comes only with a render)");
        return Share(f.frame->body_labels, py::dtype::of<std::int32_t>(), 1, self, "labels");
      }, "body id per pixel, -1 = background (ground truth: renders only)")
      .def_property_readonly("geom_labels", [](py::object self) {
        const Frame& f = self.cast<const Frame&>();
        SEEKSIM_THROW_UNLESS(f.has_labels, "Frame.geom_labels: a sensor frame has no labels (ground truth comes only with a render)");
        return Share(f.frame->geom_labels, py::dtype::of<std::int32_t>(), 1, self, "geom_labels");
      }, "geom id per pixel, -1 = background (ground truth: renders only)")
      .def_property_readonly("has_labels", [](const Frame& f) { return f.has_labels; })
      .def_property_readonly("has_depth", [](const Frame& f) { return !f.frame->depth.empty(); },
                             "false for a colour-only camera (seed 001's ST12 hand camera)")
      .def_property_readonly("K", [](const Frame& f) { return Eigen::Matrix3d(f.frame->intrinsics.K()); })
      .def_property_readonly("X_BC", [](const Frame& f) { return Eigen::Matrix4d(f.frame->X_BC.matrix()); },
                             "the optical frame C (x right, y down, z forward) in the base frame B")
      .def_property_readonly("width", [](const Frame& f) { return f.frame->width(); })
      .def_property_readonly("height", [](const Frame& f) { return f.frame->height(); })
      .def_property_readonly("camera", [](const Frame& f) { return f.frame->camera; })
      .def_property_readonly("time", [](const Frame& f) { return f.frame->time; })
      .def("cloud", &Cloud, py::arg("frame") = "camera", "the valid points, N x 3 float32 metres, in 'camera' or 'base'")
      .def("__repr__", [](const Frame& f) {
        return "<seeksim.Frame " + std::to_string(f.frame->width()) + "x" + std::to_string(f.frame->height()) + " camera '" +
               f.frame->camera + "'>";
      });
}

}  // namespace seeksim::python

// Scene: a shipped scene or an MJCF file (scenarios/experiments/scene_frames.h), its cameras, and
// render(): the first render after Scene(name, seed) is the frame `seeksim render --seed seed`
// writes. close() frees the world and its renderer; a closed scene raises RuntimeError.

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>

#include "scenarios/experiments/scene_frames.h"
#include "scenarios/python/bindings.h"
#include "scenarios/python/frame.h"
#include "sim/check.h"

namespace seeksim::python {
namespace {

class Scene {
 public:
  Scene(const std::string& name_or_path, std::uint64_t seed) : scene_(std::make_unique<scenarios::SceneFrames>(name_or_path, seed)) {}
  scenarios::SceneFrames& open() const {
    if (!scene_) throw std::runtime_error("Scene: this scene is closed");
    return *scene_;
  }
  void close() { scene_.reset(); }
  bool closed() const { return !scene_; }

 private:
  std::unique_ptr<scenarios::SceneFrames> scene_;
};

}  // namespace

void BindScene(py::module_& m) {
  py::class_<Scene>(m, "Scene", "A shipped scene (baxter_drawer, st12_green_box, ...) or an MJCF file, at its keyframe")
      .def(py::init<const std::string&, std::uint64_t>(), py::arg("name_or_path"), py::arg("seed") = 0,
           "the sensor model's draws come from `seed`")
      .def_property_readonly("name", [](const Scene& s) { return s.open().info().name; })
      .def_property_readonly("path", [](const Scene& s) { return s.open().info().path; })
      .def_property_readonly("seed", [](const Scene& s) { return s.open().seed(); })
      .def_property_readonly("cameras", [](const Scene& s) { return s.open().cameras(); })
      .def_property_readonly("robot_camera", [](const Scene& s) { return s.open().info().robot_camera; })
      .def_property_readonly("default_noise", [](const Scene& s) { return s.open().info().default_noise; })
      .def_property_readonly("gl", [](const Scene& s) { return s.open().gl(); }, "the GL renderer")
      .def_property_readonly("closed", &Scene::closed)
      .def(
          "render",
          [](Scene& s, const std::string& camera, int width, int height, const std::optional<std::string>& noise) {
            return Frame::Rendered(s.open().Render(camera, width, height, noise.value_or("")));
          },
          py::arg("camera") = "", py::arg("width") = 640, py::arg("height") = 480, py::arg("noise") = py::none(),
          "camera: empty = the robot camera; noise: a preset (none, xtion, ...) or a preset .yaml file; None = the scene's")
      .def(
          "time_renders",
          [](Scene& s, const std::string& camera, int width, int height, const std::optional<std::string>& noise, int count) {
            SEEKSIM_THROW_UNLESS(count >= 1, "Scene.time_renders: count must be >= 1, not " << count);
            const auto t0 = std::chrono::steady_clock::now();
            for (int i = 0; i < count; ++i) s.open().Render(camera, width, height, noise.value_or(""));
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          },
          py::arg("camera") = "", py::arg("width") = 640, py::arg("height") = 480, py::arg("noise") = py::none(), py::arg("count") = 1,
          "seconds `count` renders take in C++ alone (the baseline of python -m seeksim.bench)")
      .def("close", &Scene::close)
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__", [](Scene& s, py::args) { s.close(); })
      .def("__repr__", [](const Scene& s) {
        return s.closed() ? std::string("<seeksim.Scene closed>") : "<seeksim.Scene '" + s.open().info().path + "'>";
      });
}

}  // namespace seeksim::python

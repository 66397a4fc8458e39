#pragma once
// sim::World owns one MuJoCo model and its data: loading (file or string),
// name lookups that throw on unknown names, stepping and simulated time.
//
// Frames: MuJoCo's world frame is the robot base frame (x forward, y left, z up).

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace seeksim::sim {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

class World {
 public:
  // Loads an MJCF file. Throws seeksim::Error naming the file and MuJoCo's
  // message when the file is missing or malformed.
  static World FromFile(const std::string& path);
  // Loads MJCF from a string (tests, generated scenes). `label` names it in errors.
  static World FromString(const std::string& xml, const std::string& label = "<string>");

  World(World&&) noexcept = default;
  World& operator=(World&&) noexcept = default;

  const mjModel& model() const { return *model_; }
  // Mutable model access for run-time randomization (body_pos, geom_size, light_*).
  mjModel& mutable_model() { return *model_; }
  const mjData& data() const { return *data_; }
  mjData& data() { return *data_; }
  const std::string& source() const { return source_; }
  // Whether any two geoms of the model can touch (see World(): when none can, collision detection is
  // switched off, which changes no motion). Decided at load from contype, conaffinity and which bodies
  // move: changing those later through mutable_model() is not supported.
  bool contacts_possible() const { return contacts_possible_; }

  // Lookups by name; each throws seeksim::Error naming the kind and the name.
  int body_id(const std::string& name) const;
  int geom_id(const std::string& name) const;
  int camera_id(const std::string& name) const;
  int site_id(const std::string& name) const;
  int joint_id(const std::string& name) const;
  int actuator_id(const std::string& name) const;
  int key_id(const std::string& name) const;
  std::string name_of(mjtObj type, int id) const;
  std::vector<std::string> camera_names() const;

  // Resets to the named keyframe (or to qpos0 with an empty name), sets every
  // joint position servo to hold its joint where it is, and runs mj_forward.
  void Reset(const std::string& keyframe = "");
  // Sets each position servo's target (ctrl) to its joint's current position.
  void HoldServos();
  // Advances physics by n steps. The robots' controllers compensate gravity:
  // before each step, the dofs of servo-driven joints get qfrc_applied =
  // qfrc_bias, as Baxter's and industrial arms' controllers do. Throws if the
  // state becomes non-finite or MuJoCo raised a warning (instability is an
  // error, not something to hide).
  void Step(int n = 1);
  void Forward();
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  // Pose of a body / site / camera in the world (= base) frame.
  Eigen::Isometry3d body_pose(int body) const;
  Eigen::Isometry3d site_pose(int site) const;
  // MuJoCo camera frame (x right, y up, looking along -z).
  Eigen::Isometry3d camera_pose_mujoco(int camera) const;

 private:
  World(MjModelPtr model, std::string source);
  void CheckState(const char* where) const;

  MjModelPtr model_;
  MjDataPtr data_;
  std::string source_;
  bool contacts_possible_ = true;
  // Position servos on hinge/slide joints: actuator id, joint qpos address, joint dof address.
  struct Servo {
    int actuator, qpos, dof;
  };
  std::vector<Servo> servos_;
};

// Pose from a MuJoCo position (3) and row-major rotation matrix (9).
Eigen::Isometry3d PoseFromMujoco(const mjtNum* pos, const mjtNum* mat);

}  // namespace seeksim::sim

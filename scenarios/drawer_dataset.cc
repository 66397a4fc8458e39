#include "scenarios/drawer_dataset.h"

#include <cmath>
#include <random>

#include "scenarios/scene_catalog.h"
#include "sim/arm.h"
#include "sim/check.h"
#include "sim/renderer.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios {
namespace {

// Optical-frame pose at `eye` looking at `target` with image up near world up.
Eigen::Isometry3d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);                                        // image down
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}

}  // namespace

std::vector<LabelledGraph> GenerateDrawerFrames(const DrawerDatasetOptions& o, std::ostream& log) {
  SEEKSIM_THROW_UNLESS(o.targets >= 0 && o.backgrounds >= 0 && o.targets + o.backgrounds > 0,
                       "drawer dataset: --train/--test/--backgrounds must give at least one frame");
  const SceneInfo scene = ResolveScene("baxter_drawer");
  sim::World world = LoadScene(scene);
  sim::Arm arm(world, scene.arm_joints, scene.robot_camera);
  const Eigen::VectorXd home = arm.joint_positions();
  const Eigen::Vector3d home_eye = arm.camera_pose().translation();
  sim::Renderer renderer(world);
  mjModel& m = world.mutable_model();
  const int cabinet = world.body_id("drawer_cabinet");
  // The cabinet's original geometry, restored after every frame.
  const std::vector<mjtNum> geom_size(m.geom_size, m.geom_size + 3 * m.ngeom), geom_pos(m.geom_pos, m.geom_pos + 3 * m.ngeom),
      site_pos(m.site_pos, m.site_pos + 3 * m.nsite), body_pos(m.body_pos, m.body_pos + 3 * m.nbody),
      body_quat(m.body_quat, m.body_quat + 4 * m.nbody);
  auto restore = [&] {
    std::copy(geom_size.begin(), geom_size.end(), m.geom_size);
    std::copy(geom_pos.begin(), geom_pos.end(), m.geom_pos);
    std::copy(site_pos.begin(), site_pos.end(), m.site_pos);
    std::copy(body_pos.begin(), body_pos.end(), m.body_pos);
    std::copy(body_quat.begin(), body_quat.end(), m.body_quat);
  };
  const int top_site = world.site_id("drawer_top_center");
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0, 1);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  sim::RenderOptions render;
  render.width = o.width;
  render.height = o.height;

  std::vector<LabelledGraph> frames;
  const int total = o.targets + o.backgrounds;
  int redraws = 0;
  for (int i = 0; i < total; ++i) {
    const bool present = i < o.targets;
    restore();
    world.Reset(scene.keyframe);
    Eigen::Vector3d look;
    if (present) {
      // Pose and size of the cabinet.
      const double scale = uniform(0.85, 1.15), yaw = uniform(-0.35, 0.35);
      m.body_pos[3 * cabinet + 0] = body_pos[3 * cabinet + 0] + uniform(-0.1, 0.15);
      m.body_pos[3 * cabinet + 1] = body_pos[3 * cabinet + 1] + uniform(-0.15, 0.15);
      m.body_quat[4 * cabinet + 0] = std::cos(yaw / 2);
      m.body_quat[4 * cabinet + 3] = std::sin(yaw / 2);
      for (int g = 0; g < m.ngeom; ++g) {
        if (m.geom_bodyid[g] != cabinet) continue;
        for (int k = 0; k < 3; ++k) m.geom_size[3 * g + k] *= scale, m.geom_pos[3 * g + k] *= scale;
      }
      for (int s = 0; s < m.nsite; ++s) {
        if (m.site_bodyid[s] == cabinet) {
          for (int k = 0; k < 3; ++k) m.site_pos[3 * s + k] *= scale;
        }
      }
      world.Forward();
      look = world.site_pose(top_site).translation() + Eigen::Vector3d(-0.15, 0, -0.15) * scale;
    } else {
      m.body_pos[3 * cabinet + 1] = 6.0;  // out of the workspace
      world.Forward();
      look = Eigen::Vector3d(uniform(0.8, 1.4), uniform(-0.5, 0.5), uniform(-0.93, -0.5));
    }
    // Viewpoint: the home eye moved by up to 10 cm, looking at the cabinet (or the scene).
    const Eigen::Vector3d eye = home_eye + Eigen::Vector3d(uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.08, 0.08));
    sim::IkOptions ik;
    ik.initial_guesses = {home};
    const sim::IkResult solution = arm.SolveIk(LookAt(eye, look), ik);
    if (!solution.solved()) {
      // Redraw this frame's randomization (the seed sequence stays deterministic).
      SEEKSIM_THROW_UNLESS(++redraws < 20 * total, "drawer dataset: the wrist camera cannot reach the sampled views");
      --i;
      continue;
    }
    arm.SetJointPositions(solution.q);
    sim::RgbdFrame frame = renderer.Render(world, world.camera_id(scene.robot_camera), render);
    std::mt19937_64 noise_rng(rng());
    sim::ApplySensorNoise(sim::SensorNoiseOptions::Xtion(), noise_rng, frame);
    LabelledGraph item{detector::graph::SceneGraph::Build(frame), {}, 0};
    item.segmentation_ms = item.graph.segmentation_ms;
    item.truth.present = present;
    if (present) {
      item.truth.top_centre_B = world.site_pose(top_site).translation();
      item.truth.front_normal_B = -world.body_pose(cabinet).linear().col(0);
      for (int k = 0; k < 3; ++k) {
        const int g = mj_name2id(&m, mjOBJ_GEOM, ("drawer_handle_" + std::to_string(k)).c_str());
        if (g >= 0) item.truth.handles_B.emplace_back(world.data().geom_xpos[3 * g], world.data().geom_xpos[3 * g + 1],
                                                      world.data().geom_xpos[3 * g + 2]);
      }
    }
    frames.push_back(std::move(item));
    if ((i + 1) % 10 == 0 || i + 1 == total) log << "  drawer frames: " << i + 1 << "/" << total << "\n" << std::flush;
  }
  restore();  // leave the model as loaded
  return frames;
}

}  // namespace seeksim::scenarios

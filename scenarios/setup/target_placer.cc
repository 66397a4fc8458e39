#include "scenarios/setup/target_placer.h"

#include <cmath>
#include <memory>
#include <random>

#include "scenarios/experiments/scene_catalog.h"
#include "scenarios/experiments/target_scene_file.h"
#include "scenarios/setup/hand_rig.h"
#include "sim/check.h"

namespace seeksim::scenarios {
namespace {

using Rng = std::mt19937_64;

double Uniform(Rng& rng, double a, double b) { return a + (b - a) * std::uniform_real_distribution<double>(0, 1)(rng); }


// The drawer cabinet: moved, turned about z and scaled to one of DrawerCabinetScales() (each a
// catalogued object of its own); its geometry is restored after every frame.
class DrawerPlacer final : public TargetPlacer {
 public:
  explicit DrawerPlacer(sim::World& world)
      : world_(world), m_(world.mutable_model()), cabinet_(world.body_id("drawer_cabinet")),
        top_site_(world.site_id("drawer_top_center")), geom_size_(m_.geom_size, m_.geom_size + 3 * m_.ngeom),
        geom_pos_(m_.geom_pos, m_.geom_pos + 3 * m_.ngeom), site_pos_(m_.site_pos, m_.site_pos + 3 * m_.nsite),
        body_pos_(m_.body_pos, m_.body_pos + 3 * m_.nbody), body_quat_(m_.body_quat, m_.body_quat + 4 * m_.nbody) {}

  void Restore() override {
    std::copy(geom_size_.begin(), geom_size_.end(), m_.geom_size);
    std::copy(geom_pos_.begin(), geom_pos_.end(), m_.geom_pos);
    std::copy(site_pos_.begin(), site_pos_.end(), m_.site_pos);
    std::copy(body_pos_.begin(), body_pos_.end(), m_.body_pos);
    std::copy(body_quat_.begin(), body_quat_.end(), m_.body_quat);
  }

  Eigen::Vector3d Place(bool present, Rng& rng) override {
    if (!present) {
      m_.body_pos[3 * cabinet_ + 1] = 6.0;  // out of the workspace
      world_.Forward();
      return Eigen::Vector3d(Uniform(rng, 0.8, 1.4), Uniform(rng, -0.5, 0.5), Uniform(rng, -0.93, -0.5));
    }
    const std::vector<double>& scales = DrawerCabinetScales();
    const double scale = scales[std::uniform_int_distribution<size_t>(0, scales.size() - 1)(rng)];
    const double yaw = Uniform(rng, -0.35, 0.35);
    m_.body_pos[3 * cabinet_ + 0] = body_pos_[3 * cabinet_ + 0] + Uniform(rng, -0.1, 0.15);
    m_.body_pos[3 * cabinet_ + 1] = body_pos_[3 * cabinet_ + 1] + Uniform(rng, -0.15, 0.15);
    m_.body_quat[4 * cabinet_ + 0] = std::cos(yaw / 2);
    m_.body_quat[4 * cabinet_ + 3] = std::sin(yaw / 2);
    for (int g = 0; g < m_.ngeom; ++g) {
      if (m_.geom_bodyid[g] != cabinet_) continue;
      for (int k = 0; k < 3; ++k) m_.geom_size[3 * g + k] *= scale, m_.geom_pos[3 * g + k] *= scale;
    }
    for (int s = 0; s < m_.nsite; ++s) {
      if (m_.site_bodyid[s] == cabinet_) {
        for (int k = 0; k < 3; ++k) m_.site_pos[3 * s + k] *= scale;
      }
    }
    world_.Forward();
    return world_.site_pose(top_site_).translation() + Eigen::Vector3d(-0.15, 0, -0.15) * scale;
  }

  void ReadTruth(TargetTruth& t) const override {
    t.drawer.top_centre_B = world_.site_pose(top_site_).translation();
    t.drawer.front_normal_B = -world_.body_pose(cabinet_).linear().col(0);
    for (int k = 0; k < 3; ++k) {
      const int g = mj_name2id(&m_, mjOBJ_GEOM, ("drawer_handle_" + std::to_string(k)).c_str());
      if (g >= 0) t.drawer.handles_B.emplace_back(world_.data().geom_xpos[3 * g], world_.data().geom_xpos[3 * g + 1],
                                                  world_.data().geom_xpos[3 * g + 2]);
    }
  }

  bool IsTargetBody(int body) const override { return body == cabinet_; }

 private:
  sim::World& world_;
  mjModel& m_;
  const int cabinet_, top_site_;
  const std::vector<mjtNum> geom_size_, geom_pos_, site_pos_, body_pos_, body_quat_;
};

// The pointing forearm above the kitchen table: position, heading, tilt and roll, and the wrist and
// index-finger joints.
class HandPlacer final : public TargetPlacer {
 public:
  explicit HandPlacer(sim::World& world) : rig_(world) {}

  void Restore() override {}

  // From the robot's side of the table, 0.9-1.1 m up and back from the hand (beyond the Xtion's 0.8 m
  // minimum range), as a person's gesture is watched: a sleeve seen edge-on from table height shows
  // no surface.
  Eigen::Vector3d Eye(const Eigen::Vector3d&, const Eigen::Vector3d& look, Rng& rng) const override {
    return look + Eigen::Vector3d(Uniform(rng, -0.65, -0.5), Uniform(rng, -0.1, 0.15), Uniform(rng, 0.65, 0.8));
  }

  Eigen::Vector3d Place(bool present, Rng& rng) override {
    if (!present) {
      rig_.Hide();
      return Eigen::Vector3d(Uniform(rng, 0.7, 1.1), Uniform(rng, -0.4, 0.45), -0.18);
    }
    HandPose pose;
    pose.wrist_B = Eigen::Vector3d(Uniform(rng, 0.72, 1.0), Uniform(rng, 0.12, 0.42), Uniform(rng, -0.08, 0.1));
    pose.heading = -M_PI / 2 + Uniform(rng, -0.6, 0.6);
    pose.tilt = Uniform(rng, 0.05, 0.3);
    pose.roll = Uniform(rng, -0.15, 0.15);
    pose.wrist = Uniform(rng, 0.1, 0.4);
    pose.finger = Uniform(rng, -0.06, 0.06);  // pointing: the index finger (nearly) straight
    rig_.Apply(pose);
    return pose.wrist_B + Eigen::Vector3d(0, 0.05, -0.03);
  }

  void ReadTruth(TargetTruth& t) const override { t.pointing = rig_.Truth(); }
  bool IsTargetBody(int body) const override { return rig_.IsHandBody(body); }

 private:
  HandRig rig_;
};

// Any target with a target scene file: one of its instances moved and turned in the file's region,
// the others and the removed bodies out of the workspace; the instance's geometry is unchanged.
class BodyPlacer final : public TargetPlacer {
 public:
  BodyPlacer(sim::World& world, TargetSceneFile file) : world_(world), m_(world.mutable_model()), file_(std::move(file)) {
    for (const std::string& name : file_.instances) instances_.push_back(BodyNamed(name, "instances"));
    for (const std::string& name : file_.remove) removed_.push_back(BodyNamed(name, "remove"));
  }

  void Restore() override {
    for (const Saved& s : saved_) {
      std::copy(s.pos.begin(), s.pos.end(), m_.body_pos + 3 * s.body);
      std::copy(s.quat.begin(), s.quat.end(), m_.body_quat + 4 * s.body);
    }
    saved_.clear();
  }

  Eigen::Vector3d Eye(const Eigen::Vector3d& home_eye, const Eigen::Vector3d&, Rng& rng) const override {
    const Eigen::Vector3d& j = file_.eye_jitter;
    return home_eye + Eigen::Vector3d(Uniform(rng, -j.x(), j.x()), Uniform(rng, -j.y(), j.y()), Uniform(rng, -j.z(), j.z()));
  }

  Eigen::Vector3d Place(bool present, Rng& rng) override {
    for (int b : removed_) MoveOut(b);
    placed_ = present ? instances_[std::uniform_int_distribution<size_t>(0, instances_.size() - 1)(rng)] : -1;
    for (int b : instances_) {
      if (b != placed_) MoveOut(b);
    }
    const Eigen::Vector3d at(Uniform(rng, file_.x.first, file_.x.second), Uniform(rng, file_.y.first, file_.y.second),
                             present ? m_.body_pos[3 * placed_ + 2] : 0.0);
    const double yaw = Uniform(rng, file_.yaw_deg.first, file_.yaw_deg.second) * M_PI / 180;
    if (present) {
      Save(placed_);
      m_.body_pos[3 * placed_ + 0] = at.x();
      m_.body_pos[3 * placed_ + 1] = at.y();
      const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      m_.body_quat[4 * placed_ + 0] = q.w(), m_.body_quat[4 * placed_ + 1] = q.x();
      m_.body_quat[4 * placed_ + 2] = q.y(), m_.body_quat[4 * placed_ + 3] = q.z();
    }
    world_.Forward();
    if (!present) {
      // The empty region, at the height of the first instance's origin.
      return Eigen::Vector3d(at.x(), at.y(), world_.body_pose(instances_.front()).translation().z()) + file_.look;
    }
    return world_.body_pose(placed_).translation() + file_.look;
  }

  void ReadTruth(TargetTruth& t) const override {
    t.object.instance = placed_ >= 0 ? mj_id2name(&m_, mjOBJ_BODY, placed_) : "";
    if (placed_ >= 0) t.object.origin_B = world_.body_pose(placed_).translation();
  }

  bool IsTargetBody(int body) const override {
    for (; placed_ >= 0 && body > 0; body = m_.body_parentid[body]) {
      if (body == placed_) return true;
    }
    return false;
  }

 private:
  struct Saved {
    int body;
    std::vector<mjtNum> pos, quat;
  };
  int BodyNamed(const std::string& name, const char* field) const {
    const int b = mj_name2id(&m_, mjOBJ_BODY, name.c_str());
    SEEKSIM_THROW_UNLESS(b > 0, file_.file << ": field '" << field << "' names body '" << name << "', which scene '"
                                           << file_.scene << "' does not have");
    return b;
  }
  void Save(int b) {
    saved_.push_back({b, {m_.body_pos + 3 * b, m_.body_pos + 3 * b + 3}, {m_.body_quat + 4 * b, m_.body_quat + 4 * b + 4}});
  }
  void MoveOut(int b) {
    Save(b);
    m_.body_pos[3 * b + 1] += 8.0;  // out of the workspace
  }

  sim::World& world_;
  mjModel& m_;
  const TargetSceneFile file_;
  std::vector<int> instances_, removed_;
  std::vector<Saved> saved_;
  int placed_ = -1;
};

// The placers a template may name (`placer:`), each registered once; a template that names none is
// placed by its target scene file.
using PlacerFactory = std::unique_ptr<TargetPlacer> (*)(sim::World& world);
const std::vector<std::pair<std::string, PlacerFactory>>& CodedPlacers() {
  static const std::vector<std::pair<std::string, PlacerFactory>> placers = {
      {"drawer_cabinet", [](sim::World& w) -> std::unique_ptr<TargetPlacer> { return std::make_unique<DrawerPlacer>(w); }},
      {"hand", [](sim::World& w) -> std::unique_ptr<TargetPlacer> { return std::make_unique<HandPlacer>(w); }},
  };
  return placers;
}

}  // namespace

Eigen::Vector3d TargetPlacer::Eye(const Eigen::Vector3d& home_eye, const Eigen::Vector3d&, Rng& rng) const {
  return home_eye + Eigen::Vector3d(Uniform(rng, -0.1, 0.1), Uniform(rng, -0.1, 0.1), Uniform(rng, -0.08, 0.08));
}

std::unique_ptr<TargetPlacer> MakePlacer(const std::string& target, sim::World& world) {
  const std::string placer = TemplatePlacer(target);
  if (placer.empty()) return std::make_unique<BodyPlacer>(world, LoadShippedTargetSceneFile(target));
  std::string known;
  for (const auto& [name, make] : CodedPlacers()) {
    if (name == placer) return make(world);
    known += (known.empty() ? "" : ", ") + name;
  }
  SEEKSIM_THROW("target '" << target << "': its template's placer '" << placer << "' is not registered (" << known
                           << "; or leave it out and give the target a scene file)");
}

std::vector<std::string> TargetPlacerNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : CodedPlacers()) names.push_back(name);
  return names;
}

}  // namespace seeksim::scenarios

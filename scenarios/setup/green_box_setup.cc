#include "scenarios/setup/green_box_setup.h"

#include <cmath>

#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
#include "sim/simulation_error.h"
#include "sim/ground_truth.h"

namespace seeksim::scenarios {

GreenBoxScene GreenBoxScene::Load() {
  const SceneInfo info = ResolveScene("st12_green_box");
  GreenBoxScene s;
  s.world = std::make_unique<sim::World>(LoadScene(info));
  s.arm = std::make_unique<sim::Arm>(*s.world, info.arm_joints, info.robot_camera);
  s.renderer = std::make_unique<sim::Renderer>(*s.world);
  s.box_body = s.world->body_id("green_box");
  SEEKSIM_THROW_UNLESS(s.world->model().body_jntnum[s.box_body] == 0 && s.world->model().body_parentid[s.box_body] == 0,
                       "green_box must be a static body of the worldbody (placed through body_pos)");
  for (const std::string& kind : LookalikeKinds()) s.lookalike_bodies[kind] = s.world->body_id("lookalike_" + kind);
  for (const std::string& kind : GreenThingKinds()) s.lookalike_bodies[kind] = s.world->body_id("lookalike_" + kind);
  s.occluder_body = s.world->body_id("occluder");
  s.box_material = mj_name2id(&s.world->model(), mjOBJ_MATERIAL, "green_box_mat");
  SEEKSIM_THROW_UNLESS(s.box_material >= 0, "st12_green_box: no material 'green_box_mat'");
  const mjModel& m = s.world->model();
  s.floor_geom = mj_name2id(&m, mjOBJ_GEOM, "floor");
  SEEKSIM_THROW_UNLESS(s.floor_geom >= 0, "st12_green_box: no geom 'floor'");
  for (const std::string& kind : FloorKinds()) {
    const std::string name = kind == "beige" ? "scene_mat_floor" : "scene_mat_floor_" + kind;
    const int id = mj_name2id(&m, mjOBJ_MATERIAL, name.c_str());
    SEEKSIM_THROW_UNLESS(id >= 0, "st12_green_box: no material '" << name << "' for floor '" << kind << "'");
    s.floor_materials[kind] = id;
  }
  s.box_specular_home = m.mat_specular[s.box_material];
  s.box_shininess_home = m.mat_shininess[s.box_material];
  for (int i = 0; i < m.nlight; ++i) {
    LightSetting l;
    l.name = s.world->name_of(mjOBJ_LIGHT, i);
    l.active = m.light_active[i] != 0;
    l.dir = Eigen::Vector3d(m.light_dir[3 * i], m.light_dir[3 * i + 1], m.light_dir[3 * i + 2]);
    s.lights_home.push_back(l);
    std::array<float, 9> c;
    for (int k = 0; k < 3; ++k) c[k] = m.light_ambient[3 * i + k], c[3 + k] = m.light_diffuse[3 * i + k], c[6 + k] = m.light_specular[3 * i + k];
    s.light_colours_home.push_back(c);
  }
  for (int b = 1; b < m.nbody; ++b) {
    if (m.body_parentid[b] == 0 && s.world->name_of(mjOBJ_BODY, b).rfind("clutter_", 0) == 0) {
      s.clutter_bodies.push_back(b);
      s.clutter_home.emplace_back(m.body_pos[3 * b], m.body_pos[3 * b + 1], m.body_pos[3 * b + 2]);
    }
  }
  return s;
}

namespace {
void PlaceStatic(sim::World& world, int body, double x, double y, double yaw) {
  mjModel& m = world.mutable_model();
  m.body_pos[3 * body] = x;
  m.body_pos[3 * body + 1] = y;
  m.body_quat[4 * body] = std::cos(yaw / 2);
  m.body_quat[4 * body + 1] = 0;
  m.body_quat[4 * body + 2] = 0;
  m.body_quat[4 * body + 3] = std::sin(yaw / 2);
}
}  // namespace

void GreenBoxScene::PlaceBox(double x, double y, double yaw) {
  SEEKSIM_THROW_UNLESS(std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw), "PlaceBox: non-finite placement");
  const double half_height = world->model().geom_size[3 * world->model().body_geomadr[box_body] + 2];
  PlaceStatic(*world, box_body, x, y, yaw);
  world->mutable_model().body_pos[3 * box_body + 2] = half_height;
  world->Forward();
}

void GreenBoxScene::PlaceLookalike(const std::string& kind, double x, double y, double yaw) {
  SEEKSIM_THROW_UNLESS(std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw), "PlaceLookalike: non-finite placement");
  const auto body = lookalike_bodies.find(kind);
  SEEKSIM_THROW_UNLESS(body != lookalike_bodies.end(), "look-alike '" << kind << "' is not one of " << LookalikeKindList());
  PlaceStatic(*world, body->second, x, y, yaw);
  world->Forward();
}

void GreenBoxScene::RemoveBox() { PlaceBox(8.0, 8.0, 0.0); }

void GreenBoxScene::RemoveLookalikes() {
  double y = 6.0;
  for (const auto& [kind, body] : lookalike_bodies) PlaceStatic(*world, body, 6.0, y += 0.5, 0.0);
  world->Forward();
}

void GreenBoxScene::PlaceOccluder(double x, double y, double yaw) {
  SEEKSIM_THROW_UNLESS(std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw), "PlaceOccluder: non-finite placement");
  PlaceStatic(*world, occluder_body, x, y, yaw);
  world->Forward();
}

void GreenBoxScene::RemoveOccluder() { PlaceOccluder(-6.0, 6.0, 0.0); }

void GreenBoxScene::SetFloor(const std::string& kind) {
  const auto m = floor_materials.find(kind.empty() ? "beige" : kind);
  SEEKSIM_THROW_UNLESS(m != floor_materials.end(), "floor '" << kind << "' is not one the scene has");
  world->mutable_model().geom_matid[floor_geom] = m->second;
}

void GreenBoxScene::SetBoxSpecular(double specular) {
  SEEKSIM_THROW_UNLESS(std::isfinite(specular) && specular <= 1, "SetBoxSpecular: specular " << specular << " is not in [0, 1]");
  mjModel& m = world->mutable_model();
  m.mat_specular[box_material] = specular < 0 ? box_specular_home : static_cast<float>(specular);
  m.mat_shininess[box_material] = specular < 0 ? box_shininess_home : static_cast<float>(specular);
}

void GreenBoxScene::SetLights(const std::vector<LightSetting>& lights) {
  mjModel& m = world->mutable_model();
  auto set = [&](int i, const LightSetting& l) {
    SEEKSIM_THROW_UNLESS(l.dir.allFinite() && l.dir.norm() > 0 && l.colour.allFinite() && (l.colour.array() >= 0).all(),
                         "SetLights: light '" << l.name << "' has an invalid direction or colour");
    m.light_active[i] = l.active;
    const Eigen::Vector3d d = l.dir.normalized();
    for (int k = 0; k < 3; ++k) {
      m.light_dir[3 * i + k] = d[k];
      m.light_ambient[3 * i + k] = static_cast<float>(light_colours_home[i][k] * l.colour[k]);
      m.light_diffuse[3 * i + k] = static_cast<float>(light_colours_home[i][3 + k] * l.colour[k]);
      m.light_specular[3 * i + k] = static_cast<float>(light_colours_home[i][6 + k] * l.colour[k]);
    }
  };
  for (size_t i = 0; i < lights_home.size(); ++i) set(static_cast<int>(i), lights_home[i]);
  for (const LightSetting& l : lights) {
    const int i = mj_name2id(&m, mjOBJ_LIGHT, l.name.c_str());
    SEEKSIM_THROW_UNLESS(i >= 0, "SetLights: the scene has no light '" << l.name << "'");
    set(i, l);
  }
  world->Forward();
}

void GreenBoxScene::SetBoxColour(const Eigen::Vector3d& scale) {
  SEEKSIM_THROW_UNLESS(scale.allFinite() && (scale.array() >= 0).all(), "SetBoxColour: invalid scale");
  float* rgba = world->mutable_model().mat_rgba + 4 * box_material;
  for (int k = 0; k < 3; ++k) rgba[k] = static_cast<float>(std::min(1.0, scale[k]));
}

void GreenBoxScene::SetClutter(bool present) {
  mjModel& m = world->mutable_model();
  for (size_t i = 0; i < clutter_bodies.size(); ++i) {
    const Eigen::Vector3d p = present ? clutter_home[i] : Eigen::Vector3d(-6.0 - 0.5 * i, 6.0, 0.0);
    for (int k = 0; k < 3; ++k) m.body_pos[3 * clutter_bodies[i] + k] = p[k];
  }
  world->Forward();
}

Eigen::Vector3d GreenBoxScene::BoxCentre() const { return world->body_pose(box_body).translation(); }

double GreenBoxScene::BoxYaw() const {
  const Eigen::Matrix3d R = world->body_pose(box_body).linear();
  return std::atan2(R(1, 0), R(0, 0));
}

bool GreenBoxScene::Clear(const Eigen::Vector2d& p, double margin, int moving) const {
  if (p.norm() <= 0.22) return false;  // the ST12 base column and its footprint
  for (const sim::ObjectTruth& o : sim::ObjectsInWorld(*world)) {
    if (o.body == moving || o.name == "st12") continue;
    const Eigen::Vector3d c = o.X_BO * o.box_center_O;
    const double reach = std::hypot(o.box_half_extents.x(), o.box_half_extents.y()) + margin;
    if (c.z() < 0.5 && (c.head<2>() - p).norm() < reach) return false;
  }
  return true;
}

Eigen::Vector3d GreenBoxScene::RandomPlacement(std::mt19937_64& rng, double half_side, int moving) const {
  std::uniform_real_distribution<double> xy(-half_side + 0.07, half_side - 0.07), yaw(-M_PI, M_PI);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Eigen::Vector2d p(xy(rng), xy(rng));
    const double a = yaw(rng);
    if (Clear(p, 0.08, moving < 0 ? box_body : moving)) return Eigen::Vector3d(p.x(), p.y(), a);
  }
  // The trial's world cannot be laid out: an outcome of this trial, not a bad input.
  throw sim::SimulationError("RandomPlacement: no clear spot for the box or a look-alike in 1000 draws");
}

}  // namespace seeksim::scenarios

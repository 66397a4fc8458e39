#include "sim/world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <string>

#include "sim/check.h"
#include "sim/simulation_error.h"
#include "sim/files.h"

namespace seeksim::sim {
namespace {

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// MuJoCo's warnings are errors here. Its default handler prints them to stdout and appends them to
// ./MUJOCO_LOG.TXT; this one keeps the last one of the thread for the next check to throw. It is
// put back at every load, not once a process: whoever set another one since (a test fixture, a
// program that embeds seeksim) would otherwise get the warnings of the model being loaded.
thread_local std::string pending_warning;
void RecordWarning(const char* message) { pending_warning = message; }
void InstallWarningHandler() {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  if (mju_user_warning != RecordWarning) mju_user_warning = RecordWarning;
}

void ThrowPendingWarning(const std::string& where) {
  if (pending_warning.empty()) return;
  std::string message;
  message.swap(pending_warning);
  std::replace(message.begin(), message.end(), '\n', ' ');
  SEEKSIM_THROW("MuJoCo warning in " << where << ": " << message);
}

// Every position, orientation and size of the model is finite (MuJoCo loads NaN without a word).
void CheckFinite(const mjModel& m, const std::string& label) {
  struct Field {
    mjtObj type;
    const char* kind;
    const char* what;
    const mjtNum* values;
    int count, width;
  };
  const Field fields[] = {
      {mjOBJ_BODY, "body", "pos", m.body_pos, m.nbody, 3},     {mjOBJ_BODY, "body", "quat", m.body_quat, m.nbody, 4},
      {mjOBJ_BODY, "body", "mass", m.body_mass, m.nbody, 1},   {mjOBJ_GEOM, "geom", "pos", m.geom_pos, m.ngeom, 3},
      {mjOBJ_GEOM, "geom", "quat", m.geom_quat, m.ngeom, 4},   {mjOBJ_GEOM, "geom", "size", m.geom_size, m.ngeom, 3},
      {mjOBJ_CAMERA, "camera", "pos", m.cam_pos, m.ncam, 3},   {mjOBJ_CAMERA, "camera", "quat", m.cam_quat, m.ncam, 4},
      {mjOBJ_CAMERA, "camera", "fovy", m.cam_fovy, m.ncam, 1}, {mjOBJ_SITE, "site", "pos", m.site_pos, m.nsite, 3},
      {mjOBJ_SITE, "site", "quat", m.site_quat, m.nsite, 4},   {mjOBJ_LIGHT, "light", "pos", m.light_pos, m.nlight, 3},
      {mjOBJ_JOINT, "joint", "pos", m.jnt_pos, m.njnt, 3},     {mjOBJ_JOINT, "joint", "range", m.jnt_range, m.njnt, 2},
  };
  for (const Field& f : fields) {
    for (int i = 0; i < f.count; ++i) {
      for (int k = 0; k < f.width; ++k) {
        if (std::isfinite(f.values[f.width * i + k])) continue;
        const char* name = mj_id2name(&m, f.type, i);
        SEEKSIM_THROW("cannot load MJCF '" << label << "': " << f.kind << " '" << (name ? name : std::to_string(i).c_str())
                                           << "' has a non-finite " << f.what);
      }
    }
  }
  for (int i = 0; i < m.nq; ++i) {
    SEEKSIM_THROW_UNLESS(std::isfinite(m.qpos0[i]), "cannot load MJCF '" << label << "': qpos0[" << i << "] is not finite");
  }
}

// Loads through mj_loadXML and turns MuJoCo's error buffer and warnings into exceptions.
MjModelPtr LoadXml(const char* filename, const mjVFS* vfs, const std::string& label) {
  InstallWarningHandler();
  pending_warning.clear();
  std::array<char, 1024> error{};
  MjModelPtr model(mj_loadXML(filename, vfs, error.data(), static_cast<int>(error.size())));
  // MuJoCo's message may span lines; errors here are one line.
  std::string message(error.data());
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && message.back() == ' ') message.pop_back();
  SEEKSIM_THROW_UNLESS(model != nullptr, "cannot load MJCF '" << label << "': " << message);
  ThrowPendingWarning("loading MJCF '" + label + "'");
  // mj_loadXML also reports warnings in the error buffer of a model it returns.
  SEEKSIM_THROW_UNLESS(message.empty(), "MuJoCo warning loading MJCF '" << label << "': " << message);
  CheckFinite(*model, label);
  return model;
}

// Whether collision detection could ever find a contact: an explicit <pair>, or two geoms whose
// contype and conaffinity match on bodies that move apart (MuJoCo never collides geoms welded to one
// body, and bodies welded to the world have weld id 0). A superset of MuJoCo's own filter.
bool ContactsPossible(const mjModel& m) {
  if (m.npair > 0) return true;
  for (int a = 0; a < m.ngeom; ++a) {
    for (int b = a + 1; b < m.ngeom; ++b) {
      const bool types_match = (m.geom_contype[a] & m.geom_conaffinity[b]) || (m.geom_contype[b] & m.geom_conaffinity[a]);
      if (types_match && m.body_weldid[m.geom_bodyid[a]] != m.body_weldid[m.geom_bodyid[b]]) return true;
    }
  }
  return false;
}

int Lookup(const mjModel& m, mjtObj type, const char* kind, const std::string& name) {
  const int id = mj_name2id(&m, type, name.c_str());
  SEEKSIM_THROW_UNLESS(id >= 0, "unknown " << kind << " '" << name << "' in the model");
  return id;
}

}  // namespace

Eigen::Isometry3d PoseFromMujoco(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(mat);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(pos);
  return X;
}

World World::FromFile(const std::string& path) {
  CheckInputFile(path, "MJCF");
  return World(LoadXml(path.c_str(), nullptr, path), path);
}

World World::FromString(const std::string& xml, const std::string& label) {
  // MuJoCo's VFS treats an empty file as a fatal error (mju_error exits the process).
  SEEKSIM_THROW_UNLESS(!xml.empty(), "cannot load MJCF '" << label << "': the string is empty");
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  const std::string name = "model.xml";
  SEEKSIM_THROW_UNLESS(mj_makeEmptyFileVFS(vfs.get(), name.c_str(),
                                           static_cast<int>(xml.size())) == 0,
                       "cannot load MJCF '" << label << "': string of " << xml.size()
                                            << " bytes does not fit MuJoCo's VFS");
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[index]));
  return World(LoadXml(name.c_str(), vfs.get(), label), label);
}

World::World(MjModelPtr model, std::string source)
    : model_(std::move(model)), data_(mj_makeData(model_.get())), source_(std::move(source)) {
  SEEKSIM_THROW_UNLESS(data_ != nullptr, "cannot allocate mjData for '" << source_ << "'");
  // Where no two geoms can touch, collision detection only costs time (4 of the 7 us of an ST12 step).
  contacts_possible_ = ContactsPossible(*model_);
  if (!contacts_possible_) model_->opt.disableflags |= mjDSBL_CONTACT;
  const mjModel& m = *model_;
  for (int a = 0; a < m.nu; ++a) {
    const int j = m.actuator_trnid[2 * a];
    const bool servo = m.actuator_trntype[a] == mjTRN_JOINT && m.actuator_biastype[a] == mjBIAS_AFFINE &&
                       m.actuator_biasprm[a * mjNBIAS + 1] < 0;
    if (servo && (m.jnt_type[j] == mjJNT_HINGE || m.jnt_type[j] == mjJNT_SLIDE)) {
      servos_.push_back({a, m.jnt_qposadr[j], m.jnt_dofadr[j]});
    }
  }
  Reset();
}

int World::body_id(const std::string& name) const { return Lookup(*model_, mjOBJ_BODY, "body", name); }
int World::geom_id(const std::string& name) const { return Lookup(*model_, mjOBJ_GEOM, "geom", name); }
int World::camera_id(const std::string& name) const {
  return Lookup(*model_, mjOBJ_CAMERA, "camera", name);
}
int World::site_id(const std::string& name) const { return Lookup(*model_, mjOBJ_SITE, "site", name); }
int World::joint_id(const std::string& name) const {
  return Lookup(*model_, mjOBJ_JOINT, "joint", name);
}
int World::actuator_id(const std::string& name) const {
  return Lookup(*model_, mjOBJ_ACTUATOR, "actuator", name);
}
int World::key_id(const std::string& name) const { return Lookup(*model_, mjOBJ_KEY, "keyframe", name); }

std::string World::name_of(mjtObj type, int id) const {
  const char* name = mj_id2name(model_.get(), type, id);
  return name ? name : "";
}

std::vector<std::string> World::camera_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < model_->ncam; ++i) names.push_back(name_of(mjOBJ_CAMERA, i));
  return names;
}

void World::Reset(const std::string& keyframe) {
  if (keyframe.empty()) {
    mj_resetData(model_.get(), data_.get());
  } else {
    mj_resetDataKeyframe(model_.get(), data_.get(), key_id(keyframe));
  }
  mj_forward(model_.get(), data_.get());
  HoldServos();
  CheckState("Reset");
}

void World::HoldServos() {
  for (const Servo& s : servos_) data_->ctrl[s.actuator] = data_->qpos[s.qpos];
}

void World::Step(int n) {
  SEEKSIM_THROW_UNLESS(n >= 0, "step count " << n << " is negative");
  for (int i = 0; i < n; ++i) {
    // qfrc_bias is from the previous step's forward pass: exact once settled.
    for (const Servo& s : servos_) data_->qfrc_applied[s.dof] = data_->qfrc_bias[s.dof];
    mj_step(model_.get(), data_.get());
  }
  CheckState("Step");
}

void World::Forward() {
  mj_forward(model_.get(), data_.get());
  CheckState("Forward");
}

void World::CheckState(const char* where) const {
  // A warning or a non-finite state in a step is the simulation's failure, an outcome of its trial.
  try {
    ThrowPendingWarning(std::string(where) + " of '" + source_ + "'");
  } catch (const Error& e) {
    throw SimulationError(e.what());
  }
  for (int i = 0; i < mjNWARNING; ++i) {
    SEEKSIM_SIMULATION_UNLESS(data_->warning[i].number == 0,
                              "MuJoCo warning in " << where << " of '" << source_ << "': "
                                                   << mju_warningText(i, data_->warning[i].lastinfo));
  }
  for (int i = 0; i < model_->nq; ++i) {
    SEEKSIM_SIMULATION_UNLESS(std::isfinite(data_->qpos[i]),
                              "simulation of '" << source_ << "' became unstable in " << where
                                                << ": qpos[" << i << "] = " << data_->qpos[i]);
  }
}

Eigen::Isometry3d World::body_pose(int body) const {
  return PoseFromMujoco(data_->xpos + 3 * body, data_->xmat + 9 * body);
}
Eigen::Isometry3d World::site_pose(int site) const {
  return PoseFromMujoco(data_->site_xpos + 3 * site, data_->site_xmat + 9 * site);
}
Eigen::Isometry3d World::camera_pose_mujoco(int camera) const {
  return PoseFromMujoco(data_->cam_xpos + 3 * camera, data_->cam_xmat + 9 * camera);
}

}  // namespace seeksim::sim

#include "scenarios/datasets/bop_models.h"

#include <pcl/PolygonMesh.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cstdio>
#include <filesystem>

#include "scenarios/datasets/ply_header.h"
#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

double Mm(double metres) { return 1000 * metres; }

// The largest distance between two vertices (BOP's diameter), in metres.
double Diameter(const std::vector<Eigen::Vector3d>& v) {
  double d2 = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    for (size_t j = i + 1; j < v.size(); ++j) d2 = std::max(d2, (v[i] - v[j]).squaredNorm());
  }
  return std::sqrt(d2);
}

}  // namespace

std::string ModelFileName(int obj_id) {
  char s[32];
  std::snprintf(s, sizeof s, "obj_%06d.ply", obj_id);
  return s;
}

ojson ModelInfo(const BopModel& model) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : model.mesh.vertices) box.extend(v);
  ojson info;
  info["diameter"] = Mm(Diameter(model.mesh.vertices));
  info["min_x"] = Mm(box.min().x());
  info["min_y"] = Mm(box.min().y());
  info["min_z"] = Mm(box.min().z());
  info["size_x"] = Mm(box.sizes().x());
  info["size_y"] = Mm(box.sizes().y());
  info["size_z"] = Mm(box.sizes().z());
  if (!model.continuous_z.empty()) {
    const Eigen::Vector3d& o = model.continuous_z.front();
    info["symmetries_continuous"] = ojson::array({{{"axis", {0, 0, 1}}, {"offset", {Mm(o.x()), Mm(o.y()), Mm(o.z())}}}});
  }
  if (!model.discrete.empty()) {
    ojson list = ojson::array();
    for (const Eigen::Isometry3d& S : model.discrete) {
      ojson m = ojson::array();
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) m.push_back(r < 3 && c == 3 ? Mm(S.matrix()(r, c)) : S.matrix()(r, c));
      }
      list.push_back(m);
    }
    info["symmetries_discrete"] = list;
  }
  return info;
}

void WriteBopModels(const std::vector<BopModel>& models, const std::string& dir, const std::string& tmp) {
  fs::create_directories(dir);
  ojson infos = ojson::object();
  for (const BopModel& model : models) {
    const sim::TriangleMesh& mesh = model.mesh;
    pcl::PointCloud<pcl::PointXYZRGBNormal> cloud;
    cloud.resize(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
      pcl::PointXYZRGBNormal& p = cloud[i];
      p.x = static_cast<float>(Mm(mesh.vertices[i].x()));
      p.y = static_cast<float>(Mm(mesh.vertices[i].y()));
      p.z = static_cast<float>(Mm(mesh.vertices[i].z()));
      p.normal_x = static_cast<float>(mesh.normals[i].x());
      p.normal_y = static_cast<float>(mesh.normals[i].y());
      p.normal_z = static_cast<float>(mesh.normals[i].z());
      p.r = mesh.colours[i][0], p.g = mesh.colours[i][1], p.b = mesh.colours[i][2];
      p.curvature = 0;
    }
    pcl::PolygonMesh polygons;
    pcl::toPCLPointCloud2(cloud, polygons.cloud);
    for (const Eigen::Vector3i& f : mesh.faces) {
      pcl::Vertices v;
      v.vertices = {static_cast<pcl::index_t>(f[0]), static_cast<pcl::index_t>(f[1]), static_cast<pcl::index_t>(f[2])};
      polygons.polygons.push_back(v);
    }
    const std::string path = (fs::path(dir) / ModelFileName(model.entry.id)).string();
    const std::string part = sim::TemporaryPath(path, tmp, ".ply");
    // PCL's writer does not report a full disk: the file it left must be as long as its header says.
    bool whole = false;
    std::string cause;
    try {
      whole = pcl::io::savePLYFileBinary(part, polygons) == 0;
      if (whole) {
        const std::string written = sim::ReadTextFile(part, "model");
        const PlyHeader h = CheckPlyFile(written, part);
        whole = static_cast<std::int64_t>(written.size() - h.body_offset) == h.TriangleBodyBytes();
      }
    } catch (const std::exception& e) {
      whole = false;
    }
    if (!whole) cause = sim::WriteFailureCause(dir);
    sim::CommitTemporaryFile(part, path, whole, cause);
    infos[std::to_string(model.entry.id)] = ModelInfo(model);
  }
  sim::WriteTextAtomically(infos.dump(2) + "\n", (fs::path(dir) / "models_info.json").string(), tmp);
}

PlyModel ReadPlyModel(const std::string& path) {
  SEEKSIM_THROW_UNLESS(fs::is_regular_file(path), path << ": no such model");
  CheckPlyFile(sim::ReadTextFile(path, "model"), path);
  pcl::PolygonMesh mesh;
  const pcl::console::VERBOSITY_LEVEL level = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  int rc = -1;
  try {
    rc = pcl::io::loadPLYFile(path, mesh);
  } catch (const std::exception& e) {
    rc = -1;
  }
  pcl::console::setVerbosityLevel(level);
  SEEKSIM_THROW_UNLESS(rc == 0, path << ": PCL cannot read the PLY model (its header and sizes are consistent; the data is not)");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  PlyModel out;
  for (const pcl::PointXYZ& p : cloud) out.vertices_mm.emplace_back(p.x, p.y, p.z);
  for (const pcl::Vertices& v : mesh.polygons) {
    SEEKSIM_THROW_UNLESS(v.vertices.size() == 3, path << ": a face of " << v.vertices.size() << " vertices (triangles only)");
    for (const auto i : v.vertices) SEEKSIM_THROW_UNLESS(i >= 0 && static_cast<size_t>(i) < cloud.size(), path << ": a face's vertex " << i << " is out of range");
    out.faces.emplace_back(v.vertices[0], v.vertices[1], v.vertices[2]);
  }
  SEEKSIM_THROW_UNLESS(!out.faces.empty(), path << ": the model has no triangles");
  return out;
}

}  // namespace seeksim::scenarios

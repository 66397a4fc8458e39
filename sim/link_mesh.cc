#include "sim/link_mesh.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

struct Builder {
  TriangleMesh mesh;
  std::array<std::uint8_t, 3> colour{};

  int Vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    mesh.vertices.push_back(p);
    mesh.normals.push_back(n.normalized());
    mesh.colours.push_back(colour);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  void Triangle(int a, int b, int c) { mesh.faces.emplace_back(a, b, c); }
  void Quad(int a, int b, int c, int d) { Triangle(a, b, c), Triangle(a, c, d); }
};

// A box of half sizes h: four vertices a face, so that each face has its own normal.
void AddBox(Builder& b, const Eigen::Vector3d& h) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // u x v = axis
      int corner[4];
      const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3d p;
        p[axis] = sign * h[axis];
        p[u] = su[k] * h[u] * sign;  // mirrored on the negative face to keep it counter-clockwise
        p[v] = sv[k] * h[v];
        corner[k] = b.Vertex(p, n);
      }
      b.Quad(corner[0], corner[1], corner[2], corner[3]);
    }
  }
}

// A ring of `slices` vertices at height z and radius r, normals given by `normal(angle)`.
template <typename Normal>
std::vector<int> Ring(Builder& b, int slices, double r, double z, Normal normal) {
  std::vector<int> ring;
  for (int i = 0; i < slices; ++i) {
    const double a = 2 * M_PI * i / slices;
    ring.push_back(b.Vertex(Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z), normal(a)));
  }
  return ring;
}

void Band(Builder& b, const std::vector<int>& lower, const std::vector<int>& upper) {
  const int n = static_cast<int>(lower.size());
  for (int i = 0; i < n; ++i) b.Quad(lower[i], lower[(i + 1) % n], upper[(i + 1) % n], upper[i]);
}

void Cap(Builder& b, const std::vector<int>& ring, const Eigen::Vector3d& centre, bool up) {
  const int c = b.Vertex(centre, Eigen::Vector3d(0, 0, up ? 1 : -1));
  const int n = static_cast<int>(ring.size());
  for (int i = 0; i < n; ++i) {
    if (up) b.Triangle(c, ring[i], ring[(i + 1) % n]);
    else b.Triangle(c, ring[(i + 1) % n], ring[i]);
  }
}

// A cylinder of radius r and half length h along z, with flat caps of their own normals.
void AddCylinder(Builder& b, int slices, double r, double h) {
  auto radial = [](double a) { return Eigen::Vector3d(std::cos(a), std::sin(a), 0); };
  const std::vector<int> bottom = Ring(b, slices, r, -h, radial), top = Ring(b, slices, r, h, radial);
  Band(b, bottom, top);
  Cap(b, Ring(b, slices, r, h, [](double) { return Eigen::Vector3d(0, 0, 1); }), Eigen::Vector3d(0, 0, h), true);
  Cap(b, Ring(b, slices, r, -h, [](double) { return Eigen::Vector3d(0, 0, -1); }), Eigen::Vector3d(0, 0, -h), false);
}

// A sphere of radius r split at the equator and the halves moved +-h along z: a sphere (h = 0) or
// a capsule. Poles are single vertices.
void AddCapsule(Builder& b, int slices, int stacks, double r, double h) {
  const int half = std::max(2, stacks / 2);
  std::vector<std::vector<int>> rings;
  for (int side : {-1, 1}) {
    for (int k = 1; k <= half; ++k) {
      // side -1: from the south pole's first ring up to the equator; side +1: equator up to the top ring.
      const double lat = side < 0 ? -M_PI / 2 + M_PI / 2 * k / half : M_PI / 2 * (k - 1) / half;
      const double z = r * std::sin(lat) + side * h;
      auto normal = [lat](double a) {
        return Eigen::Vector3d(std::cos(lat) * std::cos(a), std::cos(lat) * std::sin(a), std::sin(lat));
      };
      rings.push_back(Ring(b, slices, r * std::cos(lat), z, normal));
    }
  }
  for (size_t k = 0; k + 1 < rings.size(); ++k) Band(b, rings[k], rings[k + 1]);
  const int south = b.Vertex(Eigen::Vector3d(0, 0, -r - h), Eigen::Vector3d(0, 0, -1));
  const int north = b.Vertex(Eigen::Vector3d(0, 0, r + h), Eigen::Vector3d(0, 0, 1));
  const std::vector<int>& first = rings.front();
  const std::vector<int>& last = rings.back();
  for (int i = 0; i < slices; ++i) {
    b.Triangle(south, first[(i + 1) % slices], first[i]);
    b.Triangle(north, last[i], last[(i + 1) % slices]);
  }
}

void AddMesh(Builder& b, const mjModel& m, int mesh) {
  const int v0 = m.mesh_vertadr[mesh], nv = m.mesh_vertnum[mesh];
  const int base = static_cast<int>(b.mesh.vertices.size());
  for (int i = 0; i < nv; ++i) {
    const float* p = m.mesh_vert + 3 * (v0 + i);
    const float* n = m.mesh_normal + 3 * (v0 + i);
    b.Vertex(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(n[0], n[1], n[2]));
  }
  for (int f = 0; f < m.mesh_facenum[mesh]; ++f) {
    const int* face = m.mesh_face + 3 * (m.mesh_faceadr[mesh] + f);
    b.Triangle(base + face[0], base + face[1], base + face[2]);
  }
}

std::array<std::uint8_t, 3> GeomColour(const mjModel& m, int g) {
  const float* rgba = m.geom_rgba + 4 * g;
  // MuJoCo draws a geom in its material's colour unless the geom's own rgba is not the default.
  const bool default_rgba = rgba[0] == 0.5f && rgba[1] == 0.5f && rgba[2] == 0.5f && rgba[3] == 1.0f;
  if (m.geom_matid[g] >= 0 && default_rgba) rgba = m.mat_rgba + 4 * m.geom_matid[g];
  std::array<std::uint8_t, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(std::lround(255 * std::clamp(rgba[k], 0.0f, 1.0f)));
  return c;
}

Eigen::Isometry3d ModelPose(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

}  // namespace

Eigen::Isometry3d GeomInLink(const mjModel& m, const RigidLink& link, int g) {
  Eigen::Isometry3d X = ModelPose(m.geom_pos + 3 * g, m.geom_quat + 4 * g);
  for (int b = m.geom_bodyid[g]; b != link.body; b = m.body_parentid[b]) {
    SEEKSIM_THROW_UNLESS(b > 0, "geom " << g << " is not in link '" << link.name << "'");
    X = ModelPose(m.body_pos + 3 * b, m.body_quat + 4 * b) * X;
  }
  return X;
}

void TriangleMesh::Append(const TriangleMesh& o) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), o.vertices.begin(), o.vertices.end());
  normals.insert(normals.end(), o.normals.begin(), o.normals.end());
  colours.insert(colours.end(), o.colours.begin(), o.colours.end());
  for (const Eigen::Vector3i& f : o.faces) faces.push_back(f + Eigen::Vector3i::Constant(base));
}

TriangleMesh TriangleMesh::Scaled(double s) const {
  TriangleMesh out = *this;
  for (Eigen::Vector3d& v : out.vertices) v *= s;
  return out;
}

TriangleMesh LinkMesh(const World& world, const RigidLink& link) {
  const mjModel& m = world.model();
  const int slices = std::max(8, m.vis.quality.numslices), stacks = std::max(4, m.vis.quality.numstacks);
  TriangleMesh out;
  for (int g : link.geoms) {
    Builder b;
    b.colour = GeomColour(m, g);
    const mjtNum* s = m.geom_size + 3 * g;
    switch (m.geom_type[g]) {
      case mjGEOM_BOX: AddBox(b, Eigen::Vector3d(s[0], s[1], s[2])); break;
      case mjGEOM_SPHERE: AddCapsule(b, slices, stacks, s[0], 0); break;
      case mjGEOM_CAPSULE: AddCapsule(b, slices, stacks, s[0], s[1]); break;
      case mjGEOM_CYLINDER: AddCylinder(b, slices, s[0], s[1]); break;
      case mjGEOM_ELLIPSOID: {
        AddCapsule(b, slices, stacks, 1, 0);
        const Eigen::Vector3d scale(s[0], s[1], s[2]);
        for (size_t i = 0; i < b.mesh.vertices.size(); ++i) {
          b.mesh.vertices[i] = b.mesh.vertices[i].cwiseProduct(scale);
          b.mesh.normals[i] = b.mesh.normals[i].cwiseQuotient(scale).normalized();
        }
        break;
      }
      case mjGEOM_MESH:
        SEEKSIM_THROW_UNLESS(m.geom_dataid[g] >= 0, "geom " << world.name_of(mjOBJ_GEOM, g) << " has no mesh");
        AddMesh(b, m, m.geom_dataid[g]);
        break;
      default:
        SEEKSIM_THROW("link '" << link.name << "': geom '" << world.name_of(mjOBJ_GEOM, g) << "' is of type "
                               << m.geom_type[g] << ", which has no triangle model here");
    }
    const Eigen::Isometry3d X_LG = GeomInLink(m, link, g);
    for (size_t i = 0; i < b.mesh.vertices.size(); ++i) {
      b.mesh.vertices[i] = X_LG * b.mesh.vertices[i];
      b.mesh.normals[i] = X_LG.linear() * b.mesh.normals[i];
    }
    out.Append(b.mesh);
  }
  return out;
}

}  // namespace seeksim::sim

#pragma once
// A rigid link's geometry as one triangle mesh in the link's frame (metres): every geom's
// primitive (box, sphere, ellipsoid, cylinder, capsule) triangulated with the model's own
// <visual><quality numslices numstacks>, and mesh geoms as MuJoCo holds them; with per-vertex
// normals and the colour each geom is drawn with (its material's, unless the geom sets its own).
// What a 6D pose dataset's object model is (bop_models.h writes it as PLY).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/rigid_links.h"
#include "sim/world.h"

namespace seeksim::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3d> normals;                 // unit, one per vertex
  std::vector<std::array<std::uint8_t, 3>> colours;     // RGB, one per vertex
  std::vector<Eigen::Vector3i> faces;                   // counter-clockwise seen from outside

  // Appends `other` (its vertex indices shifted).
  void Append(const TriangleMesh& other);
  // Vertices (and normals) scaled about the origin.
  TriangleMesh Scaled(double s) const;
};

// Geom g of `link` in the link's frame, from the model alone (the bodies between are welded).
Eigen::Isometry3d GeomInLink(const mjModel& m, const RigidLink& link, int g);

// The mesh of `link` in its frame, from the model's current geom sizes and poses (any state).
TriangleMesh LinkMesh(const World& world, const RigidLink& link);

}  // namespace seeksim::sim

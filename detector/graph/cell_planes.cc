#include "detector/graph/cell_planes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <vector>

#include "detector/graph/union_find.h"
#include "sim/check.h"

namespace seeksim::detector::graph {
namespace {

// Running sums of points: their count, sum and the sum of their outer products.
struct Sums {
  double n = 0;
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
  void Add(const Eigen::Vector3d& p) {
    n += 1;
    s += p;
    ss += p * p.transpose();
  }
  void Add(const Sums& o) {
    n += o.n;
    s += o.s;
    ss += o.ss;
  }
};

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // towards the camera
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double d = 0;    // normal . p + d = 0
  double rms = 0;  // of the points about the plane
  double Distance(const Eigen::Vector3d& p) const { return std::abs(normal.dot(p) + d); }
};

Plane Fit(const Sums& s) {
  Plane p;
  p.centroid = s.s / s.n;
  const Eigen::Matrix3d scatter = s.ss / s.n - p.centroid * p.centroid.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(scatter);  // closed form for 3 x 3: several times faster than the iterative solver
  p.normal = eigen.eigenvectors().col(0);
  if (p.normal.dot(p.centroid) > 0) p.normal = -p.normal;  // the camera is at the origin
  p.d = -p.normal.dot(p.centroid);
  p.rms = std::sqrt(std::max(0.0, eigen.eigenvalues()(0)));
  return p;
}

// The rms distance of the points summed in `s` to `plane`: sqrt(E[(n.p + d)^2]).
double RmsDistance(const Sums& s, const Plane& plane) {
  const Eigen::Vector4d h(plane.normal.x(), plane.normal.y(), plane.normal.z(), plane.d);
  Eigen::Matrix4d m;
  m.topLeftCorner<3, 3>() = s.ss;
  m.topRightCorner<3, 1>() = s.s;
  m.bottomLeftCorner<1, 3>() = s.s.transpose();
  m(3, 3) = s.n;
  return std::sqrt(std::max(0.0, h.dot(m * h) / s.n));
}

}  // namespace

PlaneSegments SegmentWithCells(const sim::SensorFrame& frame, const SegmentationOptions& o) {
  const CellPlaneOptions& c = o.cells;
  const sim::CameraIntrinsics& k = frame.intrinsics;
  const int W = frame.depth.cols, H = frame.depth.rows, side = c.cell_px;
  const int cols = (W + side - 1) / side, rows = (H + side - 1) / side, cells = cols * rows;
  auto sigma = [&](double z) { return c.sigma_c + c.sigma_q * z * z; };
  // Within this of a plane a point belongs to it: the distance threshold, growing with depth, and never
  // below the sensor's own scatter.
  auto reach = [&](double z) { return std::max(o.distance_threshold * std::max(1.0, z), c.planar_sigmas * sigma(z)); };

  // 1. Points and each cell's sums.
  cv::Mat points(H, W, CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
  std::vector<double> ray_x(W), ray_y(H);  // x / z of each column, y / z of each row
  for (int u = 0; u < W; ++u) ray_x[u] = (u - k.cx) / k.fx;
  for (int v = 0; v < H; ++v) ray_y[v] = (v - k.cy) / k.fy;
  // Per cell: the count, the sums of x, y, z and of xx, xy, xz, yy, yz, zz.
  std::vector<std::array<double, 10>> raw(cells, std::array<double, 10>{});
  for (int v = 0; v < H; ++v) {
    const float* z = frame.depth.ptr<float>(v);
    cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
    std::array<double, 10>* row = raw.data() + (v / side) * cols;
    for (int cu = 0; cu < cols; ++cu) {
      double a[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
      for (int u = cu * side, end = std::min(W, u + side); u < end; ++u) {
        if (!(z[u] > 0) || !std::isfinite(z[u])) continue;
        const double zz = z[u], x = ray_x[u] * zz, y = ray_y[v] * zz;
        p[u] = cv::Vec3f(static_cast<float>(x), static_cast<float>(y), z[u]);
        a[0] += 1, a[1] += x, a[2] += y, a[3] += zz;
        a[4] += x * x, a[5] += x * y, a[6] += x * zz, a[7] += y * y, a[8] += y * zz, a[9] += zz * zz;
      }
      for (int m = 0; m < 10; ++m) row[cu][m] += a[m];
    }
  }
  std::vector<Sums> sums(cells);
  for (int i = 0; i < cells; ++i) {
    const std::array<double, 10>& a = raw[i];
    sums[i].n = a[0];
    sums[i].s = Eigen::Vector3d(a[1], a[2], a[3]);
    sums[i].ss << a[4], a[5], a[6], a[5], a[7], a[8], a[6], a[8], a[9];
  }
  std::vector<Plane> cell_plane(cells);
  std::vector<char> planar(cells, 0);
  const double cos_incidence = std::cos(c.max_incidence_deg * M_PI / 180);
  for (int i = 0; i < cells; ++i) {
    const int cw = std::min(side, W - (i % cols) * side), ch = std::min(side, H - (i / cols) * side);
    if (sums[i].n < c.min_valid_fraction * cw * ch || sums[i].n < 4) continue;
    cell_plane[i] = Fit(sums[i]);
    // Planar: flat within the sensor's sigmas, and facing the camera by less than the largest
    // incidence. A cell across a depth edge, a thin strip of the nearer surface before the farther,
    // fits a plane that contains the line of sight and can pass the rms test; no sensor sees a real
    // surface at such a grazing angle.
    const Plane& f = cell_plane[i];
    planar[i] = f.rms < c.planar_sigmas * sigma(f.centroid.z()) && std::abs(f.normal.dot(f.centroid.normalized())) >= cos_incidence;
  }

  // 2. Region growing from the flattest cells.
  std::vector<int> order;
  for (int i = 0; i < cells; ++i) {
    if (planar[i]) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cell_plane[a].rms < cell_plane[b].rms; });
  const double cos_wide = std::cos(std::min(80.0, 2 * o.angular_threshold_deg) * M_PI / 180);
  std::vector<int> region(cells, -1);
  std::vector<Sums> region_sums;
  std::vector<Plane> region_plane;
  for (int seed : order) {
    if (region[seed] >= 0) continue;
    const int r = static_cast<int>(region_sums.size());
    region_sums.push_back(sums[seed]);
    region_plane.push_back(cell_plane[seed]);
    region[seed] = r;
    std::queue<int> open;
    open.push(seed);
    int since_fit = 0;
    while (!open.empty()) {
      const int i = open.front();
      open.pop();
      const int cu = i % cols, cv_ = i / cols;
      const int next[4][2] = {{cu - 1, cv_}, {cu + 1, cv_}, {cu, cv_ - 1}, {cu, cv_ + 1}};
      for (const auto& [nu, nv] : next) {
        if (nu < 0 || nv < 0 || nu >= cols || nv >= rows) continue;
        const int j = nv * cols + nu;
        if (!planar[j] || region[j] >= 0) continue;
        // The cell's own normal within twice the angle (a noisy cell's fit scatters; a crease's does not
        // come near), and its points near the region's plane: their rms distance to it, from the sums.
        const Plane& p = region_plane[r];
        if (p.normal.dot(cell_plane[j].normal) < cos_wide) continue;
        if (RmsDistance(sums[j], p) > reach(cell_plane[j].centroid.z())) continue;
        region[j] = r;
        region_sums[r].Add(sums[j]);
        if (++since_fit >= 4) region_plane[r] = Fit(region_sums[r]), since_fit = 0;
        open.push(j);
      }
    }
    region_plane[r] = Fit(region_sums[r]);
  }

  // 3. Adjacent regions of one plane joined.
  const int n = static_cast<int>(region_sums.size());
  std::vector<int> parent = Singletons(n);
  // One plane: the normals within twice the angle, and each region's points, rms, within reach of the
  // other's plane (as a cell joins a region).
  auto same_plane = [&](int a, int b) {
    const Plane &pa = region_plane[a], &pb = region_plane[b];
    return pa.normal.dot(pb.normal) >= cos_wide && RmsDistance(region_sums[b], pa) <= reach(pb.centroid.z()) &&
           RmsDistance(region_sums[a], pb) <= reach(pa.centroid.z());
  };
  // Region b into region a (both roots), a's plane refitted over both.
  auto join = [&](int a, int b) {
    parent[b] = a;
    region_sums[a].Add(region_sums[b]);
    region_plane[a] = Fit(region_sums[a]);
  };
  for (bool joined = true; joined;) {
    joined = false;
    for (int i = 0; i < cells; ++i) {
      if (region[i] < 0) continue;
      for (int j : {i + 1, i + cols}) {
        if ((j == i + 1 && (i + 1) % cols == 0) || j >= cells || region[j] < 0) continue;
        const int a = Root(parent, region[i]), b = Root(parent, region[j]);
        if (a == b || !same_plane(a, b)) continue;
        join(a, b);
        joined = true;
      }
    }
  }
  // Coplanar regions that something in front of their plane splits (a table under the objects on it)
  // joined too: along the image line between their centroids every pixel with depth lies on the plane
  // (within reach) or in front of it. One behind it (a gap: the recess between two drawer fronts, the
  // floor past a table's edge) keeps them apart.
  auto pixel_of = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d(k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy); };
  auto nothing_behind = [&](const Plane& plane, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    const int steps = static_cast<int>(std::ceil((to - from).norm()));
    for (int t = 0; t <= steps; ++t) {
      const Eigen::Vector2d q = from + (to - from) * (steps == 0 ? 0.0 : static_cast<double>(t) / steps);
      const int u = static_cast<int>(std::lround(q.x())), v = static_cast<int>(std::lround(q.y()));
      if (u < 0 || v < 0 || u >= W || v >= H) return false;
      const cv::Vec3f& p = points.at<cv::Vec3f>(v, u);
      if (!std::isfinite(p[2])) continue;
      const Eigen::Vector3d x(p[0], p[1], p[2]);
      // Signed: positive towards the camera (the normal points to it).
      const double height = plane.normal.dot(x) + plane.d;
      if (height < -reach(x.z())) return false;
    }
    return true;
  };
  for (bool joined = true; joined;) {
    joined = false;
    for (int a = 0; a < n && !joined; ++a) {
      if (Root(parent, a) != a) continue;
      for (int b = a + 1; b < n && !joined; ++b) {
        if (Root(parent, b) != b || !same_plane(a, b)) continue;
        Sums both = region_sums[a];
        both.Add(region_sums[b]);
        if (!nothing_behind(Fit(both), pixel_of(region_plane[a].centroid), pixel_of(region_plane[b].centroid))) continue;
        join(a, b);
        joined = true;
      }
    }
  }
  for (int i = 0; i < cells; ++i) {
    if (region[i] >= 0) region[i] = Root(parent, region[i]);
  }

  // 4. Each valid pixel to the nearest plane among its cell's and the neighbouring cells' regions
  // (each cell's distinct ones listed once, in the order of the 3 x 3 block).
  std::vector<std::vector<int>> tried(cells);  // the regions each cell's pixels have been compared with
  for (int i = 0; i < cells; ++i) {
    const int cu = i % cols, cv_ = i / cols;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int nu = cu + du, nv = cv_ + dv;
        if (nu < 0 || nv < 0 || nu >= cols || nv >= rows) continue;
        const int r = region[nv * cols + nu];
        if (r >= 0 && std::find(tried[i].begin(), tried[i].end(), r) == tried[i].end()) tried[i].push_back(r);
      }
    }
  }
  // The region among `candidates` whose plane lies nearest to q, within reach; -1 for none.
  auto nearest_region = [&](const cv::Vec3f& p, const std::vector<int>& candidates) {
    const Eigen::Vector3d q(p[0], p[1], p[2]);
    int best = -1;
    double nearest = reach(q.z());
    for (int r : candidates) {
      const double d = region_plane[r].Distance(q);
      if (d <= nearest) nearest = d, best = r;
    }
    return best;
  };
  cv::Mat labels(H, W, CV_32SC1, cv::Scalar(-1));
  std::vector<int> pixels(n, 0);
  // Per cell: the planes its pixels took, and whether valid pixels without a plane remain (open).
  std::vector<std::vector<int>> took(cells);
  std::vector<char> open(cells, 0);
  auto note = [&](int cell, int label) {
    if (label < 0) open[cell] = 1;
    else if (std::find(took[cell].begin(), took[cell].end(), label) == took[cell].end()) took[cell].push_back(label);
  };
  for (int v = 0; v < H; ++v) {
    const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
    int* l = labels.ptr<int>(v);
    for (int cell = (v / side) * cols, cu = 0; cu < cols; ++cu, ++cell) {
      int last = -2;  // the label noted last in this run of the row
      for (int u = cu * side, end = std::min(W, u + side); u < end; ++u) {
        if (!std::isfinite(p[u][2])) continue;
        const int best = tried[cell].empty() ? -1 : nearest_region(p[u], tried[cell]);
        l[u] = best;
        if (best >= 0) ++pixels[best];
        if (best != last) note(cell, best), last = best;
      }
    }
  }
  // Then, pass by pass, the pixels still without a plane try the planes that the neighbouring cells'
  // pixels took in the pass before (and this cell has not tried): a surface narrower than a cell (a
  // finger beside the palm, a handle's bar) follows its plane past the cells that fit it, as far as
  // its pixels stay within reach of the plane.
  std::vector<char> changed(cells, 0);
  for (int i = 0; i < cells; ++i) changed[i] = !took[i].empty();
  auto each_pixel = [&](int cell, auto&& f) {
    const int cu = cell % cols, cv_ = cell / cols;
    for (int v = cv_ * side, v_end = std::min(H, v + side); v < v_end; ++v) {
      const cv::Vec3f* p = points.ptr<cv::Vec3f>(v);
      int* l = labels.ptr<int>(v);
      for (int u = cu * side, u_end = std::min(W, u + side); u < u_end; ++u) {
        if (std::isfinite(p[u][2])) f(p[u], l[u]);
      }
    }
  };
  for (int pass = 0; pass < c.refine_passes; ++pass) {
    std::vector<char> now(cells, 0);
    std::vector<std::vector<int>> fresh(cells);  // this pass's new candidates per cell
    for (int i = 0; i < cells; ++i) {
      if (!open[i]) continue;
      const int cu = i % cols, cv_ = i / cols;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int nu = cu + du, nv = cv_ + dv;
          if (nu < 0 || nv < 0 || nu >= cols || nv >= rows || !changed[nv * cols + nu]) continue;
          for (int r : took[nv * cols + nu]) {
            if (std::find(tried[i].begin(), tried[i].end(), r) == tried[i].end()) tried[i].push_back(r), fresh[i].push_back(r);
          }
        }
      }
    }
    bool any = false;
    for (int i = 0; i < cells; ++i) {
      if (fresh[i].empty()) continue;
      bool gained = false, left = false;
      each_pixel(i, [&](const cv::Vec3f& p, int& l) {
        if (l >= 0) return;
        l = nearest_region(p, fresh[i]);
        if (l >= 0) ++pixels[l], gained = true, note(i, l);
        else left = true;
      });
      open[i] = left;
      if (gained) now[i] = 1, any = true;
    }
    if (!any) break;
    changed = now;
  }

  // Regions of at least min_inliers pixels, largest first.
  std::vector<int> kept;
  for (int r = 0; r < n; ++r) {
    if (pixels[r] >= o.min_inliers) kept.push_back(r);
  }
  std::stable_sort(kept.begin(), kept.end(), [&](int a, int b) { return pixels[a] > pixels[b]; });
  std::vector<int> index(n, -1);
  for (size_t i = 0; i < kept.size(); ++i) index[kept[i]] = static_cast<int>(i);
  labels.forEach<int>([&](int& l, const int*) {
    if (l >= 0) l = index[l];
  });
  return PlaneSegments{labels, static_cast<int>(kept.size())};
}

}  // namespace seeksim::detector::graph

#include "scenarios/setup/green_box_layout.h"

#include <algorithm>
#include <cmath>

namespace seeksim::scenarios {

void ApplyGreenBoxLayout(GreenBoxScene& scene, const GreenBoxLayout& l) {
  scene.world->Reset("home");
  scene.SetClutter(l.clutter);
  if (l.present) {
    scene.PlaceBox(l.box.x(), l.box.y(), l.box.z());
  } else {
    scene.RemoveBox();
  }
  scene.RemoveLookalikes();
  for (const PlacedLookalike& a : l.lookalikes) scene.PlaceLookalike(a.kind, a.at.x(), a.at.y(), a.at.z());
  if (l.occluder) {
    scene.PlaceOccluder(l.occluder->x(), l.occluder->y(), l.occluder->z());
  } else {
    scene.RemoveOccluder();
  }
  scene.SetBoxColour(l.colour);
  scene.SetFloor(l.floor);
  scene.SetBoxSpecular(l.box_specular);
  scene.SetLights(l.lights);
}

Eigen::Vector3d LightColour(double kelvin) {
  // sRGB of a blackbody at these temperatures, white at 6500 K.
  static const double kTable[][4] = {{2000, 1.00, 0.54, 0.08}, {2500, 1.00, 0.63, 0.29}, {3000, 1.00, 0.71, 0.42}, {3500, 1.00, 0.77, 0.54},
                                     {4000, 1.00, 0.82, 0.64}, {5000, 1.00, 0.89, 0.80}, {6000, 1.00, 0.96, 0.93}, {6500, 1.00, 1.00, 1.00},
                                     {7500, 0.91, 0.94, 1.00}, {9000, 0.82, 0.88, 1.00}, {10000, 0.78, 0.85, 1.00}};
  const double t = std::clamp(kelvin, 2000.0, 10000.0);
  size_t i = 0;
  while (i + 2 < std::size(kTable) && kTable[i + 1][0] < t) ++i;
  const double a = (t - kTable[i][0]) / (kTable[i + 1][0] - kTable[i][0]);
  Eigen::Vector3d c;
  for (int k = 0; k < 3; ++k) c[k] = (1 - a) * kTable[i][1 + k] + a * kTable[i + 1][1 + k];
  return c / (0.299 * c.x() + 0.587 * c.y() + 0.114 * c.z());
}

Eigen::Vector2d BenchOffset(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), offset(0.12, 0.17);
  const double a = angle(rng), r = offset(rng);
  return r * Eigen::Vector2d(std::cos(a), std::sin(a));
}

GreenBoxLayout SetUpGreenBoxTrial(GreenBoxScene& scene, const GreenBoxTrialOptions& o, int i, bool present,
                                  std::mt19937_64& rng) {
  const double half = o.search.workspace.side / 2;
  GreenBoxLayout l;
  l.present = present;
  l.clutter = o.clutter;
  // The draws are made in this order, each against the scene as laid out so far.
  ApplyGreenBoxLayout(scene, l);
  if (present) {
    l.box = o.positions.empty() ? scene.RandomPlacement(rng, half) : o.positions[i % o.positions.size()];
    scene.PlaceBox(l.box.x(), l.box.y(), l.box.z());
  }
  if (o.lookalikes_max > 0) {
    // How many, then which kinds (each at most once: the scene has one of each), then where.
    const int n = std::uniform_int_distribution<int>(o.lookalikes_min, o.lookalikes_max)(rng);
    std::vector<std::string> kinds = o.lookalike_kinds;
    std::shuffle(kinds.begin(), kinds.end(), rng);
    for (int k = 0; k < std::min<int>(n, static_cast<int>(kinds.size())); ++k) {
      const Eigen::Vector3d at = scene.RandomPlacement(rng, half, scene.lookalike_bodies.at(kinds[k]));
      l.lookalikes.push_back({kinds[k], at});
      scene.PlaceLookalike(kinds[k], at.x(), at.y(), at.z());
    }
  }
  if (!o.luminosities.empty()) {
    const size_t p = std::max<size_t>(1, o.positions.size());
    l.luminosity = o.luminosities[(i / p) % o.luminosities.size()];
  } else if (o.luminosity_max > o.luminosity_min) {
    l.luminosity = std::uniform_real_distribution<double>(o.luminosity_min, o.luminosity_max)(rng);
  } else {
    l.luminosity = o.luminosity_min;
  }
  if (o.occluder) {
    const Eigen::Vector2d offset = BenchOffset(rng);
    const Eigen::Vector2d at = present ? Eigen::Vector2d(l.box.head<2>() + offset)
                                       : Eigen::Vector2d(scene.RandomPlacement(rng, half, scene.occluder_body).head<2>());
    l.occluder = Eigen::Vector3d(at.x(), at.y(), std::uniform_real_distribution<double>(-M_PI, M_PI)(rng));
    scene.PlaceOccluder(l.occluder->x(), l.occluder->y(), l.occluder->z());
  }
  if (o.colour_jitter > 0) {
    std::uniform_real_distribution<double> c(1 - o.colour_jitter, 1);
    const double r = c(rng), g = c(rng), b = c(rng);
    l.colour = Eigen::Vector3d(r, g, b);
    scene.SetBoxColour(l.colour);
  }
  // The world's variation beyond the paper's, after its draws.
  const GreenBoxWorld& w = o.world;
  if (!w.floors.empty()) {
    l.floor = w.floors[std::uniform_int_distribution<size_t>(0, w.floors.size() - 1)(rng)];
    scene.SetFloor(l.floor);
  }
  if (w.green_things_max > 0) {
    const int n = std::uniform_int_distribution<int>(w.green_things_min, w.green_things_max)(rng);
    std::vector<std::string> kinds = GreenThingKinds();
    std::shuffle(kinds.begin(), kinds.end(), rng);
    for (int k = 0; k < std::min<int>(n, static_cast<int>(kinds.size())); ++k) {
      const Eigen::Vector3d at = scene.RandomPlacement(rng, half, scene.lookalike_bodies.at(kinds[k]));
      l.lookalikes.push_back({kinds[k], at});
      scene.PlaceLookalike(kinds[k], at.x(), at.y(), at.z());
    }
  }
  if (w.box_specular_max >= 0) {
    l.box_specular = std::uniform_real_distribution<double>(w.box_specular_min, w.box_specular_max)(rng);
    scene.SetBoxSpecular(l.box_specular);
  }
  if (w.lamps_max > 0 || w.temperature_max_k > 0 || w.sun_tilt_max_deg >= 0) {
    l.lights = scene.lights_home;
    std::uniform_real_distribution<double> unit(0, 1);
    for (LightSetting& light : l.lights) {
      if (light.name == "sun" && w.sun_tilt_max_deg >= 0) {
        const double tilt = unit(rng) * w.sun_tilt_max_deg * M_PI / 180, azimuth = (2 * unit(rng) - 1) * M_PI;
        light.dir = Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
      }
    }
    const int lamps = w.lamps_max > 0 ? std::uniform_int_distribution<int>(w.lamps_min, w.lamps_max)(rng) : 0;
    int on = 0;
    for (LightSetting& light : l.lights) {
      if (light.name.rfind("lamp_", 0) != 0 || on >= lamps) continue;
      // Aimed at a random point of the workspace from where the lamp hangs.
      const int id = mj_name2id(&scene.world->model(), mjOBJ_LIGHT, light.name.c_str());
      const Eigen::Vector3d from(scene.world->model().light_pos[3 * id], scene.world->model().light_pos[3 * id + 1],
                                 scene.world->model().light_pos[3 * id + 2]);
      const Eigen::Vector3d target((2 * unit(rng) - 1) * half, (2 * unit(rng) - 1) * half, 0);
      light.active = true;
      light.dir = (target - from).normalized();
      ++on;
    }
    if (w.temperature_max_k > 0) {
      for (LightSetting& light : l.lights) light.colour = LightColour(w.temperature_min_k + unit(rng) * (w.temperature_max_k - w.temperature_min_k));
    }
    scene.SetLights(l.lights);
  }
  return l;
}

}  // namespace seeksim::scenarios

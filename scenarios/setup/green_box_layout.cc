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
  return l;
}

}  // namespace seeksim::scenarios

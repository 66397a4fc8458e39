#pragma once
// Seed 000's early recognition (Algorithms 1 and 2) applied to seed 001's
// sensors. A look reads its sensors one at a time in an order; after each,
// the network's evidence bounds (BayesNet::EvidenceBounds) say how far the
// sensors not read yet could move the region's posterior. Once it lies below
// the search's lower cut, or at or above its upper one, whatever they could
// read, the look is settled and they are skipped (left out of Eq. 5, as an
// unread sensor is).
//
// Colour comes first in every order: its blobs are the candidates the other
// two sensors read, and their fitted poses say which region each stands in.
// The order of the rest is learned by Algorithm 2 on training samples, each
// with its levels and its sensors' measured times: repeatedly append the
// sensor of the highest h(S) = (n_S / N) / c(S), where N counts the samples
// the order so far leaves open, n_S those S then settles, and c(S) is S's mean
// time on those N.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "detector/fusion/bayes_net.h"

namespace seeksim::detector::fusion {

enum class Settled { kOpen, kBelow, kAtOrAbove };
// Where the posteriors of the bounds (low, high) put a look under `settle`.
Settled SettledBy(const std::pair<Evidence, Evidence>& bounds, const Settle& settle);

using SensorSequence = std::array<Sensor, kNumSensors>;
inline constexpr SensorSequence kFileOrder = {Sensor::kColour, Sensor::kShape, Sensor::kTexture};

// One training sample: what its sensors read and what each reading took (all read).
struct SensorSample {
  Observation observation;
  bool present = false;
  std::array<double, kNumSensors> seconds{};
};

// An order replayed on samples.
struct SensorReplay {
  double seconds = 0;                      // the time of the sensors read
  double all_seconds = 0;                  // every sensor on every sample
  std::array<long, kNumSensors> reads{};   // samples each sensor read
  long settled_early = 0;                  // samples settled before their last sensor
  long changed = 0;                        // samples whose decision differs from every sensor's (0 by the bounds)
  int samples = 0;                         // those the network can judge (the others are left out)
};
SensorReplay ReplaySensorOrder(const BayesNet& cpt, const std::vector<SensorSample>& samples, const SensorSequence& order,
                               const Settle& settle);

struct SensorOrder {
  SensorSequence sensors = kFileOrder;
  std::string policy = "file";             // file | greedy (Algorithm 2)
  Settle settle;                           // the rule it was learned under
  SensorReplay replay;                     // of the order on the samples it was learned from
  std::array<double, kNumSensors> mean_seconds{};  // each sensor's mean time per sample there
  nlohmann::json ToJson() const;
  // Throws naming `source` and the field on anything malformed.
  static SensorOrder FromJson(const nlohmann::json& json, const std::string& source);
  std::string Names() const;               // "colour, texture, shape"
};

// Algorithm 2 on the samples (colour first); throws on no samples. Samples of a view the network
// cannot judge (no reading of a class there) are left out; with none left the order is the file's.
SensorOrder LearnSensorOrder(const BayesNet& cpt, const std::vector<SensorSample>& samples, const Settle& settle);

}  // namespace seeksim::detector::fusion

#include "detector/fusion/sensor_order.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/check.h"
#include "sim/json_fields.h"

namespace seeksim::detector::fusion {

void Settle::Validate() const {
  SEEKSIM_THROW_UNLESS(std::isfinite(prior) && prior >= 0 && prior <= 1, "settle prior = " << prior << " must be in [0, 1]");
  SEEKSIM_THROW_UNLESS(std::isfinite(below) && std::isfinite(at_or_above) && below >= 0,
                       "settle cuts below = " << below << ", at_or_above = " << at_or_above << " must be finite, below >= 0");
}

Settled SettledBy(const std::pair<Evidence, Evidence>& bounds, const Settle& settle) {
  if (settle.never()) return Settled::kOpen;
  // Below both cuts: a look the upper cut would declare is never settled low.
  if (bounds.second.Posterior(settle.prior) < std::min(settle.below, settle.at_or_above)) return Settled::kBelow;
  if (bounds.first.Posterior(settle.prior) >= settle.at_or_above) return Settled::kAtOrAbove;
  return Settled::kOpen;
}

namespace {

// Whether the network can judge the observation's view at all: a network of plain counts (no smoothing)
// trained on too few samples may hold no reading of one class there. Such samples teach no order.
bool Judgeable(const BayesNet& cpt, const Observation& o) {
  return cpt.Informs(Sensor::kColour, o.partial) && cpt.Informs(Sensor::kShape, o.partial);
}

// A sample as far as some of its sensors have read it, the rest pending.
class Partial {
 public:
  explicit Partial(const Observation& whole) : whole_(whole), seen_(whole) {
    seen_.read.fill(false);
    pending_.fill(true);
  }
  void Read(Sensor sensor) {
    const int s = static_cast<int>(sensor);
    seen_.read[s] = whole_.read[s];
    pending_[s] = false;
  }
  // Where the bounds of what the pending sensors could read put the sample.
  Settled By(const BayesNet& cpt, const Settle& settle) const { return SettledBy(cpt.EvidenceBounds(seen_, pending_), settle); }
  const Observation& seen() const { return seen_; }

 private:
  const Observation& whole_;
  Observation seen_;
  std::array<bool, kNumSensors> pending_;
};

// The decision a whole observation gives (kOpen: between the cuts).
Settled Decision(const BayesNet& cpt, const Observation& o, const Settle& settle) {
  const Evidence e = cpt.Likelihoods(o);
  return SettledBy({e, e}, settle);
}

}  // namespace

SensorReplay ReplaySensorOrder(const BayesNet& cpt, const std::vector<SensorSample>& samples, const SensorSequence& order,
                               const Settle& settle) {
  SEEKSIM_THROW_UNLESS(order[0] == Sensor::kColour, "sensor order: colour must come first (its blobs are the candidates)");
  SensorReplay r;
  for (const SensorSample& x : samples) {
    if (!Judgeable(cpt, x.observation)) continue;
    ++r.samples;
    Partial partial(x.observation);
    for (int s = 0; s < kNumSensors; ++s) r.all_seconds += x.seconds[s];
    for (int k = 0; k < kNumSensors; ++k) {
      partial.Read(order[k]);
      r.seconds += x.seconds[static_cast<int>(order[k])];
      ++r.reads[static_cast<int>(order[k])];
      if (k + 1 == kNumSensors) break;
      if (partial.By(cpt, settle) != Settled::kOpen) {
        ++r.settled_early;
        break;
      }
    }
    r.changed += Decision(cpt, partial.seen(), settle) != Decision(cpt, x.observation, settle);
  }
  return r;
}

SensorOrder LearnSensorOrder(const BayesNet& cpt, const std::vector<SensorSample>& samples, const Settle& settle) {
  SEEKSIM_THROW_UNLESS(!samples.empty(), "sensor order: no training samples to learn it from");
  settle.Validate();
  SensorOrder o;
  o.policy = "greedy";
  o.settle = settle;
  for (const SensorSample& x : samples) {
    for (int s = 0; s < kNumSensors; ++s) o.mean_seconds[s] += x.seconds[s] / samples.size();
  }
  std::vector<Sensor> chosen = {Sensor::kColour}, remaining = {Sensor::kShape, Sensor::kTexture};
  while (!remaining.empty()) {
    Sensor best = remaining.front();
    double best_h = -1;
    for (Sensor f : remaining) {
      // N: the samples the order so far leaves open; n_F: those F settles; c(F): F's mean time on them.
      double N = 0, n = 0, seconds = 0;
      for (const SensorSample& x : samples) {
        if (!Judgeable(cpt, x.observation)) continue;
        Partial partial(x.observation);
        for (Sensor s : chosen) partial.Read(s);
        if (partial.By(cpt, settle) != Settled::kOpen) continue;
        ++N;
        seconds += x.seconds[static_cast<int>(f)];
        partial.Read(f);
        n += partial.By(cpt, settle) != Settled::kOpen;
      }
      const double c = N > 0 ? seconds / N : 0;
      const double h = N == 0 ? std::numeric_limits<double>::infinity() : (n / N) / std::max(c, 1e-12);
      if (h > best_h) best_h = h, best = f;
    }
    chosen.push_back(best);
    remaining.erase(std::find(remaining.begin(), remaining.end(), best));
  }
  std::copy(chosen.begin(), chosen.end(), o.sensors.begin());
  o.replay = ReplaySensorOrder(cpt, samples, o.sensors, settle);
  return o;
}

std::string SensorOrder::Names() const {
  std::string names;
  for (Sensor s : sensors) names += (names.empty() ? "" : ", ") + std::string(kSensorNames[static_cast<int>(s)]);
  return names;
}

nlohmann::json SensorOrder::ToJson() const {
  nlohmann::json j;
  for (Sensor s : sensors) j["order"].push_back(kSensorNames[static_cast<int>(s)]);
  j["policy"] = policy;
  j["settle"] = {{"prior", settle.prior}, {"below", settle.below}, {"at_or_above", settle.at_or_above}};
  nlohmann::json mean;
  for (int s = 0; s < kNumSensors; ++s) mean[kSensorNames[s]] = mean_seconds[s];
  j["mean_seconds"] = mean;
  j["samples"] = replay.samples;
  j["modelled_seconds"] = replay.seconds;
  j["all_sensors_seconds"] = replay.all_seconds;
  j["settled_early"] = replay.settled_early;
  return j;
}

SensorOrder SensorOrder::FromJson(const nlohmann::json& j, const std::string& source) {
  const std::string where = source + ": sensor_order";
  SEEKSIM_THROW_UNLESS(j.is_object(), where << " must be an object");
  json::CheckKeys(j, {"order", "policy", "settle", "mean_seconds", "samples", "modelled_seconds", "all_sensors_seconds",
                      "settled_early"}, where);
  SensorOrder o;
  o.policy = json::String(j, "policy", where);
  SEEKSIM_THROW_UNLESS(o.policy == "file" || o.policy == "greedy", where << ": field 'policy' = '" << o.policy
                                                                        << "' must be file or greedy");
  const nlohmann::json& order = json::Array(j, "order", kNumSensors, where);
  std::array<bool, kNumSensors> seen{};
  for (int k = 0; k < kNumSensors; ++k) {
    const auto name = std::find_if(kSensorNames.begin(), kSensorNames.end(),
                                   [&](const char* n) { return order[k].is_string() && order[k].get<std::string>() == n; });
    SEEKSIM_THROW_UNLESS(name != kSensorNames.end(), where << ": field 'order[" << k << "]' = " << json::Shown(order[k])
                                                           << " is not colour, shape or texture");
    const int s = static_cast<int>(name - kSensorNames.begin());
    SEEKSIM_THROW_UNLESS(!seen[s], where << ": field 'order' names " << kSensorNames[s] << " twice");
    seen[s] = true;
    o.sensors[k] = static_cast<Sensor>(s);
  }
  SEEKSIM_THROW_UNLESS(o.sensors[0] == Sensor::kColour, where << ": field 'order' must begin with colour (its blobs are the candidates)");
  const nlohmann::json& settle = json::Object(j, "settle", where);
  json::CheckKeys(settle, {"prior", "below", "at_or_above"}, where + ".settle");
  o.settle = {json::NumberIn(settle, "prior", 0, 1, where + ".settle"), json::NumberIn(settle, "below", 0, 1, where + ".settle"),
              json::NumberIn(settle, "at_or_above", 0, 2, where + ".settle")};
  o.settle.Validate();
  return o;
}

}  // namespace seeksim::detector::fusion

#include "detector/fusion/bayes_net.h"

#include <cmath>

#include "sim/check.h"
#include "sim/json_fields.h"

namespace seeksim::detector::fusion {

BayesNet::BayesNet(double prior_present, double laplace) : prior_(prior_present), laplace_(laplace) {
  SEEKSIM_THROW_UNLESS(std::isfinite(prior_present) && prior_present > 0 && prior_present < 1,
                       "cpt.prior = " << prior_present << " must be in (0, 1)");
  SEEKSIM_THROW_UNLESS(std::isfinite(laplace) && laplace >= 0, "cpt.laplace = " << laplace << " must be >= 0");
}

void BayesNet::Count(const Observation& observation, bool present) {
  Counts& counts = observation.partial ? partial_counts_ : counts_;
  for (int s = 0; s < kNumSensors; ++s) {
    if (observation.read[s]) counts[s][present ? 1 : 0][static_cast<int>(observation.levels[s])] += 1;
  }
}

namespace {
// Colour and shape read every sample; texture may read none (too little of the face shows).
bool ReadsEverySample(int sensor) { return sensor != static_cast<int>(Sensor::kTexture); }

double RowTotal(const std::array<double, kNumLevels>& row) {
  double total = 0;
  for (double c : row) total += c;
  return total;
}
}  // namespace

const BayesNet::Counts& BayesNet::TablesFor(bool partial) const { return partial && has_partial() ? partial_counts_ : counts_; }

bool BayesNet::Informs(Sensor sensor, bool partial) const {
  const auto& rows = TablesFor(partial)[static_cast<int>(sensor)];
  return RowTotal(rows[0]) + kNumLevels * laplace_ > 0 && RowTotal(rows[1]) + kNumLevels * laplace_ > 0;
}

bool BayesNet::has_partial() const {
  // Colour reads every sample, so its rows hold the class totals.
  return RowTotal(partial_counts_[0][0]) > 0 && RowTotal(partial_counts_[0][1]) > 0;
}

bool BayesNet::empty() const {
  for (const Counts* counts : {&counts_, &partial_counts_}) {
    if (RowTotal((*counts)[0][0]) > 0 || RowTotal((*counts)[0][1]) > 0) return false;
  }
  return true;
}

double BayesNet::Likelihood(Sensor sensor, Level level, bool present, bool partial) const {
  const auto& row = TablesFor(partial)[static_cast<int>(sensor)][present ? 1 : 0];
  const double total = RowTotal(row) + kNumLevels * laplace_;
  SEEKSIM_THROW_UNLESS(total > 0, "CPT row of " << kSensorNames[static_cast<int>(sensor)] << " for O="
                                                << (present ? "T" : "F")
                                                << " is empty: train with both classes or use laplace > 0");
  return (row[static_cast<int>(level)] + laplace_) / total;
}

double BayesNet::Posterior(const Observation& observation) const { return Posterior(observation, prior_); }

double Evidence::Posterior(double prior) const {
  SEEKSIM_THROW_UNLESS(std::isfinite(prior) && prior >= 0 && prior <= 1, "prior " << prior << " must be in [0, 1]");
  // Equation 5's numerator for each value of O; equation 6 is their sum.
  const double present = prior * given_present, absent = (1 - prior) * given_absent;
  return present + absent > 0 ? present / (present + absent) : prior;
}

Evidence BayesNet::Likelihoods(const Observation& observation) const {
  Evidence e;
  for (int s = 0; s < kNumSensors; ++s) {
    const Sensor sensor = static_cast<Sensor>(s);
    if (!observation.read[s] || (!ReadsEverySample(s) && !Informs(sensor, observation.partial))) continue;
    e.given_present *= Likelihood(sensor, observation.levels[s], true, observation.partial);
    e.given_absent *= Likelihood(sensor, observation.levels[s], false, observation.partial);
  }
  return e;
}

std::pair<Evidence, Evidence> BayesNet::EvidenceBounds(const Observation& observation,
                                                       const std::array<bool, kNumSensors>& pending) const {
  Evidence low = Likelihoods(observation), high = low;
  for (int s = 0; s < kNumSensors; ++s) {
    const Sensor sensor = static_cast<Sensor>(s);
    if (!pending[s] || observation.read[s] || (!ReadsEverySample(s) && !Informs(sensor, observation.partial))) continue;
    // Ratios compared cross-multiplied: a smoothed-free row may hold a zero.
    std::pair<double, double> lowest{1, 0}, highest{0, 1};  // (given present, given absent): ratios +inf and 0
    bool first = true;
    for (int l = 0; l < kNumLevels; ++l) {
      const double p = Likelihood(sensor, static_cast<Level>(l), true, observation.partial);
      const double a = Likelihood(sensor, static_cast<Level>(l), false, observation.partial);
      if (p == 0 && a == 0) continue;  // a level neither class ever gave cannot be read
      if (first || p * lowest.second < lowest.first * a) lowest = {p, a};
      if (first || p * highest.second > highest.first * a) highest = {p, a};
      first = false;
    }
    low.given_present *= lowest.first, low.given_absent *= lowest.second;
    high.given_present *= highest.first, high.given_absent *= highest.second;
  }
  return {low, high};
}

double BayesNet::Posterior(const Observation& observation, double prior_present) const {
  return Likelihoods(observation).Posterior(prior_present);
}

nlohmann::json BayesNet::SensorsJson(bool partial) const {
  nlohmann::json sensors;
  const Counts& tables = counts(partial);
  for (int s = 0; s < kNumSensors; ++s) {
    nlohmann::json sensor;
    sensor["counts_present"] = tables[s][1];
    sensor["counts_absent"] = tables[s][0];
    // Likelihoods of the tables the network uses.
    if ((!partial || has_partial()) && (ReadsEverySample(s) || Informs(static_cast<Sensor>(s), partial))) {
      std::array<double, kNumLevels> p_present{}, p_absent{};
      for (int l = 0; l < kNumLevels; ++l) {
        p_present[l] = Likelihood(static_cast<Sensor>(s), static_cast<Level>(l), true, partial);
        p_absent[l] = Likelihood(static_cast<Sensor>(s), static_cast<Level>(l), false, partial);
      }
      sensor["p_given_present"] = p_present;
      sensor["p_given_absent"] = p_absent;
    }
    sensors[kSensorNames[s]] = sensor;
  }
  return sensors;
}

nlohmann::json BayesNet::ToJson() const {
  nlohmann::json j;
  j["prior_present"] = prior_;
  j["laplace"] = laplace_;
  j["levels"] = kLevelNames;
  j["sensors"] = SensorsJson(false);
  j["partial_view"] = {{"sensors", SensorsJson(true)}};
  return j;
}

void BayesNet::ReadSensors(const nlohmann::json& sensors, bool partial, const std::string& where) {
  Counts& counts = partial ? partial_counts_ : counts_;
  json::CheckKeys(sensors, {kSensorNames[0], kSensorNames[1], kSensorNames[2]}, where);
  for (int s = 0; s < kNumSensors; ++s) {
    const std::string name = kSensorNames[s];
    const std::string at = where + "." + name;
    const nlohmann::json& sensor = json::Object(sensors, name, where);
    json::CheckKeys(sensor, {"counts_present", "counts_absent", "p_given_present", "p_given_absent"}, at);
    for (const auto& [field, o] : {std::pair<std::string, int>{"counts_present", 1}, {"counts_absent", 0}}) {
      const nlohmann::json& c = json::Array(sensor, field, kNumLevels, at);
      for (int l = 0; l < kNumLevels; ++l) {
        counts[s][o][l] = json::NumberIn(c[l], 0, 1e12, at + ": field '" + field + "[" + std::to_string(l) + "]'");
      }
    }
  }
  // Colour and shape read every sample: their rows of one class hold the same total. Texture reads
  // no more samples than they do.
  for (int o = 0; o < 2; ++o) {
    for (int s = 1; s < kNumSensors; ++s) {
      const bool ok = ReadsEverySample(s) ? RowTotal(counts[s][o]) == RowTotal(counts[0][o])
                                          : RowTotal(counts[s][o]) <= RowTotal(counts[0][o]);
      SEEKSIM_THROW_UNLESS(ok, where << "." << kSensorNames[s] << ": field '" << (o ? "counts_present" : "counts_absent")
                                     << "' sums to " << RowTotal(counts[s][o])
                                     << (ReadsEverySample(s) ? ", not the " : ", more than the ")
                                     << RowTotal(counts[0][o]) << " samples the colour row counts");
    }
  }
}

void BayesNet::CheckLikelihoods(const nlohmann::json& sensors, bool partial, const std::string& where) const {
  const Counts& tables = counts(partial);
  for (int s = 0; s < kNumSensors; ++s) {
    const std::string name = kSensorNames[s];
    const std::string at = where + "." + name;
    const nlohmann::json& sensor = sensors.at(name);
    // The likelihoods are written beside the counts for people to read; they must be what the counts give.
    for (const auto& [field, present] : {std::pair<std::string, bool>{"p_given_present", true}, {"p_given_absent", false}}) {
      if (!ReadsEverySample(s) && !Informs(static_cast<Sensor>(s), partial)) {  // no reading of a class: it tells nothing
        SEEKSIM_THROW_UNLESS(!sensor.contains(field), at << ": field '" << field << "' is given, but the texture sensor "
                                                            "read no sample of one class, so it tells nothing");
        continue;
      }
      if (!partial || has_partial()) {
        SEEKSIM_THROW_UNLESS(RowTotal(tables[s][present ? 1 : 0]) + kNumLevels * laplace_ > 0,
                             at << ": every count of '" << (present ? "counts_present" : "counts_absent")
                                << "' is 0 and laplace is 0, so P(" << name << " | O=" << (present ? "T" : "F")
                                << ") is undefined: train with both classes or set laplace > 0");
      }
      if (!sensor.contains(field)) continue;
      SEEKSIM_THROW_UNLESS(!partial || has_partial(), at << ": field '" << field << "' is given, but the partial-view "
                                                            "counts do not hold both classes, so the full-view tables are used");
      const nlohmann::json& p = json::Array(sensor, field, kNumLevels, at);
      for (int l = 0; l < kNumLevels; ++l) {
        const std::string what = at + ": field '" + field + "[" + std::to_string(l) + "]'";
        const double v = json::NumberIn(p[l], 0, 1, what);
        const double derived = Likelihood(static_cast<Sensor>(s), static_cast<Level>(l), present, partial);
        SEEKSIM_THROW_UNLESS(std::abs(v - derived) <= 1e-6, what << " = " << v << " is not what the counts give (" << derived
                                                                  << "); the counts are the model: edit them instead");
      }
    }
  }
}

BayesNet BayesNet::FromJson(const nlohmann::json& j, const std::string& source) {
  const std::string where = source + ": cpt";
  json::CheckKeys(j, {"prior_present", "laplace", "levels", "sensors", "partial_view"}, where);
  const double prior = json::NumberIn(j, "prior_present", 0, 1, where);
  SEEKSIM_THROW_UNLESS(prior > 0 && prior < 1, where << ": field 'prior_present' = " << prior << " must be in (0, 1)");
  BayesNet net(prior, json::NumberIn(j, "laplace", 0, 1e6, where));
  const nlohmann::json& full = json::Object(j, "sensors", where);
  const nlohmann::json& partial_view = json::Object(j, "partial_view", where);
  json::CheckKeys(partial_view, {"sensors"}, where + ".partial_view");
  const nlohmann::json& partial = json::Object(partial_view, "sensors", where + ".partial_view");
  net.ReadSensors(full, false, where + ".sensors");
  net.ReadSensors(partial, true, where + ".partial_view.sensors");
  net.CheckLikelihoods(full, false, where + ".sensors");
  net.CheckLikelihoods(partial, true, where + ".partial_view.sensors");
  return net;
}

}  // namespace seeksim::detector::fusion

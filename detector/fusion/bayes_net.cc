#include "detector/fusion/bayes_net.h"

#include <cmath>

#include "sim/check.h"

namespace seeksim::detector::fusion {

BayesNet::BayesNet(double prior_present, double laplace) : prior_(prior_present), laplace_(laplace) {
  SEEKSIM_THROW_UNLESS(std::isfinite(prior_present) && prior_present > 0 && prior_present < 1,
                       "cpt.prior = " << prior_present << " must be in (0, 1)");
  SEEKSIM_THROW_UNLESS(std::isfinite(laplace) && laplace >= 0, "cpt.laplace = " << laplace << " must be >= 0");
}

void BayesNet::Count(const Observation& observation, bool present) {
  for (int s = 0; s < kNumSensors; ++s) {
    counts_[s][present ? 1 : 0][static_cast<int>(observation.levels[s])] += 1;
  }
}

double BayesNet::Likelihood(Sensor sensor, Level level, bool present) const {
  const auto& row = counts_[static_cast<int>(sensor)][present ? 1 : 0];
  double total = 0;
  for (double c : row) total += c + laplace_;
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
    e.given_present *= Likelihood(static_cast<Sensor>(s), observation.levels[s], true);
    e.given_absent *= Likelihood(static_cast<Sensor>(s), observation.levels[s], false);
  }
  return e;
}

double BayesNet::Posterior(const Observation& observation, double prior_present) const {
  return Likelihoods(observation).Posterior(prior_present);
}

nlohmann::json BayesNet::ToJson() const {
  nlohmann::json j;
  j["prior_present"] = prior_;
  j["laplace"] = laplace_;
  j["levels"] = kLevelNames;
  for (int s = 0; s < kNumSensors; ++s) {
    nlohmann::json sensor;
    sensor["counts_present"] = counts_[s][1];
    sensor["counts_absent"] = counts_[s][0];
    std::array<double, kNumLevels> p_present{}, p_absent{};
    for (int l = 0; l < kNumLevels; ++l) {
      p_present[l] = Likelihood(static_cast<Sensor>(s), static_cast<Level>(l), true);
      p_absent[l] = Likelihood(static_cast<Sensor>(s), static_cast<Level>(l), false);
    }
    sensor["p_given_present"] = p_present;
    sensor["p_given_absent"] = p_absent;
    j["sensors"][kSensorNames[s]] = sensor;
  }
  return j;
}

BayesNet BayesNet::FromJson(const nlohmann::json& j, const std::string& source) {
  auto number = [&](const nlohmann::json& node, const std::string& field) {
    SEEKSIM_THROW_UNLESS(node.contains(field) && node[field].is_number(),
                         source << ": field '" << field << "' is missing or not a number");
    return node[field].get<double>();
  };
  SEEKSIM_THROW_UNLESS(j.is_object(), source << ": CPT document is not a JSON object");
  BayesNet net(number(j, "prior_present"), number(j, "laplace"));
  SEEKSIM_THROW_UNLESS(j.contains("sensors") && j["sensors"].is_object(), source << ": field 'sensors' is missing");
  for (int s = 0; s < kNumSensors; ++s) {
    const std::string name = kSensorNames[s];
    SEEKSIM_THROW_UNLESS(j["sensors"].contains(name), source << ": field 'sensors." << name << "' is missing");
    const nlohmann::json& sensor = j["sensors"][name];
    for (const auto& [field, o] : {std::pair<std::string, int>{"counts_present", 1}, {"counts_absent", 0}}) {
      SEEKSIM_THROW_UNLESS(sensor.contains(field) && sensor[field].is_array() && sensor[field].size() == kNumLevels,
                           source << ": field 'sensors." << name << "." << field << "' must be 4 counts");
      for (int l = 0; l < kNumLevels; ++l) {
        const nlohmann::json& c = sensor[field][l];
        SEEKSIM_THROW_UNLESS(c.is_number() && std::isfinite(c.get<double>()) && c.get<double>() >= 0,
                             source << ": field 'sensors." << name << "." << field << "[" << l << "]' = " << c
                                    << " must be a count >= 0");
        net.counts_[s][o][l] = c.get<double>();
      }
    }
  }
  return net;
}

}  // namespace seeksim::detector::fusion

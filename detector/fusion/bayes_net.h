#pragma once
// Seed 001's naive Bayes network: object presence O with three children, the
// discretized colour (C), shape (S) and texture (T) scores. Equation 5:
//   p(O | C S T) = p(C|O) p(S|O) p(T|O) p(O) / p(C S T),
// with equation 6's normalizer p(C S T) = sum_o p(C|o) p(S|o) p(T|o) p(o).
// CPTs are trained by counting over labelled images (section 5.5) and each
// row (one value of O) is normalized over the four levels. Smoothing: every
// count starts at `laplace` (default 1, add-one), so an unseen level never
// gives probability 0; laplace = 0 reproduces the paper's plain counts.
//
// One observed variable more than the paper's: the view V, full or partial
// (the candidate's blob fills less of its fitted silhouette than the
// detector's cut: an occluder or the image border hides part of the box).
// The sensors' CPTs are counted separately for each, p(X | O, V): a box half
// hidden by a bench scores like a look-alike on colour area and outline, and
// counting both kinds of view into one table would blunt it for full views
// (naive Bayes then counts the same occlusion three times). The full-view
// tables are the paper's Tables 1-3. A network trained on no partial view of
// either class judges a partial view by the full-view tables.
//
// A sensor may have no reading (Observation::read): it is then a missing
// child of O, summed out of equation 5, so it neither counts in training nor
// weighs in judging. Its table's rows then hold fewer samples than colour's,
// and a table with no reading of one class (without smoothing) tells nothing.

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "detector/fusion/evidence.h"
#include "detector/fusion/levels.h"

namespace seeksim::detector::fusion {

struct Observation {
  std::array<Level, kNumSensors> levels{};
  // Whether each sensor read anything: the texture sensor has no reading where too little of the
  // face shows to judge its print. An unread sensor is left out (marginalized: it says nothing
  // either way), in training and in judging, rather than read as Rejected.
  std::array<bool, kNumSensors> read{true, true, true};
  bool partial = false;  // the view V
};


class BayesNet {
 public:
  // counts[s][o][l]: training images of presence o (0 = absent, 1 = present)
  // where sensor s gave level l.
  using Counts = std::array<std::array<std::array<double, kNumLevels>, 2>, kNumSensors>;

  explicit BayesNet(double prior_present = 0.5, double laplace = 1.0);

  // Adds one labelled training image.
  void Count(const Observation& observation, bool present);
  // The full-view and the partial-view counts.
  const Counts& counts(bool partial = false) const { return partial ? partial_counts_ : counts_; }
  // Whether partial views of both classes were counted (else they are judged as full ones).
  bool has_partial() const;
  // Whether no sample was counted at all (a network not trained yet).
  bool empty() const;
  // p(level | O = present, V) for one sensor, row-normalized with smoothing.
  double Likelihood(Sensor sensor, Level level, bool present, bool partial = false) const;
  // Whether the sensor's table for the view can tell the classes apart at all: both rows hold a
  // reading, or smoothing fills them. (Colour's and shape's always do in a trained network.)
  bool Informs(Sensor sensor, bool partial = false) const;
  // The likelihoods of an observation, the product over the sensors that read it and inform.
  Evidence Likelihoods(const Observation& observation) const;
  // The least and the most that an observation could say for presence once the `pending` sensors
  // (not read in it yet) have read too, whatever they read: its likelihoods times each pending
  // sensor's level of the lowest, and of the highest, likelihood ratio. A posterior is monotone in
  // the ratio, so with any prior the observation's posterior, once read whole, lies between theirs;
  // and so does it with the pending sensors left out (each sensor has a level of ratio at most 1 and
  // one of at least 1, its rows summing to 1 both).
  std::pair<Evidence, Evidence> EvidenceBounds(const Observation& observation,
                                               const std::array<bool, kNumSensors>& pending) const;
  // Equation 5 with the network's prior p(O = present).
  double Posterior(const Observation& observation) const;
  // Equation 5 with another prior (the search passes each region's prior).
  double Posterior(const Observation& observation, double prior_present) const;
  double prior() const { return prior_; }
  double laplace() const { return laplace_; }

  nlohmann::json ToJson() const;
  // Throws naming `source` and the field on a malformed CPT document.
  static BayesNet FromJson(const nlohmann::json& json, const std::string& source);

 private:
  // The tables a view is judged by: its own, or the full-view ones when partial views of both classes
  // were not counted.
  const Counts& TablesFor(bool partial) const;
  nlohmann::json SensorsJson(bool partial) const;
  void ReadSensors(const nlohmann::json& sensors, bool partial, const std::string& where);
  void CheckLikelihoods(const nlohmann::json& sensors, bool partial, const std::string& where) const;

  Counts counts_{};
  Counts partial_counts_{};
  double prior_;
  double laplace_;
};

}  // namespace seeksim::detector::fusion

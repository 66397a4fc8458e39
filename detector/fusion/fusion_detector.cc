#include "detector/fusion/fusion_detector.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/check.h"
#include "sim/lens_distortion.h"
#include "sim/stopwatch.h"

namespace seeksim::detector::fusion {

FusionDetector::FusionDetector(FusionModel model) : model_(std::make_shared<const FusionModel>(std::move(model))) {
  model_->options.Validate();
  sensors_ = MakeSnapshotSensors(model_);
}

namespace {
using Clock = std::chrono::steady_clock;
using sim::SecondsSince;

// The likelihood ratio p(e | present) / p(e | absent) (1 where the evidence says nothing).
double Ratio(const Evidence& e) {
  if (e.given_absent > 0) return e.given_present / e.given_absent;
  return e.given_present > 0 ? INFINITY : 1.0;
}
}  // namespace

FusionDetector::Prepared FusionDetector::Prepare(const sim::SensorFrame& frame, const Eigen::Isometry3d& X_BC,
                                                 const PoseUncertainty& X_BC_sigma) const {
  // A calibrated lens's frame is seen as the pinhole image of its K.
  if (frame.intrinsics.distortion.any()) return Prepare(sim::Undistorted(frame), X_BC, X_BC_sigma);
  SEEKSIM_THROW_UNLESS(!frame.rgb.empty() && frame.rgb.type() == CV_8UC3, "FusionDetector: empty image from camera '"
                                                                              << frame.camera << "'");
  SEEKSIM_THROW_UNLESS(X_BC.matrix().allFinite(), "FusionDetector: camera pose has non-finite entries");
  const auto t0 = Clock::now();
  const FusionModel& model = *model_;
  Prepared p;
  p.frame = frame;
  p.X_BC = X_BC;
  p.X_BC_sigma = X_BC_sigma;
  // Distance from the camera to the box top, along the optical axis, for a box on the floor.
  const double axis_down = -X_BC.linear().col(2).z();
  const double height = X_BC.translation().z() - model.options.floor_z - model.box.height;
  p.distance = std::max(0.05, height / std::max(axis_down, 0.2));
  const double f = frame.intrinsics.fx;
  p.expected_area = (f * model.box.length / p.distance) * (f * model.box.width / p.distance);
  sensors_->Find(p);
  if (p.candidates.empty()) return p;
  cv::cvtColor(frame.rgb, p.grey, cv::COLOR_RGB2GRAY);
  // The colour reading's time, shared by the candidates it found.
  const double seconds = SecondsSince(t0) / p.candidates.size();
  for (Candidate& c : p.candidates) c.seconds[static_cast<int>(Sensor::kColour)] = seconds;
  return p;
}

void FusionDetector::Read(Prepared& p, Candidate& c, Sensor sensor) const {
  const int s = static_cast<int>(sensor);
  if (c.read[s]) return;
  const auto t0 = Clock::now();
  sensors_->Read(p, c, sensor);
  c.read[s] = true;
  c.seconds[s] = SecondsSince(t0);
}

void FusionDetector::ReadAll(Prepared& p) const {
  for (Candidate& c : p.candidates) {
    for (Sensor s : kFileOrder) Read(p, c, s);
  }
}

double FusionDetector::RegionColour(const Prepared& p, const ImageRegion& region) const {
  cv::Mat inside;
  cv::bitwise_and(p.object_mask(region.bounds), region.MaskInBounds(), inside);
  return std::min(1.0, cv::countNonZero(inside) / p.expected_area);
}

SensorScores FusionDetector::CandidateScores(const Prepared& p, double region_colour, const Candidate& c) const {
  SensorScores s;
  s.colour = std::max(region_colour, std::min(1.0, c.area / p.expected_area));
  s.shape_read = c.read[static_cast<int>(Sensor::kShape)];
  if (s.shape_read) s.shape = c.shape;
  s.texture_read = c.read[static_cast<int>(Sensor::kTexture)] && c.texture_read;
  if (s.texture_read) s.texture = c.texture;
  s.visible = c.visible;
  return s;
}

FusionDetector::Judgement FusionDetector::Judge(Prepared& p, const ImageRegion& region, const Settle& settle) const {
  return ReadRegion(p, region, settle, false);
}

FusionDetector::Judgement FusionDetector::Choose(Prepared& p, const ImageRegion& region) const {
  return ReadRegion(p, region, Settle{}, true);
}

FusionDetector::Judgement FusionDetector::ReadRegion(Prepared& p, const ImageRegion& region, const Settle& settle,
                                                     bool until_chosen) const {
  Judgement j;
  if (region.empty()) return j;
  // Colour: the fraction of the box's expected area that matches (seed 001), counting the whole blob of
  // a candidate that stands in the region.
  const double colour = RegionColour(p, region);
  j.scores.colour = colour;
  j.region_colour = colour;
  std::vector<Candidate*> standing;
  for (Candidate& c : p.candidates) {
    if (region.Catches(c.floor_point)) standing.push_back(&c);
  }
  // A network not trained yet (training scores its samples before it counts them) reads everything.
  const bool untrained = model_->cpt.empty();
  const bool may_stop = !untrained && (until_chosen || !settle.never());
  std::vector<Candidate*> live = standing;
  const SensorSequence& order = may_stop ? model_->sensor_order.sensors : kFileOrder;
  for (int k = 0; k < kNumSensors && !live.empty(); ++k) {
    for (Candidate* c : live) Read(p, *c, order[k]);
    if (!may_stop || k + 1 == kNumSensors) continue;
    // How much each candidate could say for the box once the rest is read; the region's evidence is
    // its likeliest candidate's, so its bounds are the greatest of each.
    std::vector<std::pair<Evidence, Evidence>> bounds;
    double most_low = 0;
    for (Candidate* c : live) {
      std::array<bool, kNumSensors> pending;
      for (int s = 0; s < kNumSensors; ++s) pending[s] = !c->read[s];
      bounds.push_back(model_->cpt.EvidenceBounds(Discretize(CandidateScores(p, colour, *c)), pending));
      most_low = std::max(most_low, Ratio(bounds.back().first));
    }
    std::vector<Candidate*> kept;
    std::pair<Evidence, Evidence> region_bounds{Evidence{0, 1}, Evidence{0, 1}};
    for (size_t i = 0; i < live.size(); ++i) {
      if (Ratio(bounds[i].second) < most_low) continue;  // another candidate is likelier whatever this one reads
      kept.push_back(live[i]);
      if (Ratio(bounds[i].first) >= Ratio(region_bounds.first)) region_bounds.first = bounds[i].first;
      if (Ratio(bounds[i].second) >= Ratio(region_bounds.second)) region_bounds.second = bounds[i].second;
    }
    live = kept;
    const Settled settled = SettledBy(region_bounds, settle);
    // Settled high, the look needs its candidate: only where one is left.
    if (settled == Settled::kBelow || (settled == Settled::kAtOrAbove && live.size() == 1)) {
      j.settled = settled;
      break;
    }
    if (until_chosen && live.size() == 1) break;
  }
  // The candidate whose scores say most for the box (the highest likelihood ratio), so that a look-alike
  // beside a partly hidden box does not speak for the region; among equals, and untrained, the best
  // outline and print.
  double best_ratio = 0;
  for (Candidate* c : live) {
    const SensorScores s = CandidateScores(p, colour, *c);
    const double ratio = untrained ? 1 : Ratio(Likelihoods(s));
    const bool better = !j.candidate || ratio > best_ratio ||
                        (ratio == best_ratio && s.shape + s.texture > j.scores.shape + j.scores.texture);
    if (better) j.candidate = static_cast<size_t>(c - p.candidates.data()), j.scores = s, best_ratio = ratio;
  }
  if (!untrained) j.evidence = Likelihoods(j.scores);  // untrained, the evidence says nothing
  for (const Candidate* c : standing) {
    for (int s = 0; s < kNumSensors; ++s) j.seconds[s] += c->read[s] ? c->seconds[s] : 0;
  }
  return j;
}

Evidence FusionDetector::Complete(std::vector<View>& views, const Settle& settle, Settled* settled) const {
  if (settled) *settled = Settled::kOpen;
  const bool untrained = model_->cpt.empty();
  const bool may_settle = !untrained && !settle.never();
  const SensorSequence& order = may_settle ? model_->sensor_order.sensors : kFileOrder;
  const auto candidate = [](View& v) -> Candidate& { return v.prepared.candidates[*v.judged.candidate]; };
  const auto scores = [&](const View& v) {
    return CandidateScores(v.prepared, v.judged.region_colour, v.prepared.candidates[*v.judged.candidate]);
  };
  for (int k = 0; k <= kNumSensors; ++k) {
    if (may_settle) {
      // How far the product could still move: each view's bounds given its pending sensors.
      std::pair<Evidence, Evidence> product;
      bool pending = false;
      for (const View& v : views) {
        if (!v.judged.candidate) {
          product.first *= v.judged.evidence;
          product.second *= v.judged.evidence;
          continue;
        }
        std::array<bool, kNumSensors> unread;
        for (int s = 0; s < kNumSensors; ++s) pending |= unread[s] = !v.prepared.candidates[*v.judged.candidate].read[s];
        const auto bounds = model_->cpt.EvidenceBounds(Discretize(scores(v)), unread);
        product.first *= bounds.first;
        product.second *= bounds.second;
      }
      const Settled by = SettledBy(product, settle);
      if (by != Settled::kOpen) {
        if (settled && pending) *settled = by;
        break;
      }
    }
    if (k == kNumSensors) break;
    for (View& v : views) {
      if (v.judged.candidate) Read(v.prepared, candidate(v), order[k]);
    }
  }
  Evidence e;
  for (const View& v : views) {
    // Untrained, a candidate's evidence says nothing (as Judge's).
    if (!v.judged.candidate) e *= v.judged.evidence;
    else if (!untrained) e *= Likelihoods(scores(v));
  }
  return e;
}

SensorScores FusionDetector::Score(Prepared& p, const ImageRegion& region) const { return Judge(p, region).scores; }

Observation FusionDetector::Discretize(const SensorScores& s) const {
  Observation o;
  o.levels[0] = fusion::Discretize(s.colour, model_->options.colour);
  o.levels[1] = fusion::Discretize(s.shape, model_->options.shape);
  o.levels[2] = fusion::Discretize(s.texture, model_->options.texture);
  o.read[1] = s.shape_read;
  o.read[2] = s.texture_read;
  o.partial = s.visible < model_->options.partial_below;
  return o;
}

Evidence FusionDetector::Likelihoods(const SensorScores& s) const { return model_->cpt.Likelihoods(Discretize(s)); }

double FusionDetector::Posterior(const SensorScores& s, double prior) const {
  return model_->cpt.Posterior(Discretize(s), prior);
}

std::optional<BoxEstimate> FusionDetector::Localize(Prepared& p, const ImageRegion& region) const {
  const Judgement j = Judge(p, region);
  if (!j.candidate) return std::nullopt;
  return Locate(p, p.candidates[*j.candidate]);
}

std::optional<BoxEstimate> FusionDetector::Locate(const Prepared& p, const Candidate& c) const { return sensors_->Locate(p, c); }

BoxEstimate FusionDetector::Refit(const BoxEstimate& estimate, const std::vector<BoxObservation>& more) const {
  return sensors_->Refit(estimate, more);
}

}  // namespace seeksim::detector::fusion

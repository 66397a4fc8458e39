// `seeksim train-cpt`: the green-box detector and its CPTs, trained on rendered views
// (training/green_box_training.h) or counted over a stored dataset (training/dataset_training.h).

#include <cstdio>
#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/datasets/bop_reader.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/training/dataset_training.h"
#include "scenarios/training/green_box_training.h"
#include "scenarios/training/training_tables.h"
#include "sim/frame_io.h"

namespace seeksim::scenarios::cli {
namespace {

struct TrainArgs {
  GreenBoxTrainingOptions train;
  std::string detector = "seeksim";
  std::string out = "out/green_box_model", json, dataset, base = "out/green_box_model";
};

// Where the model's counts came from: the seed and source, and for a dataset its scenario and revision.
nlohmann::json Provenance(const TrainArgs& a) {
  nlohmann::json provenance = {{"git_revision", kGitRevision}, {"version", kVersion}};
  if (a.dataset.empty()) {
    provenance["detector"] = detector::fusion::ProfileName(a.train.profile);
    provenance["seed"] = a.train.seed;
    provenance["source"] = "rendered (seed 001 section 6 views)";
    return provenance;
  }
  const BopReader dataset(a.dataset);
  provenance["seed"] = dataset.request().at("seed");
  provenance["source"] = "dataset";
  provenance["dataset"] = a.dataset;
  provenance["dataset_scenario"] = dataset.request().at("scenario");
  provenance["dataset_git_revision"] = dataset.request().at("git_revision");
  provenance["base_model"] = a.base;
  return provenance;
}

int Train(const TrainArgs& a) {
  const GreenBoxTrainingResult r =
      a.dataset.empty() ? TrainGreenBox(a.train, std::cout) : TrainCptFromDataset(a.dataset, a.base, std::cout);
  r.model.Save(a.out);
  const nlohmann::json provenance = Provenance(a);
  sim::WriteTextAtomically(provenance.dump(2) + "\n", a.out + "/provenance.json");
  sim::WriteTextAtomically(SamplesCsv(r.samples), a.out + "/samples.csv");
  std::cout << "\ntrained on " << r.images << " images (" << r.samples.size() << " region samples";
  if (r.present_seen > 0) {
    std::cout << ", balanced from " << r.present_seen << " present and " << r.absent_seen << " absent, " << r.lookalike_seen
              << " of them with a look-alike";
  }
  std::cout << "), seed " << provenance["seed"] << "\n\n";
  nlohmann::json json = r.model.cpt.ToJson();
  json.update(CptBesidePaperJson(r.model.cpt));
  json.update(provenance);
  json["images"] = r.images;
  json["samples"] = r.samples.size();
  json["present_seen"] = r.present_seen;
  json["absent_seen"] = r.absent_seen;
  json["lookalike_seen"] = r.lookalike_seen;
  const detector::fusion::FusionOptions& f = r.model.options;
  std::string cutoffs = "cut-offs (unlikely / likely / found)\n";
  for (const auto& [name, t] : {std::pair<const char*, const detector::fusion::LevelThresholds*>{"colour", &f.colour},
                                {"shape", &f.shape}, {"texture", &f.texture}}) {
    json["cutoffs"][name] = {{"unlikely", t->unlikely}, {"likely", t->likely}, {"found", t->found}};
    char line[128];
    std::snprintf(line, sizeof line, "  %-8s %.3f / %.3f / %.3f\n", name, t->unlikely, t->likely, t->found);
    cutoffs += line;
  }
  PrintAndWrite(FormatCptTables(r.model.cpt) + FormatScoreQuantiles(r.samples) + cutoffs + "model: " + a.out +
                    "/model.json\n",
                json, a.json, std::cout);
  return 0;
}

}  // namespace

Verb AddTrainCptVerb(CLI::App& parent) {
  auto a = std::make_shared<TrainArgs>();
  GreenBoxTrainingOptions& t = a->train;
  CLI::App* c = parent.add_subcommand("train-cpt", "train the green-box detector and its CPTs in simulation");
  c->add_option("--detector", a->detector, "whose sensors: seeksim, or paper (seed 001's section 4 as written, trained as its "
                                           "section 6: no look-alikes or occluder, plain counts, no partial view)")
      ->check(CLI::IsMember({"seeksim", "paper"}));
  c->add_option("--seed", t.seed, "seed of the box placements");
  c->add_option("--samples-per-class", t.samples_per_class, "region samples of each class (present, absent) the CPTs count")
      ->check(WholeIn(10, 1000000));
  c->add_option("--laplace", t.laplace, "CPT smoothing added to every count (0: the paper's plain counts)")
      ->check(NumberIn(0.0, 1000.0));
  c->add_option("--lookalike-rate", t.lookalike_rate, "fraction of training images with look-alikes in view")
      ->check(NumberIn(0.0, 1.0));
  c->add_option("--lookalike-share", t.lookalike_share, "fraction of the absent samples that hold a look-alike")
      ->check(NumberIn(0.0, 0.99));
  c->add_option("--occluder-rate", t.occluder_rate, "fraction of training images with the bench in view (over part of the box)")
      ->check(NumberIn(0.0, 1.0));
  c->add_option("--min-visible", t.min_visible_fraction,
                 "a unit holding the box is a present sample only where this fraction of the box shows")
      ->check(NumberIn(0.0, 1.0));
  c->add_option("--partial-below", t.fusion.partial_below,
                 "a view is partial (its own CPTs) where the blob fills less than this of its fitted silhouette")
      ->check(NumberIn(0.0, 1.0));
  c->add_option("--floors", t.floors, "floors the workspace may have (beige, wood, carpet, lino, pattern): the background is learned on "
                                     "each, each image lays one (default: the scene's)");
  c->add_option("--width", t.width)->check(WholeIn(1, 100000));
  c->add_option("--height", t.height)->check(WholeIn(1, 100000));
  c->add_option("--out", a->out, "model directory (model.json, template_*.png)");
  AddJsonOption(*c, a->json, "write the CPT counts as JSON");
  c->add_option("--dataset", a->dataset, "count the CPTs over a green_box dataset (seeksim generate) instead");
  c->add_option("--base-model", a->base, "with --dataset: the model whose colour, background and templates are kept");
  return {c, [a, c] {
            // The profile's defaults for what was not given (GreenBoxTrainingOptions::ForProfile).
            GreenBoxTrainingOptions& t = a->train;
            const GreenBoxTrainingOptions d = GreenBoxTrainingOptions::ForProfile(
                detector::fusion::ProfileFromName(a->detector, "--detector"));
            t.profile = d.profile;
            if (!c->count("--laplace")) t.laplace = d.laplace;
            if (!c->count("--lookalike-rate")) t.lookalike_rate = d.lookalike_rate;
            if (!c->count("--lookalike-share")) t.lookalike_share = d.lookalike_share;
            if (!c->count("--occluder-rate")) t.occluder_rate = d.occluder_rate;
            if (!c->count("--partial-below")) t.fusion.partial_below = d.fusion.partial_below;
            return Train(*a);
          }};
}

}  // namespace seeksim::scenarios::cli

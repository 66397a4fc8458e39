// The one place that lists seeksim's verbs: add a verb by writing NAME_verb.cc and naming it here.

#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddRenderVerb(CLI::App& parent);
Verb AddDetectVerb(CLI::App& parent);
Verb AddSegmentVerb(CLI::App& parent);
Verb AddFitNoiseVerb(CLI::App& parent);
Verb AddTable3Verb(CLI::App& parent);
Verb AddInteractVerb(CLI::App& parent);
Verb AddDemoVerb(CLI::App& parent);
Verb AddScenesVerb(CLI::App& parent);
Verb AddRunVerb(CLI::App& parent);
Verb AddRobustnessVerb(CLI::App& parent);
Verb AddCompareVerb(CLI::App& parent);
Verb AddCalibrationVerb(CLI::App& parent);
Verb AddGenerateVerb(CLI::App& parent);
Verb AddMergeVerb(CLI::App& parent);
Verb AddCheckBopVerb(CLI::App& parent);
Verb AddTuneVerb(CLI::App& parent);
Verb AddLearnOrderVerb(CLI::App& parent);
Verb AddReportVerb(CLI::App& parent);
Verb AddTrainCptVerb(CLI::App& parent);
Verb AddRocVerb(CLI::App& parent);
Verb AddBenchRenderVerb(CLI::App& parent);
Verb AddBenchDetectVerb(CLI::App& parent);
Verb AddBenchSegmentVerb(CLI::App& parent);
Verb AddBenchGenerateVerb(CLI::App& parent);
Verb AddBenchSweepPointVerb(CLI::App& parent);
Verb AddBenchSearchVerb(CLI::App& parent);
Verb AddBenchInteractVerb(CLI::App& parent);

const std::vector<VerbEntry>& Verbs() {
  static const std::vector<VerbEntry> verbs = {
      {"", AddRenderVerb},       {"", AddDetectVerb},       {"", AddSegmentVerb},      {"", AddFitNoiseVerb},       {"", AddTable3Verb},      {"", AddInteractVerb},
      {"", AddDemoVerb},         {"", AddScenesVerb},       {"", AddRunVerb},         {"", AddRobustnessVerb}, {"", AddCompareVerb}, {"", AddCalibrationVerb},
      {"", AddGenerateVerb},     {"", AddMergeVerb},        {"", AddCheckBopVerb}, {"", AddTuneVerb},        {"", AddLearnOrderVerb},
      {"", AddReportVerb},       {"", AddTrainCptVerb},     {"", AddRocVerb},          {"bench", AddBenchRenderVerb},
      {"bench", AddBenchDetectVerb}, {"bench", AddBenchSegmentVerb}, {"bench", AddBenchGenerateVerb}, {"bench", AddBenchSweepPointVerb},
      {"bench", AddBenchSearchVerb}, {"bench", AddBenchInteractVerb},
  };
  return verbs;
}

}  // namespace seeksim::scenarios::cli

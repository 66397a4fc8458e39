#pragma once
// One function per loader of user input, given arbitrary bytes. Each either
// loads them or rejects them with seeksim::Error (which it swallows): any other
// exception, a crash, a leak or undefined behaviour is a finding. The libFuzzer
// targets (tests/fuzz/fuzz_main.cc, ./run.sh fuzz) and the regression test of
// the inputs they found (tests/fuzz/fuzz_regression_test.cc) call the same ones.

#include <string>
#include <vector>

namespace seeksim::fuzz {

struct Target {
  const char* name;                     // also the corpus and regression folder
  void (*run)(const std::string& bytes);
};

void ScenarioYaml(const std::string& bytes);    // interaction scenario files
void TemplateYaml(const std::string& bytes);    // template graph files
void OrderJson(const std::string& bytes);       // learned check orders (pointing_hand)
void CptJson(const std::string& bytes);         // the green-box detector's CPTs
void TrajectoryYaml(const std::string& bytes);  // a scenario's hand.keyframes, posed in baxter_pointing
void Mjcf(const std::string& bytes);            // MJCF through sim::World, stepped
void ModelJson(const std::string& bytes);       // the green-box detector model (model.json)
void DatasetJson(const std::string& bytes);     // a dataset's JSON files, read by BopReader with a frame
void TuneCsv(const std::string& bytes);         // tune.csv as the report reads it
void FrameIntrinsics(const std::string& bytes); // a captured frame's intrinsics file (XML, JSON, YAML)
void NoisePreset(const std::string& bytes);     // a sensor preset file (fit-noise --out), applied to a small frame
void FramePcd(const std::string& bytes);        // a captured frame's organized PCD (--frame X.pcd)
void FramePng(const std::string& bytes);        // a TUM-style colour + depth PNG pair and its associations.txt
void PlyModel(const std::string& bytes);        // a dataset's PLY model (check-bop, merge)

const std::vector<Target>& Targets();

}  // namespace seeksim::fuzz

#include "scenarios/datasets/dataset_generation.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <sstream>

#include "scenarios/datasets/bop_dataset.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/experiments/derived_seed.h"
#include "scenarios/datasets/frame_source.h"
#include "scenarios/datasets/progress_bar.h"
#include "scenarios/experiments/scenario_fields.h"
#include "scenarios/experiments/scenario_file.h"
#include "scenarios/datasets/worker_processes.h"
#include "sim/check.h"
#include "sim/files.h"
#include "sim/frame_io.h"
#include "sim/write_queue.h"
#include "sim/yaml_fields.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

ojson Request(const GenerateOptions& o, const ScenarioFile& f, std::uint64_t seed, int width, int height) {
  ojson r;
  r["schema_version"] = 1;
  r["generator"] = "seeksim generate";
  r["git_revision"] = kGitRevision;
  r["scenario"] = f.name;
  r["scenario_kind"] = f.kind;
  // A dataset of a scenario with a target says whose detector it trains, so that learn-order can
  // refuse another target's.
  if (f.root["target"] && f.root["target"].IsScalar()) r["target"] = f.root["target"].Scalar();
  r["scenario_fnv1a"] = FileHash(f.file);
  r["seed"] = seed;
  r["frames"] = o.frames;
  r["width"] = width;
  r["height"] = height;
  r["depth_scale"] = 1.0;
  r["pcd"] = o.pcd;
  r["split"] = o.split;
  if (o.shard_count > 1) r["shard"] = std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count);
  return r;
}

int CountRecords(const std::string& dir) {
  if (fs::is_regular_file(fs::path(dir) / "dataset.json")) return -1;  // complete
  std::error_code ec;
  int n = 0;
  for (fs::directory_iterator it(fs::path(BopWriter::ProgressDir(dir)) / "frames", ec), end; !ec && it != end; it.increment(ec)) ++n;
  return n;
}

GenerateReport GenerateWithWorkers(const GenerateOptions& o, const ScenarioFile& f, std::uint64_t seed, int width,
                                   int height, std::ostream& progress) {
  GenerateReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const ojson request = Request(o, f, seed, width, height);
  if (fs::is_regular_file(fs::path(o.out) / "dataset.json")) {
    BopWriter check(o.out, request, o.pcd);  // throws when it is another dataset
    report.already_complete = true;
    report.frames = o.frames;
    return report;
  }
  std::vector<std::vector<std::string>> args;
  std::vector<std::string> dirs;
  std::vector<int> shard_frames;
  for (int w = 0; w < o.workers; ++w) {
    dirs.push_back((fs::path(BopWriter::ProgressDir(o.out)) / "workers" / std::to_string(w)).string());
    std::vector<std::string> a = {"generate", "--scenario", f.file, "--frames", std::to_string(o.frames),
                                  "--seed", std::to_string(seed), "--width", std::to_string(width),
                                  "--height", std::to_string(height), "--out", dirs.back(),
                                  "--shard", std::to_string(w) + "/" + std::to_string(o.workers), "--split", o.split, "--quiet"};
    if (o.pcd) a.push_back("--pcd");
    args.push_back(a);
    shard_frames.push_back((o.frames - w + o.workers - 1) / o.workers);
  }
  // Frames the workers' directories hold (a complete one holds its whole shard).
  auto done = [&] {
    int n = 0;
    for (int w = 0; w < o.workers; ++w) {
      const int records = CountRecords(dirs[w]);
      n += records < 0 ? shard_frames[w] : records;
    }
    return n;
  };
  const int before = done();
  std::ostringstream quiet;
  ProgressBar bar(o.quiet ? quiet : progress, "frames", o.frames, before, o.terminal);
  auto poll = [&] { bar.Update(done()); };
  RunWorkers(args, poll);
  poll();
  bar.Finish();
  MergeBopDatasets(dirs, o.out);
  fs::remove_all(BopWriter::ProgressDir(o.out));
  report.frames = o.frames;
  report.rendered = o.frames - before;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.fps = report.wall_s > 0 ? report.rendered / report.wall_s : 0;
  return report;
}

}  // namespace

GenerateReport GenerateDataset(const GenerateOptions& o, std::ostream& progress) {
  SEEKSIM_THROW_UNLESS(o.frames >= 1 && o.frames <= 10000000, "--frames = " << o.frames << " must be >= 1");
  SEEKSIM_THROW_UNLESS(!o.out.empty(), "generate: --out is required");
  SEEKSIM_THROW_UNLESS(o.workers >= 1 && o.workers <= 64, "--workers = " << o.workers << " must be in [1, 64]");
  SEEKSIM_THROW_UNLESS(o.workers == 1 || o.shard_count == 1, "give --workers or --shard, not both");
  SplitOf({{"split", o.split}}, "--split");
  const ScenarioFile f = OpenScenario(o.scenario);
  const std::uint64_t seed =
      o.seed != 0 ? o.seed : static_cast<std::uint64_t>(yaml::IntegerOr(f.root, "seed", 1, static_cast<int>(kSeedBounds.lo), static_cast<int>(kSeedBounds.hi), f.file));
  std::unique_ptr<FrameSource> source = MakeFrameSource(f, o.width, o.height);
  // One run at a time writes into a directory: a second one is told, not left to collide on renames.
  std::error_code ec;
  SEEKSIM_THROW_UNLESS(!fs::exists(o.out) || fs::is_directory(o.out), "--out '" << o.out << "' is not a directory");
  fs::create_directories(o.out, ec);
  SEEKSIM_THROW_UNLESS(fs::is_directory(o.out), "cannot create --out '" << o.out << "': " << ec.message());
  const sim::FileLock lock(o.out, sim::FileLock::Mode::kFailIfHeld, "--out '" + o.out + "'");
  if (o.workers > 1) return GenerateWithWorkers(o, f, seed, source->width(), source->height(), progress);

  GenerateReport report;
  const auto t0 = std::chrono::steady_clock::now();
  BopWriter writer(o.out, Request(o, f, seed, source->width(), source->height()), o.pcd);
  std::vector<int> mine;
  for (int i = o.shard_index; i < o.frames; i += o.shard_count) mine.push_back(i);
  report.frames = static_cast<int>(mine.size());
  if (writer.complete()) {
    report.already_complete = true;
    return report;
  }
  int done = 0;
  for (int i : mine) done += writer.done().count(i);
  std::ostringstream quiet;
  ProgressBar bar(o.quiet ? quiet : progress, "frames", report.frames, done, o.terminal);
  bar.Update(done);
  std::vector<int> todo;
  for (int i : mine) {
    if (!writer.done().count(i)) todo.push_back(i);
  }
  // Frame i + 1 renders while frame i is encoded and written; the files are the same as a serial
  // run's, since each frame's draws come from its own seed.
  sim::WriteQueue queue;
  for (int i : todo) {
    const std::uint64_t frame_seed = DerivedSeed(seed, i);
    auto frame = std::make_shared<SourceFrame>(source->Render(i, frame_seed));
    queue.Push([&writer, i, frame_seed, frame] { writer.WriteFrame(i, frame_seed, *frame); });
    ++report.rendered;
    bar.Update(++done);
  }
  queue.Wait();
  bar.Finish();
  writer.Finish(mine, source->models());
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.fps = report.wall_s > 0 ? report.rendered / report.wall_s : 0;
  return report;
}

}  // namespace seeksim::scenarios

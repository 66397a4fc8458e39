#include "scenarios/training/model_cache.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "scenarios/experiments/scene_catalog.h"
#include "sim/check.h"
#include "sim/files.h"

namespace seeksim::scenarios {
namespace fs = std::filesystem;

namespace {

// FNV-1a, 64 bits: a stable hash of bytes (std::hash is not stable across builds).
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void Add(const std::string& bytes) {
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    Add8(bytes.size());
  }
  void Add8(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * 1099511628211ull;
  }
};

// The file that holds this code: the executable, or the shared object it was loaded from (the Python
// module, in python3, whose /proc/self/exe is the interpreter).
std::string BuildBinary() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&DefaultCacheRoot), &info) != 0 && info.dli_fname != nullptr &&
      fs::path(info.dli_fname).is_absolute() && fs::is_regular_file(info.dli_fname)) {
    return info.dli_fname;
  }
  return "/proc/self/exe";
}

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string OptionsText(const GreenBoxTrainingOptions& o) {
  nlohmann::json j = {{"detector", detector::fusion::ProfileName(o.profile)},
                      {"seed", o.seed},
                      {"samples_per_class", o.samples_per_class},
                      {"luminosities", o.luminosities},
                      {"width", o.width},
                      {"height", o.height},
                      {"laplace", o.laplace},
                      {"lookalike_rate", o.lookalike_rate},
                      {"lookalike_share", o.lookalike_share},
                      {"occluder_rate", o.occluder_rate},
                      {"min_visible_fraction", o.min_visible_fraction},
                      {"present_rate", o.present_rate},
                      {"noise", o.noise.ToYaml()},  // every field of the camera's model
                      {"floors", o.floors},
                      {"floor_z", o.fusion.floor_z},
                      {"min_blob_fraction", o.fusion.min_blob_fraction},
                      {"floor_sigma_m", o.fusion.floor_sigma_m},
                      {"partial_below", o.fusion.partial_below}};
  return j.dump();
}

}  // namespace

std::string DefaultCacheRoot() {
  if (const char* c = std::getenv("SEEKSIM_CACHE"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return (fs::path(x) / "seeksim").string();
  if (const char* h = std::getenv("HOME"); h && *h) return (fs::path(h) / ".cache" / "seeksim").string();
  return (fs::temp_directory_path() / "seeksim-cache").string();
}

std::string GreenBoxModelKey(const GreenBoxTrainingOptions& o) {
  Fnv fnv;
  fnv.Add(OptionsText(o));
  fnv.Add(Bytes(BuildBinary()));
  // The scene and every model file it may include, in a fixed order.
  const fs::path models = fs::path(ResolveScene("st12_green_box").path).parent_path().parent_path();
  std::vector<fs::path> files;
  for (const char* dir : {"scenes", "st12", "objects", "textures"}) {
    if (!fs::is_directory(models / dir)) continue;
    for (const auto& e : fs::directory_iterator(models / dir)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    fnv.Add(f.filename().string());
    fnv.Add(Bytes(f));
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv.h));
  return hex;
}

std::string CachedGreenBoxModel(const GreenBoxTrainingOptions& o, const std::string& root, std::ostream& progress) {
  const std::string key = GreenBoxModelKey(o);
  const fs::path entry = fs::path(root) / ("green_box_model-" + key);
  if (fs::exists(entry / "model.json")) return entry.string();
  std::error_code ec;
  fs::create_directories(root, ec);
  SEEKSIM_THROW_UNLESS(fs::is_directory(root), "cannot create the model cache '" << root << "' (set SEEKSIM_CACHE)");
  const sim::FileLock lock((fs::path(root) / ("green_box_model-" + key + ".lock")).string(), sim::FileLock::Mode::kWait, "the model cache");
  if (fs::exists(entry / "model.json")) return entry.string();  // another process trained it while we waited
  progress << "no trained green-box detector for this build in " << root << ": training one now (seeksim train-cpt, "
           << o.samples_per_class << " samples a class; once per build)\n";
  const fs::path tmp = fs::path(root) / ("green_box_model-" + key + ".tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp, ec);
  TrainGreenBox(o, progress).model.Save(tmp.string());
  fs::rename(tmp, entry);
  progress << "trained detector cached in " << entry.string() << "\n";
  return entry.string();
}

}  // namespace seeksim::scenarios

// `seeksim fit-noise --frame PATH...`: a depth sensor's noise fitted on captured frames (trials/noise_fit.h);
// with --colour, the colour camera's noise level function, blur and compression (trials/colour_fit.h).

#include <cstdio>
#include <iostream>
#include <sstream>

#include "scenarios/cli/frame_command.h"
#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/trials/colour_fit.h"
#include "scenarios/trials/noise_fit.h"
#include "sim/check.h"
#include "sim/files.h"
#include "sim/sensor_noise.h"

namespace seeksim::scenarios::cli {

namespace {

struct FitNoiseRequest {
  std::vector<std::string> frames, holdout;
  std::string K, intrinsics, out;
  double depth_scale = 0;
  bool colour = false;

  std::vector<sim::SensorFrame> Read(const std::vector<std::string>& paths) const {
    std::vector<sim::SensorFrame> read;
    for (const std::string& path : paths) {
      FrameFileOptions f;
      f.path = path;
      f.intrinsics = intrinsics;
      f.depth_scale = depth_scale;
      if (!K.empty()) f.K = ParseIntrinsicsList(K);
      read.push_back(ReadFrameFile(f).frame);
    }
    return read;
  }
};

const char* const kChannels[] = {"red", "green", "blue"};

std::string ColourTable(const ColourFit& fit) {
  std::ostringstream os;
  char line[240];
  const sim::ColourCameraOptions& m = fit.fitted;
  std::snprintf(line, sizeof line, "noise sigma^2 = read^2 + shot I: red %.2f^2 + %.4f I, green %.2f^2 + %.4f I, blue %.2f^2 + %.4f I (8-bit units)\n",
                m.read_noise_r, m.shot_noise_r, m.read_noise_g, m.shot_noise_g, m.read_noise_b, m.shot_noise_b);
  os << line;
  std::snprintf(line, sizeof line, "blur: PSF sigma %.2f px (edge spread %.2f px measured over %d edges, %.2f px modelled); blockiness %.3f: %s\n",
                m.blur_sigma_px, fit.measured.edge_spread_px, fit.measured.edges, fit.model_edge_spread_px, fit.measured.blockiness,
                m.jpeg_quality > 0 ? ("JPEG quality " + std::to_string(m.jpeg_quality)).c_str() : "not compressed");
  os << line;
  auto bins = [&](const char* title, const std::vector<NlfBin>& nlf) {
    os << title << "\n";
    std::snprintf(line, sizeof line, "%7s %10s %8s %12s %12s %9s\n", "channel", "intensity", "blocks", "sigma (meas)", "sigma (model)", "error");
    os << line;
    for (const NlfBin& b : nlf) {
      std::snprintf(line, sizeof line, "%7s %10.1f %8d %12.2f %12.2f %8.1f%%\n", kChannels[b.channel], b.intensity, b.blocks, b.sigma, b.model,
                    100 * (b.model - b.sigma) / b.sigma);
      os << line;
    }
  };
  bins("noise level function on the fitted frames:", fit.measured.nlf);
  std::snprintf(line, sizeof line, "largest NLF error on the fitted frames %.1f%%\n", 100 * fit.nlf_error_max);
  os << line;
  if (fit.holdout) {
    bins("noise level function on the held-out frames:", fit.holdout->nlf);
    std::snprintf(line, sizeof line, "held out: largest NLF error %.1f%% (goal 20%%); edge spread %.2f px measured, %.2f modelled: error %.2f px (goal 0.5)\n",
                  100 * fit.holdout_nlf_error_max, fit.holdout->edge_spread_px, fit.model_edge_spread_px, fit.edge_spread_error_px);
    os << line;
  }
  return os.str();
}

nlohmann::json BinsJson(const std::vector<NlfBin>& nlf) {
  nlohmann::json bins = nlohmann::json::array();
  for (const NlfBin& b : nlf) {
    bins.push_back({{"channel", kChannels[b.channel]}, {"intensity", b.intensity}, {"blocks", b.blocks}, {"sigma", b.sigma}, {"model", b.model}});
  }
  return bins;
}

// The colour fit: its table, JSON and preset.
int FitColour(const FitNoiseRequest& request, const std::string& json) {
  ColourFitOptions options;
  options.base = sim::SensorNoiseOptions::StMc33().colour;
  const ColourFit fit = FitColourCamera(request.Read(request.frames), request.Read(request.holdout), options);
  const sim::ColourCameraOptions& m = fit.fitted;
  nlohmann::json j = {{"schema_version", 1},
                      {"git_revision", kGitRevision},
                      {"frames", request.frames},
                      {"holdout", request.holdout},
                      {"read_noise", {m.read_noise_r, m.read_noise_g, m.read_noise_b}},
                      {"shot_noise", {m.shot_noise_r, m.shot_noise_g, m.shot_noise_b}},
                      {"blur_sigma_px", m.blur_sigma_px},
                      {"jpeg_quality", m.jpeg_quality},
                      {"blockiness", fit.measured.blockiness},
                      {"edges", fit.measured.edges},
                      {"edge_spread_px", fit.measured.edge_spread_px},
                      {"model_edge_spread_px", fit.model_edge_spread_px},
                      {"fit_nlf_error_max", fit.nlf_error_max},
                      {"bins", BinsJson(fit.measured.nlf)}};
  if (fit.holdout) {
    j["nlf_error_max"] = fit.holdout_nlf_error_max;
    j["edge_spread_error_px"] = fit.edge_spread_error_px;
    j["holdout_edge_spread_px"] = fit.holdout->edge_spread_px;
    j["holdout_bins"] = BinsJson(fit.holdout->nlf);
  }
  if (!request.out.empty()) {
    sim::SensorNoiseOptions preset = sim::SensorNoiseOptions::StMc33();
    preset.colour = m;
    std::string from;
    for (const std::string& f : request.frames) from += "\n  " + f;
    sim::WriteTextAtomically(preset.ToYaml("Colour camera preset fitted by `seeksim fit-noise --colour` (" + std::string(kGitRevision) + ") on:" + from +
                                           "\nread_noise_*, shot_noise_*, blur_sigma_px and jpeg_quality are fitted; the rest are the "
                                           "shipped st_mc33 preset's (assumed, see docs/measured.md)."),
                             request.out);
  }
  PrintAndWrite(ColourTable(fit), j, json, std::cout);
  if (!request.out.empty()) std::cout << "wrote " << request.out << "\n";
  return 0;
}

std::string Table(const NoiseFit& fit) {
  std::ostringstream os;
  char line[200];
  std::snprintf(line, sizeof line, "%d planes; sigma(z) = %.5f + %.5f z^2 m (shipped Xtion-like: 0 + 0.00150 z^2)\n", fit.planes,
                fit.sigma_const, fit.sigma_quadratic);
  os << line;
  std::snprintf(line, sizeof line,
                "lateral smoothing L = %.2f px (shipped Xtion-like: 0); the fitted model's residuals within %.1f%% of the measured at every lag "
                "and depth (at lags 1, 2, 3, 4 px: %.1f, %.1f, %.1f, %.1f%%)\n",
                fit.lateral_length_px, 100 * fit.residual_error, 100 * fit.residual_error_by_lag[0], 100 * fit.residual_error_by_lag[1],
                100 * fit.residual_error_by_lag[2], 100 * fit.residual_error_by_lag[3]);
  os << line;
  std::snprintf(line, sizeof line, "%7s %8s %11s %11s %8s %11s %10s %10s   %s\n", "z (m)", "points", "sigma (mm)", "fitted (mm)",
                "fit/meas", "xtion (mm)", "step (mm)", "xtion step", "residual sigma (mm) measured/model at lags 1 2 3 4 px");
  os << line;
  for (const NoiseBin& b : fit.bins) {
    std::snprintf(line, sizeof line, "%7.2f %8d %11.2f %11.2f %8.2f %11.2f %10.1f %10.1f  ", b.z, b.points, 1000 * b.sigma,
                  1000 * b.fitted, b.fitted / b.sigma, 1000 * b.model, 1000 * b.step, 1000 * b.model_step);
    os << line;
    for (size_t i = 0; i < b.lag_sigma.size(); ++i) {
      std::snprintf(line, sizeof line, " %5.2f/%-5.2f", 1000 * b.lag_sigma[i], 1000 * b.model_lag_sigma[i]);
      os << line;
    }
    os << "\n";
  }
  std::snprintf(line, sizeof line,
                "largest fit error %.1f%%; depth edges %d, %.1f%% with a missing pixel: edge_dropout %.3f (shipped 0.6); subpixel %.2f (shipped 8)\n",
                100 * fit.max_relative_error, fit.edges, 100 * fit.edge_gap_fraction, fit.fitted.edge_dropout, fit.fitted.subpixel);
  os << line;
  return os.str();
}

}  // namespace

Verb AddFitNoiseVerb(CLI::App& parent) {
  auto request = std::make_shared<FitNoiseRequest>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("fit-noise", "fit the depth sensor model (sigma(z) = c + q z^2, edge dropout), or with --colour "
                                                   "the colour camera's (noise level function, blur, JPEG), to captured frames");
  c->add_option("--frame", request->frames, "captured frames of one sensor (see `seeksim segment --frame`)")->required();
  c->add_flag("--colour", request->colour, "fit the colour camera model instead of the depth sensor's");
  c->add_option("--holdout", request->holdout, "with --colour: frames of the same camera not fitted on, to measure the fit's error on");
  c->add_option("--K", request->K, "intrinsics fx,fy,cx,cy of PNG frames");
  c->add_option("--intrinsics", request->intrinsics, "intrinsics file of PNG frames");
  c->add_option("--depth-scale", request->depth_scale, "depth units per metre")->check(Positive());
  c->add_option("--out", request->out, "write the fitted sensor preset (YAML) for a scenario's sensor_noise field");
  AddJsonOption(*c, *json, "write sigma_const, sigma_quadratic, lateral_length_px, bins, max_relative_error, edge_dropout as JSON "
                           "(--colour: read_noise, shot_noise, blur_sigma_px, jpeg_quality, bins, and with --holdout nlf_error_max, "
                           "edge_spread_error_px)");
  return {c, [request, json] {
            if (request->colour) return FitColour(*request, *json);
            SEEKSIM_THROW_UNLESS(request->holdout.empty(), "--holdout is for --colour: the depth fit reports its own residual error");
            const std::vector<sim::SensorFrame> frames = request->Read(request->frames);
            NoiseFitOptions options;
            options.segmentation = CapturedFrameSegmentation();
            const NoiseFit fit = FitSensorNoise(frames, options);
            nlohmann::json bins = nlohmann::json::array();
            for (const NoiseBin& b : fit.bins) {
              bins.push_back({{"z_m", b.z}, {"points", b.points}, {"sigma_m", b.sigma}, {"fitted_m", b.fitted}, {"xtion_m", b.model},
                              {"step_m", b.step}, {"xtion_step_m", b.model_step}, {"lag_sigma_m", b.lag_sigma}, {"model_lag_sigma_m", b.model_lag_sigma}});
            }
            const nlohmann::json j = {{"schema_version", 1},
                                      {"git_revision", kGitRevision},
                                      {"frames", request->frames},
                                      {"planes", fit.planes},
                                      {"sigma_const", fit.sigma_const},
                                      {"sigma_quadratic", fit.sigma_quadratic},
                                      {"max_relative_error", fit.max_relative_error},
                                      {"edge_gap_fraction", fit.edge_gap_fraction},
                                      {"edge_dropout", fit.fitted.edge_dropout},
                                      {"subpixel", fit.fitted.subpixel},
                                      {"lateral_length_px", fit.lateral_length_px},
                                      {"residual_error", fit.residual_error},
                                      {"residual_error_by_lag", fit.residual_error_by_lag},
                                      {"bins", bins}};
            if (!request->out.empty()) {
              std::string from;
              for (const std::string& f : request->frames) from += "\n  " + f;
              sim::WriteTextAtomically(fit.fitted.ToYaml("Sensor preset fitted by `seeksim fit-noise` (" + std::string(kGitRevision) +
                                                         ") on:" + from +
                                                         "\ndepth_sigma_*, edge_dropout and subpixel are fitted; the rest are the "
                                                         "shipped Xtion-like model's."),
                                       request->out);
            }
            PrintAndWrite(Table(fit), j, *json, std::cout);
            if (!request->out.empty()) std::cout << "wrote " << request->out << "\n";
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli

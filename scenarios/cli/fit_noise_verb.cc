// `seeksim fit-noise --frame PATH...`: a depth sensor's noise fitted on captured frames (trials/noise_fit.h).

#include <cstdio>
#include <iostream>
#include <sstream>

#include "scenarios/cli/frame_command.h"
#include "scenarios/cli/verb.h"
#include "scenarios/experiments/build_info.h"
#include "scenarios/trials/noise_fit.h"
#include "sim/files.h"

namespace seeksim::scenarios::cli {

namespace {

struct FitNoiseRequest {
  std::vector<std::string> frames;
  std::string K, intrinsics, out;
  double depth_scale = 0;
};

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
  CLI::App* c = parent.add_subcommand("fit-noise", "fit the depth sensor model (sigma(z) = c + q z^2, edge dropout) to captured frames");
  c->add_option("--frame", request->frames, "captured frames of one sensor (see `seeksim segment --frame`)")->required();
  c->add_option("--K", request->K, "intrinsics fx,fy,cx,cy of PNG frames");
  c->add_option("--intrinsics", request->intrinsics, "intrinsics file of PNG frames");
  c->add_option("--depth-scale", request->depth_scale, "depth units per metre")->check(CLI::PositiveNumber);
  c->add_option("--out", request->out, "write the fitted sensor preset (YAML) for a scenario's sensor_noise field");
  AddJsonOption(*c, *json, "write sigma_const, sigma_quadratic, lateral_length_px, bins, max_relative_error, edge_dropout as JSON");
  return {c, [request, json] {
            std::vector<sim::SensorFrame> frames;
            for (const std::string& path : request->frames) {
              FrameFileOptions f;
              f.path = path;
              f.intrinsics = request->intrinsics;
              f.depth_scale = request->depth_scale;
              if (!request->K.empty()) f.K = ParseIntrinsicsList(request->K);
              frames.push_back(ReadFrameFile(f).frame);
            }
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

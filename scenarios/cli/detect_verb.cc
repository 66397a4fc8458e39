// `seeksim detect`: seed 000's graph detection on one robot-camera frame (detect_command.h).

#include <iostream>

#include "sim/check.h"

#include "scenarios/cli/detect_command.h"
#include "scenarios/cli/frame_command.h"
#include "scenarios/cli/frame_options.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddDetectVerb(CLI::App& parent) {
  auto request = std::make_shared<DetectRequest>();
  auto frame = std::make_shared<FrameRequest>();
  auto K = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("detect", "seed 000 graph detection on one robot-camera frame of a scene, or on a captured --frame");
  AddFrameOptions(*c, *frame, *K, false);
  c->add_option("--scene", request->scene, "shipped scene name or MJCF file");
  c->add_option("--target", request->target, "template name or YAML file (default: the scene's target)");
  c->add_option("--template", request->target, "a template YAML file (the same as --target FILE)")->excludes("--target");
  c->add_option("--order", request->order_file, "check order JSON (seeksim table3 --orders-out)");
  c->add_option("--seed", request->seed, "seed of the sensor noise");
  AddNoiseOption(*c, request->noise, "sensor model (default: the scene's)");
  c->add_option("--width", request->width)->check(WholeIn(1, 100000));
  c->add_option("--height", request->height)->check(WholeIn(1, 100000));
  c->add_option("--out", request->out, "directory for rgb.png, overlay.png, detections.json");
  AddJsonOption(*c, *json, "write the detections as JSON");
  return {c, [c, request, frame, K, json] {
            if (!frame->file.path.empty()) {
              for (const char* simulated : {"--scene", "--seed", "--noise", "--width", "--height"}) {
                SEEKSIM_THROW_UNLESS(c->count(simulated) == 0, "detect: " << simulated << " is for a simulated scene, not a --frame");
              }
              FinishFrameOptions(*frame, *K);
              frame->target = request->target;
              frame->order_file = request->order_file;
              frame->out = request->out;
              const FrameReport r = RunDetectFrame(*frame);
              if (!frame->out.empty()) std::cout << "wrote " << frame->out << "/overlay.png, segments.png, detections.json\n";
              PrintAndWrite(r.table, r.json, *json, std::cout);
              return 0;
            }
            for (const char* captured : {"--depth", "--K", "--intrinsics", "--depth-scale", "--image", "--up", "--max-curvature"}) {
              SEEKSIM_THROW_UNLESS(c->count(captured) == 0, "detect: " << captured << " needs a captured --frame");
            }
            const DetectReport r = RunDetect(*request);
            std::cout << r.table;
            if (!request->out.empty()) std::cout << "wrote " << request->out << "/overlay.png, detections.json\n";
            PrintAndWrite("", r.json, *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli

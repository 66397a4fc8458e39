// `seeksim detect`: seed 000's graph detection on one robot-camera frame (detect_command.h).

#include <iostream>

#include "scenarios/cli/detect_command.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddDetectVerb(CLI::App& parent) {
  auto request = std::make_shared<DetectRequest>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("detect", "seed 000 graph detection on one robot-camera frame of a scene");
  c->add_option("--scene", request->scene, "shipped scene name or MJCF file");
  c->add_option("--target", request->target, "template name or YAML file (default: the scene's target)");
  c->add_option("--order", request->order_file, "check order JSON (seeksim table3 --orders-out)");
  c->add_option("--seed", request->seed, "seed of the sensor noise");
  c->add_option("--noise", request->noise, "sensor model (default: the scene's)")->check(CLI::IsMember({"none", "xtion"}));
  c->add_option("--width", request->width)->check(CLI::Range(1, 100000));
  c->add_option("--height", request->height)->check(CLI::Range(1, 100000));
  c->add_option("--out", request->out, "directory for rgb.png, overlay.png, detections.json");
  AddJsonOption(*c, *json, "write the detections as JSON");
  return {c, [request, json] {
            const DetectReport r = RunDetect(*request);
            std::cout << r.table;
            if (!request->out.empty()) std::cout << "wrote " << request->out << "/overlay.png, detections.json\n";
            PrintAndWrite("", r.json, *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli

// `seeksim segment --frame PATH`: the plane segmentation of a captured frame, scored against its labels (frame_command.h).

#include <iostream>

#include "scenarios/cli/frame_command.h"
#include "scenarios/cli/frame_options.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddSegmentVerb(CLI::App& parent) {
  auto request = std::make_shared<FrameRequest>();
  auto K = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  CLI::App* c = parent.add_subcommand("segment", "plane segmentation of a captured frame, scored against its labels");
  AddFrameOptions(*c, *request, *K, true);
  c->add_option("--out", request->out, "directory for segments.png");
  AddJsonOption(*c, *json, "write segments, coverage, table_iou, object_iou_median as JSON");
  return {c, [request, K, json] {
            FinishFrameOptions(*request, *K);
            const FrameReport r = RunSegmentFrame(*request);
            if (!request->out.empty()) std::cout << "wrote " << request->out << "/segments.png\n";
            PrintAndWrite(r.table, r.json, *json, std::cout);
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli

// `seeksim interact`: a scripted pointing session in closed loop (interaction/interaction_session.h).
// Exit status 3 when the session did not end as its scenario expects.

#include <iostream>

#include "scenarios/cli/verb.h"
#include "scenarios/experiments/interaction_scenario.h"
#include "scenarios/interaction/interaction_session.h"

namespace seeksim::scenarios::cli {

Verb AddInteractVerb(CLI::App& parent) {
  struct Args {
    std::string scenario = "pointing_heat_mug", json;
    InteractionRunOptions run;
    bool no_frames = false, no_video = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("interact", "a scripted pointing session (seed 000 VII) in closed loop");
  c->add_option("--scenario", a->scenario, "shipped scenario name or YAML file");
  c->add_option("--out", a->run.out, "directory for frames/, feedback.mp4 and session.json");
  c->add_option("--width", a->run.width, "override the scenario's image width")->check(WholeIn(16, 4096));
  c->add_option("--height", a->run.height, "override the scenario's image height")->check(WholeIn(16, 4096));
  c->add_flag("--no-frames", a->no_frames, "do not write the PNG sequence");
  c->add_flag("--no-video", a->no_video, "do not write the MP4");
  c->add_flag("--pipelined,!--serial", a->run.pipelined, "one frame after the other (the default senses frame k + 1 while frame k is detected; the same results)");
  AddJsonOption(*c, a->json, "write command, command_time_s, expected_time_s, states, fps, direction_error_deg_median, direction_error_deg_p95 and by_state as JSON");
  return {c, [a] {
            a->run.write_frames = !a->no_frames;
            a->run.write_video = !a->no_video;
            const InteractionResult r = RunInteraction(InteractionScenario::Load(a->scenario), a->run, std::cout);
            std::cout << "\n" << FormatInteraction(r);
            if (!a->run.out.empty()) std::cout << "wrote " << a->run.out << "/session.json, frames/, feedback.mp4\n";
            PrintAndWrite("", a->json.empty() ? nlohmann::json() : InteractionJson(r), a->json, std::cout);
            return r.passed ? 0 : 3;
          }};
}

}  // namespace seeksim::scenarios::cli

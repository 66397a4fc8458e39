// `seeksim render`: one camera of a scene to RGB-D files (render_command.h).

#include <iostream>

#include "scenarios/cli/render_command.h"
#include "scenarios/cli/verb.h"

namespace seeksim::scenarios::cli {

Verb AddRenderVerb(CLI::App& parent) {
  auto request = std::make_shared<RenderRequest>();
  CLI::App* c = parent.add_subcommand("render", "render one camera of a scene to RGB-D files");
  c->add_option("--scene", request->scene, "shipped scene name or MJCF file")->required();
  c->add_option("--camera", request->camera, "MJCF camera (default: the scene's robot camera)");
  c->add_option("--width", request->width, "image width")->check(WholeIn(1, 100000));
  c->add_option("--height", request->height, "image height")->check(WholeIn(1, 100000));
  c->add_option("--seed", request->seed, "seed of the sensor noise");
  AddNoiseOption(*c, request->noise, "sensor model (default: the scene's; bare files: none)");
  c->add_option("--out", request->out, "output directory")->required();
  c->add_flag("--preview", request->previews, "also write depth_preview.png and labels_preview.png");
  return {c, [request] {
            const RenderRequest& q = *request;
            const RenderReport r = RenderToDirectory(q);
            std::cout << "rendered " << r.scene_path << " camera " << r.camera << " (" << q.width << "x" << q.height
                      << ", noise " << r.noise << ", seed " << q.seed << ", " << r.gl << ")\n"
                      << "  " << r.files.rgb << "\n  " << r.files.depth << "\n  " << r.files.labels << "\n  "
                      << r.files.cloud << "\n  " << r.files.camera << "\n  " << r.ground_truth << "\n"
                      << "  valid depth pixels: " << r.valid_depth_pixels << "\n";
            if (q.previews) std::cout << "  previews: depth_preview.png, labels_preview.png\n";
            return 0;
          }};
}

}  // namespace seeksim::scenarios::cli

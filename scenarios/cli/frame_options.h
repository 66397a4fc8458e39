#pragma once
// The options that name a captured frame (frame_command.h), shared by `detect --frame` and `segment`.

#include <CLI/CLI.hpp>
#include <string>

#include "scenarios/cli/frame_command.h"

namespace seeksim::scenarios::cli {

// Adds --frame, --depth, --K, --intrinsics, --depth-scale, --image, --up and --max-curvature, writing
// into `request`; --K's text goes to `K_text` for FinishFrameOptions. `frame_required` makes --frame
// mandatory (segment); otherwise it selects the captured-frame mode (detect).
void AddFrameOptions(CLI::App& command, FrameRequest& request, std::string& K_text, bool frame_required);
// Parses --K into the request once the command line is parsed.
void FinishFrameOptions(FrameRequest& request, const std::string& K_text);

}  // namespace seeksim::scenarios::cli

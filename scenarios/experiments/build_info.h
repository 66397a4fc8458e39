#pragma once
// Facts about this build that go into every JSON output.

namespace seeksim::scenarios {
inline constexpr const char* kGitRevision = SEEKSIM_GIT_REVISION;
inline constexpr const char* kVersion = SEEKSIM_VERSION;
}  // namespace seeksim::scenarios

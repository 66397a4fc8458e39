#pragma once
// Facts about this build that go into every JSON output.

namespace seeksim::scenarios {
// The checkout's revision when this build ran (12 hex digits, "-dirty" with uncommitted changes to
// tracked files, "unknown" outside a git checkout): generated at every build by cmake/git_revision.cmake.
extern const char* const kGitRevision;
inline constexpr const char* kVersion = SEEKSIM_VERSION;
}  // namespace seeksim::scenarios

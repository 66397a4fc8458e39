#pragma once
// Local scale-out: run copies of this program (/proc/self/exe) as worker
// processes, each with its own arguments (its shard), one renderer each, and
// wait for them all. The same --shard I/N arguments are what a Slurm array
// task passes, so a local sweep and a cluster job run the same code.

#include <functional>
#include <string>
#include <vector>

namespace seeksim::scenarios {

// Starts one process per argument list (arguments after the program name) and waits for all of them;
// `poll` runs about every 0.2 s while they run (progress). Throws naming the first worker that failed,
// after all of them have ended. A worker's stdout goes to /dev/null; its stderr is kept.
void RunWorkers(const std::vector<std::vector<std::string>>& arguments, const std::function<void()>& poll = nullptr);

// Parses "I/N" (0 <= I < N); throws naming `flag`.
std::pair<int, int> ParseShard(const std::string& text, const std::string& flag = "--shard");

}  // namespace seeksim::scenarios

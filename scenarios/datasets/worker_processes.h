#pragma once
// Local scale-out: run copies of this program (/proc/self/exe, or SetWorkerProgram's) as worker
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

// The program RunWorkers starts: this one (/proc/self/exe) unless set. The Python module sets the
// seeksim CLI, whose verbs the workers' arguments name (in python3, /proc/self/exe is the interpreter).
void SetWorkerProgram(const std::string& path);

// A worker's life is tied to its parent's: RunWorkers names the parent in the worker's environment
// (SEEKSIM_WORKER_OF), and the worker, first thing in main, asks the kernel to kill it when that
// parent dies (PR_SET_PDEATHSIG), so `kill -9` of a sweep leaves no worker running. A no-op in a
// process that is not a worker.
void TieToParent();

// A scratch folder of this process in the temporary directory, PREFIX<pid>, created; first removes the
// PREFIX<pid> folders of processes that no longer run (what a killed sweep left behind).
std::string ScratchDirectory(const std::string& prefix);

// Parses "I/N" (0 <= I < N); throws naming `flag`.
std::pair<int, int> ParseShard(const std::string& text, const std::string& flag = "--shard");

}  // namespace seeksim::scenarios

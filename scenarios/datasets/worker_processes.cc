#include "scenarios/datasets/worker_processes.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "sim/check.h"

extern char** environ;

namespace seeksim::scenarios {
namespace {

constexpr const char* kWorkerOf = "SEEKSIM_WORKER_OF";

}  // namespace

void TieToParent() {
  const char* parent = std::getenv(kWorkerOf);
  if (!parent) return;
  const long pid = std::strtol(parent, nullptr, 10);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != pid) std::_Exit(1);  // the parent died before the tie was made
  ::unsetenv(kWorkerOf);                   // a worker's own workers name it, not its parent
}

std::string ScratchDirectory(const std::string& prefix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
  const fs::path dir = fs::temp_directory_path() / (prefix + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir.string();
}

namespace {
std::string& WorkerProgram() {
  static std::string program;
  return program;
}
}  // namespace

void SetWorkerProgram(const std::string& path) { WorkerProgram() = path; }

void RunWorkers(const std::vector<std::vector<std::string>>& arguments, const std::function<void()>& poll) {
  SEEKSIM_THROW_UNLESS(!arguments.empty(), "RunWorkers: no workers");
  char exe[4096];
  if (WorkerProgram().empty()) {
    const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    SEEKSIM_THROW_UNLESS(n > 0, "cannot find this program's path (/proc/self/exe): " << std::strerror(errno));
    exe[n] = '\0';
  } else {
    SEEKSIM_THROW_UNLESS(WorkerProgram().size() < sizeof exe, "worker program path too long: " << WorkerProgram());
    std::strcpy(exe, WorkerProgram().c_str());
  }
  // The workers' environment: this one's, naming this process as their parent (TieToParent).
  std::string worker_of = std::string(kWorkerOf) + "=" + std::to_string(::getpid());
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, kWorkerOf, std::strlen(kWorkerOf)) != 0) env.push_back(*e);
  }
  env.push_back(worker_of.data());
  env.push_back(nullptr);
  std::vector<pid_t> pids;
  std::string failure;
  for (size_t w = 0; w < arguments.size(); ++w) {
    std::vector<std::string> args = arguments[w];
    args.insert(args.begin(), exe);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, exe, &actions, nullptr, argv.data(), env.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      failure = "cannot start worker " + std::to_string(w) + ": " + std::strerror(rc);
      break;
    }
    pids.push_back(pid);
  }
  std::vector<bool> running(pids.size(), true);
  size_t left = pids.size();
  while (left > 0) {
    for (size_t w = 0; w < pids.size(); ++w) {
      if (!running[w]) continue;
      int status = 0;
      const pid_t r = waitpid(pids[w], &status, WNOHANG);
      if (r == 0) continue;
      running[w] = false;
      --left;
      const bool ok = r == pids[w] && WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (!ok && failure.empty()) {
        failure = "worker " + std::to_string(w) + " (pid " + std::to_string(pids[w]) + ") " +
                  (WIFSIGNALED(status) ? "was killed by signal " + std::to_string(WTERMSIG(status))
                                       : "exited with status " + std::to_string(WEXITSTATUS(status)));
      }
    }
    if (poll) poll();
    if (left > 0) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  SEEKSIM_THROW_UNLESS(failure.empty(), failure << " (its error is above)");
}

std::pair<int, int> ParseShard(const std::string& text, const std::string& flag) {
  int index = -1, count = -1;
  char extra = 0;
  SEEKSIM_THROW_UNLESS(std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &extra) == 2 && count >= 1 && index >= 0 &&
                           index < count && count <= 100000,
                       flag << " '" << text << "' must be I/N with 0 <= I < N");
  return {index, count};
}

}  // namespace seeksim::scenarios

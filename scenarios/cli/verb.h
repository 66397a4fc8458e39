#pragma once
// A verb of the seeksim CLI. Each verb lives in one file (NAME_verb.cc) as one
// function that adds its subcommand and options to a parent command and
// returns what to run once the command line is parsed; verbs.cc is the one
// place that lists them. A verb that measures prints a table and, with
// --json FILE, writes the same figures as JSON through PrintAndWrite.

#include <CLI/CLI.hpp>

#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace seeksim::scenarios::cli {

struct Verb {
  CLI::App* command = nullptr;  // the subcommand the verb added
  std::function<int()> run;     // runs it once parsed; returns the exit status; throws seeksim::Error on bad input
};

using AddVerb = Verb (*)(CLI::App& parent);

struct VerbEntry {
  const char* parent;  // "" = `seeksim VERB`; "bench" = `seeksim bench VERB`
  AddVerb add;
};

// Every verb, in the order `--help` lists them.
const std::vector<VerbEntry>& Verbs();

// --json FILE on `command`; `what` says which figures it writes.
// --noise: a sensor model by preset name (sim::NoisePresets) or a preset .yaml file, the same in
// every verb that takes one; `what` says whose camera it models.
CLI::Option* AddNoiseOption(CLI::App& command, std::string& noise, const std::string& what);
CLI::Option* AddJsonOption(CLI::App& command, std::string& path, const std::string& what = "write the figures as JSON");
// The one way a verb reports: `table` on `out`, then, when `json_path` is not empty, `json` written
// atomically there (its directory created) and a line saying so.
void PrintAndWrite(const std::string& table, const nlohmann::json& json, const std::string& json_path, std::ostream& out);
// The checks of a number option, in seeksim's words ("--width: 32.5 must be a whole number in
// [1, 100000]"); CLI11's own Range says "not in range" for 32.5 and prints DBL_MAX in 309 digits.
CLI::Validator WholeIn(long long lo, long long hi);
CLI::Validator NumberIn(double lo, double hi);
// A number > 0 (and finite: CheckParsedNumbers).
CLI::Validator Positive();
// Every number given on the command line of the parsed verb, checked after CLI11 has parsed it:
// a FLOAT must be finite (NaN passes CLI::Range), an unsigned number (a seed) a whole number in
// [0, 2^64 - 1] (CLI11 would wrap -1 and saturate 2^64). Throws seeksim::Error naming the option.
void CheckParsedNumbers(const CLI::App& app);
// Writes `json` atomically at `path`, creating its directory.
void WriteJsonFile(const nlohmann::json& json, const std::string& path);

}  // namespace seeksim::scenarios::cli

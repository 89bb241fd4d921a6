#pragma once
// The `eval` command's one entry point: a single run, a sweep in parallel processes, the sweep
// written as command lines (--emit-jobs), or the merge of output directories (--merge).
#include "eval/options.hpp"

#include <map>
#include <string>

namespace crossroads::eval {

// Throws crossroads::Error (UsageError, InputError, ...) with the exit code to use.
void run(const EvalConfig& config);

// SHA-256 of the files a run's results depend on, by path: the pack's manifest.json and
// mix.json (rewritten whenever reconstruct or mix rebuild it) and the policies' weight files.
// Recorded in summary.json ("config": {"inputs": ...}) so that a kept result can be told from
// one made of an older pack (the paper targets rerun a cell whose inputs changed).
std::map<std::string, std::string> input_hashes(const EvalConfig& config);

// The summary line of a finished run, as printed on stderr ("run 3/12 done: ...").
std::string describe_run(const struct RunInfo& info);

}  // namespace crossroads::eval

#pragma once
// The `eval` command's one entry point: a single run, a sweep in parallel processes, the sweep
// written as command lines (--emit-jobs), or the merge of output directories (--merge).
#include "eval/options.hpp"

namespace crossroads::eval {

// Throws crossroads::Error (UsageError, InputError, ...) with the exit code to use.
void run(const EvalConfig& config);

// The summary line of a finished run, as printed on stderr ("run 3/12 done: ...").
std::string describe_run(const struct RunInfo& info);

}  // namespace crossroads::eval

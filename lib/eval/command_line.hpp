#pragma once
// The eval command line, defined once. tools/eval.cpp reads its arguments through
// define_options, and case_arguments writes each child process's arguments (--jobs, --emit-jobs)
// from the same definitions, so an option cannot be read under one name and passed on under
// another, or be added to one side and forgotten on the other.
#include "eval/options.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace crossroads::eval {

// Defines every eval option on `app`, each writing into `config` as it is parsed. A value the
// option's own parser refuses (--rv-rate 2, --mechanism maybe) throws UsageError from app.parse.
void define_options(CLI::App& app, EvalConfig& config);

// After parsing: the options a run needs and a merge does not (--scenario, --policy,
// --rv-rate). Throws UsageError.
void require_run_options(const EvalConfig& config);

// The command-line arguments (without the program) that run exactly one case of `config` into
// `out`: `config` narrowed to that case, written back through the option definitions.
std::vector<std::string> case_arguments(const EvalConfig& config, const CaseSpec& spec,
                                        const std::filesystem::path& out);

}  // namespace crossroads::eval

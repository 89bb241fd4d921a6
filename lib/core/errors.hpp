#pragma once
// Error families shared by every command. Each maps to one documented exit code (see
// exit_code()), so a tool's main only has to catch crossroads::Error.
#include <stdexcept>
#include <string>
#include <vector>

namespace crossroads {

// Exit codes of every Crossroads command. They start at 2 so that they never collide with a
// plain failure (1), as in OSRM.
enum class ExitCode : int {
    ok = 0,
    failure = 1,        // unexpected internal error
    usage = 2,          // bad command line
    input = 3,          // bad input file (names file, line, field)
    external_tool = 4,  // netconvert, duarouter, jtrrouter or sumo failed
    acceptance = 5,     // the run completed but the acceptance criteria are not met
};

const char* describe(ExitCode code);

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message, ExitCode code = ExitCode::failure)
        : std::runtime_error(message), m_code(code) {}
    ExitCode code() const noexcept { return m_code; }

private:
    ExitCode m_code;
};

// A problem with the contents of an input file. what() reads
// "FILE:LINE: column 'FIELD': MESSAGE" (line and field left out where they do not apply).
class InputError : public Error {
public:
    InputError(std::string file, long line, std::string field, const std::string& message);
    InputError(std::string file, const std::string& message) : InputError(std::move(file), 0, "", message) {}

    const std::string& file() const noexcept { return m_file; }
    long line() const noexcept { return m_line; }
    const std::string& field() const noexcept { return m_field; }
    const std::string& detail() const noexcept { return m_detail; }

private:
    std::string m_file;
    long m_line;
    std::string m_field;
    std::string m_detail;
};

// A command-line problem found after parsing (a bad combination of options, a missing file).
class UsageError : public Error {
public:
    explicit UsageError(const std::string& message) : Error(message, ExitCode::usage) {}
};

// An external program failed: its name, exit status and the last lines it printed.
class ToolError : public Error {
public:
    ToolError(std::string program, int status, std::vector<std::string> last_lines);
    const std::string& program() const noexcept { return m_program; }
    int status() const noexcept { return m_status; }
    const std::vector<std::string>& last_lines() const noexcept { return m_last_lines; }

private:
    std::string m_program;
    int m_status;
    std::vector<std::string> m_last_lines;
};

// What a command's main does with an exception that ends it: prints "TOOL: error: MESSAGE"
// (a crossroads::Error) or "TOOL: internal error: MESSAGE" (anything else: a bug), with staging
// paths named as the output the user asked for, and returns the exit code.
int report_failure(const char* tool, const std::exception& e);

}  // namespace crossroads

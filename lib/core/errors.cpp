#include "core/errors.hpp"
#include "core/quote.hpp"

#include "core/text.hpp"

#include "core/output.hpp"

#include <cstdio>
#include <filesystem>

namespace crossroads {

const char* describe(ExitCode code) {
    switch (code) {
        case ExitCode::ok:
            return "success";
        case ExitCode::failure:
            return "internal error";
        case ExitCode::usage:
            return "bad command line";
        case ExitCode::input:
            return "bad input file";
        case ExitCode::external_tool:
            return "an external SUMO tool failed";
        case ExitCode::acceptance:
            return "acceptance criteria not met";
    }
    return "unknown";
}

namespace {
std::string located(const std::string& file, long line, const std::string& field, const std::string& message) {
    std::string text = file;
    if (line > 0) text += ":" + std::to_string(line);
    text += ": ";
    if (!field.empty()) text += "column " + quoted_value(field) + ": ";  // a header can be a 1 MB field
    return text + message;
}

std::string tool_message(const std::string& program, int status, const std::vector<std::string>& lines) {
    std::string text = program + " failed with exit code " + std::to_string(status);
    if (!lines.empty()) {
        text += "; its last lines:";
        for (const auto& l : lines) text += "\n  " + l;
    }
    return text;
}
}  // namespace

InputError::InputError(std::string file, long line, std::string field, const std::string& message)
    : Error(located(file, line, field, message), ExitCode::input),
      m_file(std::move(file)),
      m_line(line),
      m_field(std::move(field)),
      m_detail(message) {}

ToolError::ToolError(std::string program, int status, std::vector<std::string> last_lines)
    : Error(tool_message(program, status, last_lines), ExitCode::external_tool),
      m_program(std::move(program)),
      m_status(status),
      m_last_lines(std::move(last_lines)) {}

int report_failure(const char* tool, const std::exception& e) {
    if (const auto* error = dynamic_cast<const Error*>(&e)) {
        std::fprintf(stderr, "%s: error: %s\n", tool, user_paths(error->what()).c_str());
        return static_cast<int>(error->code());
    }
    // Writing where the file system does not let us (no permission, no room, a file in the way)
    // is a problem with where the output goes, not a bug.
    if (dynamic_cast<const std::filesystem::filesystem_error*>(&e)) {
        std::fprintf(stderr, "%s: error: %s: check that the output directory can be written and has room\n", tool,
                     user_paths(e.what()).c_str());
        return static_cast<int>(ExitCode::usage);
    }
    std::fprintf(stderr, "%s: internal error: %s\n", tool, user_paths(e.what()).c_str());
    return static_cast<int>(ExitCode::failure);
}

}  // namespace crossroads

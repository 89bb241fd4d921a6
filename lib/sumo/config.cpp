#include "sumo/config.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"
#include "sumo/xml.hpp"

#include <pugixml.hpp>

#include <sstream>

namespace crossroads::sumo {
namespace fs = std::filesystem;

namespace {
// Parses `path` as XML; throws InputError at the line where it is not well-formed.
void parse_xml(const fs::path& path, pugi::xml_document& doc) {
    std::string text = read_file(path);
    pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
        throw InputError(path.string(), line_at(text, parsed.offset), "",
                         std::string("not well-formed XML (") + parsed.description() +
                             "): the file is cut short or damaged; write it again");
}

bool inside(const fs::path& abs_file, const fs::path& abs_dir) {
    fs::path rel = abs_file.lexically_relative(abs_dir);
    return !rel.empty() && *rel.begin() != "..";
}

std::string relative_to(const fs::path& file, const fs::path& base, const fs::path& root = {}) {
    fs::path abs_file = fs::weakly_canonical(fs::absolute(file));
    fs::path abs_base = fs::weakly_canonical(fs::absolute(base));
    fs::path rel = abs_file.lexically_relative(abs_base);
    if (!rel.empty() && *rel.begin() != "..") return rel.string();
    if (!root.empty() && !rel.empty()) {
        fs::path abs_root = fs::weakly_canonical(fs::absolute(root));
        if (inside(abs_file, abs_root) && (abs_base == abs_root || inside(abs_base, abs_root))) return rel.string();
    }
    return abs_file.string();
}

std::string joined(const std::vector<fs::path>& files, const fs::path& base, const fs::path& root = {}) {
    std::string out;
    for (const auto& f : files)
        out += (out.empty() ? "" : ",") + (base.empty() ? f.string() : relative_to(f, base, root));
    return out;
}

// As an ostream writes a double (six significant digits): the configurations' numbers as before.
std::string number(double v) {
    return format_significant(v, 6);
}
}  // namespace

std::string sumocfg_xml(const SimulationConfig& c, const fs::path& config_path) {
    fs::path base = config_path.parent_path().empty() ? fs::path(".") : config_path.parent_path();
    XmlWriter xml("configuration");
    pugi::xml_node input = xml.add("input");
    append_element(input, "net-file", {{"value", relative_to(c.net_file, base, c.relative_root)}});
    if (!c.route_files.empty())
        append_element(input, "route-files", {{"value", joined(c.route_files, base, c.relative_root)}});
    if (!c.additional_files.empty())
        append_element(input, "additional-files", {{"value", joined(c.additional_files, base, c.relative_root)}});
    pugi::xml_node time = xml.add("time");
    append_element(time, "begin", {{"value", number(c.begin)}});
    if (c.end) append_element(time, "end", {{"value", number(*c.end)}});
    append_element(time, "step-length", {{"value", number(c.step_length)}});
    append_element(xml.add("processing"), "time-to-teleport", {{"value", number(c.time_to_teleport)}});
    append_element(xml.add("random_number"), "seed", {{"value", std::to_string(c.seed)}});
    append_element(xml.add("report"), "no-step-log", {{"value", c.no_step_log ? "true" : "false"}});
    // Extra options are not grouped: SUMO accepts them at top level inside <configuration>.
    for (const auto& [name, value] : c.extra) xml.add(name.c_str(), {{"value", value}});
    return xml.text();
}

void write_sumocfg(const SimulationConfig& config, const fs::path& config_path) {
    write_file_atomic(config_path, sumocfg_xml(config, config_path));
}

std::vector<std::string> sumo_arguments(const SimulationConfig& c) {
    std::vector<std::string> args{"--net-file", c.net_file.string()};
    if (!c.route_files.empty()) args.insert(args.end(), {"--route-files", joined(c.route_files, {})});
    if (!c.additional_files.empty()) args.insert(args.end(), {"--additional-files", joined(c.additional_files, {})});
    args.insert(args.end(), {"--begin", number(c.begin), "--step-length", number(c.step_length), "--seed",
                             std::to_string(c.seed), "--time-to-teleport", number(c.time_to_teleport)});
    if (c.end) args.insert(args.end(), {"--end", number(*c.end)});
    if (c.no_step_log) args.insert(args.end(), {"--no-step-log", "true"});
    for (const auto& [name, value] : c.extra) args.insert(args.end(), {"--" + name, value});
    return args;
}

std::vector<fs::path> config_inputs(const fs::path& config_path) {
    pugi::xml_document doc;
    parse_xml(config_path, doc);
    std::vector<fs::path> out;
    pugi::xml_node input = doc.child("configuration").child("input");
    for (const char* option : {"net-file", "route-files", "additional-files"})
        for (std::string item : split(input.child(option).attribute("value").as_string(), ','))
            for (const auto& name : split(trim(item), ' '))
                if (!trim(name).empty()) out.push_back(config_path.parent_path() / trim(name));
    return out;
}

void check_config_inputs(const fs::path& config_path) {
    for (const auto& file : config_inputs(config_path)) {
        if (!fs::is_regular_file(file))
            throw InputError(config_path.string(), "names " + file.string() + ", which does not exist");
        pugi::xml_document doc;
        parse_xml(file, doc);
    }
}

}  // namespace crossroads::sumo

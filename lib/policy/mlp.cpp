#include "policy/mlp.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"
#include "policy/observation.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace crossroads::policy {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& name, const std::string& field, const std::string& message) {
    throw InputError(name, 0, field, message);
}

const json& member(const json& object, const char* key, const std::string& name, const std::string& where) {
    std::string field = where.empty() ? key : where + "." + key;
    if (!object.is_object() || !object.contains(key)) fail(name, field, "missing");
    return object.at(key);
}

// get<int>() would wrap a larger integer silently (4294967393 would read as 97).
int as_int(const json& value, const std::string& name, const std::string& field) {
    if (!value.is_number_integer()) fail(name, field, "expected an integer");
    if (value.is_number_unsigned() ? value.get<uint64_t>() > uint64_t(std::numeric_limits<int>::max())
                                   : value.get<int64_t>() < std::numeric_limits<int>::min() ||
                                         value.get<int64_t>() > std::numeric_limits<int>::max())
        fail(name, field, "integer out of range: " + value.dump());
    return value.get<int>();
}

// A weight beyond float's range would become inf and every Q-value inf or NaN.
float as_float(const json& value, const std::string& name, const std::string& field) {
    if (!value.is_number()) fail(name, field, "expected a number");
    double v = value.get<double>();
    if (!(std::abs(v) <= double(std::numeric_limits<float>::max())))
        fail(name, field, "number out of the range of a float weight: " + value.dump());
    return float(v);
}

// One entry of "layers": its sizes (in must be `expected_in`), activation, weights and bias.
MlpNetwork::Layer parse_layer(const json& layer, int expected_in, const std::string& name, const std::string& where) {
    int in = as_int(member(layer, "in", name, where), name, where + ".in");
    int out = as_int(member(layer, "out", name, where), name, where + ".out");
    if (in != expected_in)
        fail(name, where + ".in", "expected " + std::to_string(expected_in) + ", got " + std::to_string(in));
    if (out <= 0) fail(name, where + ".out", "must be positive");
    const json& act = member(layer, "activation", name, where);
    MlpNetwork::Layer l;
    if (act == "relu")
        l.activation = Activation::relu;
    else if (act == "linear")
        l.activation = Activation::linear;
    else
        fail(name, where + ".activation", "expected \"relu\" or \"linear\", got " + act.dump());
    const json& weights = member(layer, "weights", name, where);
    if (!weights.is_array() || weights.size() != size_t(out))
        fail(name, where + ".weights", "expected " + std::to_string(out) + " rows (one per output)");
    const json& bias = member(layer, "bias", name, where);
    if (!bias.is_array() || bias.size() != size_t(out))
        fail(name, where + ".bias", "expected " + std::to_string(out) + " values");
    l.weights.resize(out, in);
    l.bias.resize(out);
    for (int r = 0; r < out; ++r) {
        const json& row = weights[size_t(r)];
        std::string rf = where + ".weights[" + std::to_string(r) + "]";
        if (!row.is_array() || row.size() != size_t(in))
            fail(name, rf, "expected " + std::to_string(in) + " values (one per input)");
        for (int c = 0; c < in; ++c) l.weights(r, c) = as_float(row[size_t(c)], name, rf);
        l.bias(r) = as_float(bias[size_t(r)], name, where + ".bias");
    }
    return l;
}

}  // namespace

MlpNetwork MlpNetwork::load(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string(), "cannot read the weights file");
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), path.string());
}

MlpNetwork MlpNetwork::parse(const std::string& text, const std::string& name) {
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(name, line_at(text, std::ptrdiff_t(e.byte)), "", std::string("not valid JSON: ") + e.what());
    } catch (const json::out_of_range& e) {
        // A number beyond a double (1e400): nlohmann gives no offset, so name the literal's line.
        std::string what = e.what();
        auto quote = what.find('\'');
        std::string literal = quote == std::string::npos ? "" : what.substr(quote + 1, what.rfind('\'') - quote - 1);
        size_t at = literal.empty() ? std::string::npos : text.find(literal);
        throw InputError(name, at == std::string::npos ? 0 : line_at(text, std::ptrdiff_t(at)), "",
                         "not valid JSON: a number beyond the range of a double" +
                             (literal.empty() ? std::string() : " (" + literal.substr(0, 40) + ")"));
    }
    if (!doc.is_object()) fail(name, "", "expected a JSON object");
    const json& format = member(doc, "format", name, "");
    if (!format.is_string() || format.get<std::string>() != kMlpFormat)
        fail(name, "format", std::string("expected \"") + kMlpFormat + "\"");
    int version = as_int(member(doc, "version", name, ""), name, "version");
    if (version != kMlpVersion)
        fail(name, "version",
             "version " + std::to_string(version) + " is not supported (this build reads " +
                 std::to_string(kMlpVersion) + ")");
    const json& obs = member(doc, "observation", name, "");
    const json& layout = member(obs, "layout", name, "observation");
    if (!layout.is_string() || layout.get<std::string>() != kObservationLayout)
        fail(name, "observation.layout", std::string("expected \"") + kObservationLayout + "\", got " + layout.dump());
    int size = as_int(member(obs, "size", name, "observation"), name, "observation.size");
    if (size != kObservationSize)
        fail(name, "observation.size",
             "expected " + std::to_string(kObservationSize) + ", got " + std::to_string(size));
    if (doc.contains("actions")) {
        const json& actions = doc.at("actions");
        if (actions != json::array({"stop", "go"})) fail(name, "actions", "expected [\"stop\", \"go\"]");
    }
    const json& layers = member(doc, "layers", name, "");
    if (!layers.is_array() || layers.empty()) fail(name, "layers", "expected a non-empty array");

    std::vector<Layer> parsed;
    int expected_in = kObservationSize;
    for (size_t k = 0; k < layers.size(); ++k) {
        Layer l = parse_layer(layers[k], expected_in, name, "layers[" + std::to_string(k) + "]");
        expected_in = int(l.weights.rows());
        parsed.push_back(std::move(l));
    }
    if (expected_in != 2)
        fail(name, "layers[" + std::to_string(layers.size() - 1) + "].out",
             "the last layer must have 2 outputs (Q for stop, go), got " + std::to_string(expected_in));
    return from_layers(std::move(parsed));
}

MlpNetwork MlpNetwork::from_layers(std::vector<Layer> layers) {
    Eigen::Index in = kObservationSize;
    for (size_t k = 0; k < layers.size(); ++k) {
        const Layer& l = layers[k];
        if (l.weights.cols() != in || l.weights.rows() != l.bias.size() || l.bias.size() == 0)
            throw Error("network layer " + std::to_string(k) + ": " + std::to_string(l.weights.rows()) + "x" +
                        std::to_string(l.weights.cols()) + " weights with " + std::to_string(l.bias.size()) +
                        " biases after " + std::to_string(in) + " values");
        in = l.weights.rows();
    }
    if (layers.empty() || in != 2) throw Error("a network must end in 2 outputs (Q for stop, go)");
    MlpNetwork net;
    net.m_layers = std::move(layers);
    for (const auto& l : net.m_layers) net.m_buffers.emplace_back(l.bias.size());
    net.m_input.resize(kObservationSize);
    return net;
}

std::array<float, 2> MlpNetwork::q_values(const float* observation) {
    m_input = Eigen::Map<const Eigen::VectorXf>(observation, m_input.size());
    const Eigen::VectorXf* x = &m_input;
    for (size_t k = 0; k < m_layers.size(); ++k) {
        const Layer& l = m_layers[k];
        Eigen::VectorXf& y = m_buffers[k];
        y.noalias() = l.weights * *x;
        y += l.bias;
        if (l.activation == Activation::relu) y = y.cwiseMax(0.0f);
        x = &y;
    }
    return {(*x)(0), (*x)(1)};
}

}  // namespace crossroads::policy

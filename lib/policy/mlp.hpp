#pragma once
// The learned policy's weights ("crossroads-mlp" version 1, docs/mlp-format.md): a fully
// connected network Q(o) -> (Q_stop, Q_go) over the 97-value observation "wang2024-97".
#include <Eigen/Dense>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace crossroads::policy {

inline constexpr const char* kMlpFormat = "crossroads-mlp";
inline constexpr int kMlpVersion = 1;

enum class Activation { relu, linear };

class MlpNetwork {
public:
    struct Layer {
        Eigen::MatrixXf weights;  // out x in
        Eigen::VectorXf bias;     // out
        Activation activation = Activation::linear;
    };

    // Reads and validates a weights file. Throws InputError(file, line, field, ...) when it is not
    // JSON, names another format/version/observation layout, or its sizes do not chain from 97
    // inputs to 2 outputs.
    static MlpNetwork load(const std::filesystem::path& path);
    // The same from text (`name` is used in error messages).
    static MlpNetwork parse(const std::string& text, const std::string& name);
    // From layers already in memory (a trained network's, qnet::Net::to_mlp). Throws Error when
    // their sizes do not chain from kObservationSize inputs to 2 outputs.
    static MlpNetwork from_layers(std::vector<Layer> layers);

    int inputs() const { return m_layers.empty() ? 0 : int(m_layers.front().weights.cols()); }
    const std::vector<Layer>& layers() const { return m_layers; }

    // Q-values (stop, go) for one observation of inputs() floats. Reuses internal buffers: no
    // allocation per call (not thread-safe; one network per controller).
    std::array<float, 2> q_values(const float* observation);

private:
    std::vector<Layer> m_layers;
    std::vector<Eigen::VectorXf> m_buffers;
    Eigen::VectorXf m_input;
};

}  // namespace crossroads::policy

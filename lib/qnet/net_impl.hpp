#pragma once
// Net's torch side, for the qnet files that train it (the only ones that include torch).
#include "qnet/network.hpp"

#include <torch/script.h>
#include <torch/torch.h>

namespace crossroads::qnet {

struct Net::Impl {
    torch::jit::Module module;
    int inputs = 97;
    std::vector<torch::Tensor> parameters() const;
    torch::Tensor forward(const torch::Tensor& batch) const;
};

}  // namespace crossroads::qnet

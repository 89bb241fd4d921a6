// The TorchScript network: shapes, the dueling head, file round trips, and eval's torch: policy.
#include "qnet/net_impl.hpp"
#include "qnet/torch_policy.hpp"

#include "core/errors.hpp"
#include "eval/runner.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace crossroads;
using namespace crossroads::qnet;

namespace {

std::filesystem::path scratch(const std::string& name) {
    return test::scratch_dir("qnet-" + name);
}

std::array<float, 97> observation(float x) {
    std::array<float, 97> o{};
    for (size_t k = 0; k < o.size(); ++k) o[k] = x * static_cast<float>(k % 5) / 5.0f;
    return o;
}

}  // namespace

TEST(Network, DuelingHeadIsValuePlusCentredAdvantage) {
    NetShape shape;
    shape.hidden = {8};
    Net net = Net::create(shape, 1);
    auto& m = net.impl().module;
    auto o = observation(1.0f);
    auto x = torch::from_blob(o.data(), {97}).clone();
    auto h = torch::relu(torch::matmul(x, m.attr("w0").toTensor().t()) + m.attr("b0").toTensor());
    auto v = torch::matmul(h, m.attr("wv").toTensor().t()) + m.attr("bv").toTensor();
    auto a = torch::matmul(h, m.attr("wa").toTensor().t()) + m.attr("ba").toTensor();
    auto q = net.q_values(o.data());
    EXPECT_NEAR(q[0], (v[0] + a[0] - a.mean()).item<float>(), 1e-5);
    EXPECT_NEAR(q[1], (v[0] + a[1] - a.mean()).item<float>(), 1e-5);
    EXPECT_NEAR(q[0] + q[1], 2 * v[0].item<float>(), 1e-5);
}

TEST(Network, SavedModulesLoadAsPlainTorchScriptWithTheSameOutputs) {
    Net net = Net::create(NetShape{}, 2);  // the paper's 97-512-512-512 with the dueling head
    auto file = scratch("roundtrip") / "policy.pt";
    net.save(file);
    auto plain = torch::jit::load(file.string());  // what a Python torch.jit.load would see
    auto o = observation(0.7f);
    auto x = torch::from_blob(o.data(), {1, 97}).clone();
    auto q = plain.forward({x}).toTensor();
    ASSERT_EQ(q.size(1), 2);
    Net back = Net::load(file);
    auto expected = net.q_values(o.data()), got = back.q_values(o.data());
    EXPECT_EQ(expected, got);
    EXPECT_FLOAT_EQ(q[0][1].item<float>(), expected[1]);
}

TEST(Network, FilesThatAreNoQNetworkAreRefusedNamingTheFile) {
    auto dir = scratch("refused");
    std::ofstream(dir / "text.pt") << "not a zip";
    try {
        Net::load(dir / "text.pt");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("text.pt"), std::string::npos);
    }
    NetShape wide;
    wide.inputs = 96;  // the authors' Python layout has 96 values
    wide.hidden = {4};
    Net::create(wide, 1).save(dir / "96.pt");
    EXPECT_THROW(Net::load(dir / "96.pt", 97), InputError);
}

TEST(Network, EvalRunsATorchPolicy) {
    register_torch_policy();
    NetShape shape;
    shape.hidden = {16};
    auto file = scratch("eval") / "policy.pt";
    Net::create(shape, 4).save(file);
    eval::EvalConfig c;
    c.scenario = test::source_dir() / "tests" / "eval" / "packs" / "cross";
    c.policies = {"torch:" + file.string()};
    c.rv_rates = {1.0};
    c.steps = 120;
    auto r = eval::run_case(c, {c.policies.front(), 1.0, 42});
    ASSERT_FALSE(r.runs.empty());
    EXPECT_GT(r.runs.front().vehicles_inserted, 0);
    bool conflict_row = false;
    for (const auto& row : r.rows)
        if (row.intersection == "all" && row.stream == "all") conflict_row = row.conflict_rate.has_value();
    EXPECT_TRUE(conflict_row);  // an RV policy: its decisions were counted
}

TEST(Network, TheEigenCopyGivesTheModulesOwnQValues) {
    for (bool dueling : {true, false}) {
        NetShape shape;
        shape.hidden = {16, 8};
        shape.dueling = dueling;
        Net net = Net::create(shape, 5);
        auto mlp = net.to_mlp();
        ASSERT_TRUE(mlp.has_value()) << "dueling " << dueling;
        ASSERT_EQ(mlp->layers().size(), 3u);  // two hidden, the head folded into one
        for (float x : {-1.0f, 0.0f, 0.3f, 2.5f}) {
            auto o = observation(x);
            auto expected = net.q_values(o.data());
            auto got = mlp->q_values(o.data());
            EXPECT_NEAR(got[0], expected[0], 1e-5) << "dueling " << dueling << " x " << x;
            EXPECT_NEAR(got[1], expected[1], 1e-5) << "dueling " << dueling << " x " << x;
        }
    }
}

TEST(Network, AModuleThatComputesSomethingElseWithOurNamesHasNoEigenCopy) {
    // The parameter names of create(), but a forward that doubles the Q-values: the fold would
    // decide differently, so the module must run as TorchScript.
    auto file = scratch("other-forward") / "policy.pt";
    {
        torch::jit::Module m("Other");
        m.register_parameter("w0", torch::ones({4, 97}) * 0.01, false);
        m.register_parameter("b0", torch::zeros({4}), false);
        m.register_parameter("wa", torch::ones({2, 4}), false);
        m.register_parameter("ba", torch::tensor({0.5f, -0.5f}), false);
        m.define(
            "def forward(self, x):\n    h = torch.relu(torch.matmul(x, self.w0.t()) + self.b0)\n"
            "    return 2.0 * (torch.matmul(h, self.wa.t()) + self.ba)\n");
        m.save(file.string());
    }
    Net other = Net::load(file);
    EXPECT_FALSE(other.to_mlp().has_value());
    // and it still runs, through TorchScript
    auto o = observation(1.0f);
    auto q = other.q_values(o.data());
    EXPECT_NEAR(q[0] - q[1], 2.0f, 1e-5);
}

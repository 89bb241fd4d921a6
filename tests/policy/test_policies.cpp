// The policies (go, queue, mlp), the weights format and the controller that runs them.
#include "support.hpp"

#include "core/errors.hpp"
#include "policy/controller.hpp"
#include "policy/policies.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

using namespace crossroads;
using namespace crossroads::policy;
using crossroads::policy::test::fixture;
using crossroads::policy::test::S;
using crossroads::policy::test::vehicle;

namespace {

std::filesystem::path tiny_mlp() {
    return crossroads::test::source_dir() / "data/fixtures/policy/tiny-mlp.json";
}

std::string read(const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The fixture with one textual replacement, written to a scratch file.
std::filesystem::path variant(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = read(tiny_mlp());
    auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
    auto path = crossroads::test::scratch_dir("policy-mlp-" + name) / "weights.json";
    std::ofstream(path) << text;
    return path;
}

void expect_input_error(const std::filesystem::path& file, const std::string& field, const std::string& what) {
    try {
        MlpNetwork::load(file);
        FAIL() << "accepted " << file;
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file.string());
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        EXPECT_EQ(e.code(), ExitCode::input);
    }
}

}  // namespace

TEST(Mlp, QValuesOfTheTinyNetworkByHand) {
    MlpNetwork net = MlpNetwork::load(tiny_mlp());
    ASSERT_EQ(net.inputs(), 97);
    ASSERT_EQ(net.layers().size(), 2u);
    // h0 = relu(l_1 - 0.5 d + 0.1), h1 = relu(2 w_1 + m_1[0] - 0.2);
    // Q_stop = h0 - h1, Q_go = -h0 + 2 h1 + 0.5.
    std::array<float, 97> o{};
    o[0] = 0.5f;
    o[1] = 0.25f;
    o[16] = 1.0f;
    o[96] = 0.4f;
    o[50] = 1.0f;  // a zero weight: no effect
    auto q = net.q_values(o.data());
    // h0 = relu(0.5 - 0.2 + 0.1) = 0.4, h1 = relu(0.5 + 1 - 0.2) = 1.3
    EXPECT_NEAR(q[0], 0.4 - 1.3, 1e-6);
    EXPECT_NEAR(q[1], -0.4 + 2.6 + 0.5, 1e-6);
    o.fill(0);
    q = net.q_values(o.data());  // h0 = 0.1, h1 = relu(-0.2) = 0
    EXPECT_NEAR(q[0], 0.1, 1e-6);
    EXPECT_NEAR(q[1], 0.4, 1e-6);
    o[0] = 1.0f;
    q = net.q_values(o.data());  // h0 = 1.1, h1 = 0: Stop wins
    EXPECT_NEAR(q[0], 1.1, 1e-6);
    EXPECT_NEAR(q[1], -0.6, 1e-6);

    MlpPolicy policy(MlpNetwork::load(tiny_mlp()));
    auto j = ControlledJunction::build(fixture("cross"), "C");
    JunctionSnapshot snap;
    std::vector<uint8_t> controlled;
    StreamStats stats;
    PolicyInput in{j, snap, controlled, stats};
    EXPECT_EQ(policy.decide_one(in, 0, o.data()), Action::stop);
    o[0] = 0;
    EXPECT_EQ(policy.decide_one(in, 0, o.data()), Action::go);
}

TEST(Mlp, LayersInMemoryMustChainFromTheObservationToTwoOutputs) {
    MlpNetwork net = MlpNetwork::load(tiny_mlp());
    auto layers = net.layers();
    MlpNetwork same = MlpNetwork::from_layers(layers);
    std::array<float, 97> o{};
    o[0] = 0.5f;
    EXPECT_EQ(same.q_values(o.data()), net.q_values(o.data()));
    auto short_input = layers;
    short_input[0].weights = Eigen::MatrixXf::Zero(short_input[0].weights.rows(), 96);
    EXPECT_THROW(MlpNetwork::from_layers(short_input), Error);
    auto three_outputs = layers;
    three_outputs.back().weights = Eigen::MatrixXf::Zero(3, three_outputs.back().weights.cols());
    three_outputs.back().bias = Eigen::VectorXf::Zero(3);
    EXPECT_THROW(MlpNetwork::from_layers(three_outputs), Error);
    EXPECT_THROW(MlpNetwork::from_layers({}), Error);
}

TEST(Mlp, RefusesMismatchedFiles) {
    expect_input_error(variant("layout", "\"wang2024-97\"", "\"wang2024-96\""), "observation.layout", "wang2024-97");
    expect_input_error(variant("size", "\"size\": 97", "\"size\": 96"), "observation.size", "expected 97, got 96");
    expect_input_error(variant("in", "\"in\": 97", "\"in\": 96"), "layers[0].in", "expected 97, got 96");
    expect_input_error(variant("format", "\"crossroads-mlp\"", "\"keras\""), "format", "crossroads-mlp");
    expect_input_error(variant("version", "\"version\": 1", "\"version\": 2"), "version", "not supported");
    // Numbers no weight can hold: exit 3 naming the file, not an internal error (issue 12, finding 8).
    expect_input_error(variant("overflow", "[1.0, 0.0", "[1e400, 0.0"), "", "beyond the range of a double (1e400)");
    expect_input_error(variant("float-range", "[1.0, 0.0", "[1e39, 0.0"), "layers[0].weights[0]",
                       "out of the range of a float weight: 1e+39");
    expect_input_error(variant("act", "\"linear\"", "\"tanh\""), "layers[1].activation", "relu");
    expect_input_error(variant("rows", "[[1.0, -1.0], [-1.0, 2.0]]", "[[1.0, -1.0]]"), "layers[1].weights", "2 rows");
    expect_input_error(variant("cols", "[[1.0, -1.0], [-1.0, 2.0]]", "[[1.0, -1.0], [-1.0]]"), "layers[1].weights[1]",
                       "2 values");
    expect_input_error(variant("outs", "\"in\": 2,\n      \"out\": 2", "\"in\": 2,\n      \"out\": 3"),
                       "layers[1].weights", "3 rows");
    expect_input_error(variant("missing", "\"bias\": [0.0, 0.5]", "\"bias_\": [0.0, 0.5]"), "layers[1].bias",
                       "missing");
    // Not JSON: the error names the line.
    auto bad = variant("json", "\"version\": 1,", "\"version\": 1,,");
    try {
        MlpNetwork::load(bad);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 3);
    }
    expect_input_error(crossroads::test::scratch_dir("policy-mlp-none") / "absent.json", "", "cannot read");
}

// Issue 12 item 6 (1e400), checked through fuzz_mlp: numbers out of range were an uncaught nlohmann
// exception (exit 1), a wrapped int or an infinite weight; each is now an InputError naming the
// file, the line or the field.
TEST(Mlp, RefusesNumbersOutOfRange) {
    auto huge = variant("1e400", "\"version\": 1,", "\"version\": 1e400,");
    try {
        MlpNetwork::load(huge);
        FAIL() << "accepted 1e400";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), huge.string());
        EXPECT_EQ(e.line(), 3);
        EXPECT_NE(std::string(e.what()).find("1e400"), std::string::npos) << e.what();
    }
    expect_input_error(variant("wrap", "\"in\": 97", "\"in\": 4294967393"), "layers[0].in", "out of range");
    expect_input_error(variant("inf", "[[1.0, -1.0], [-1.0, 2.0]]", "[[1.0, -1.0], [-1.0, 1e39]]"),
                       "layers[1].weights[1]", "out of the range of a float");
}

TEST(Policies, MakePolicy) {
    EXPECT_EQ(make_policy("go")->name(), "go");
    EXPECT_EQ(make_policy("queue")->name(), "queue");
    EXPECT_EQ(make_policy("mlp:" + tiny_mlp().string())->name(), "mlp");
    EXPECT_THROW(make_policy("greedy"), UsageError);
    EXPECT_THROW(make_policy("mlp:"), UsageError);
    EXPECT_THROW(make_policy("mlp:/nonexistent/w.json"), InputError);
    try {
        make_policy("tl2");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::usage);
        EXPECT_NE(std::string(e.what()).find("unknown policy 'tl2'"), std::string::npos);
    }
}

TEST(Policies, QueueServesTheBusiestCompatiblePairWithClearance) {
    auto j = ControlledJunction::build(fixture("cross"), "C");
    QueuePolicy q;
    JunctionSnapshot snap;
    std::vector<uint8_t> controlled;
    StreamStats stats;
    PolicyInput in{j, snap, controlled, stats};
    // E-C and W-C queue with the most standing time: 3 x 10 s + 1 x 25 s; S-C 2 x 20 s.
    for (double d : {1.0, 7.0, 13.0}) snap.zone.push_back(vehicle(j, "E-C", d, true, 0, 10));
    snap.zone.push_back(vehicle(j, "W-C", 1, false, 0, 25));
    for (double d : {1.0, 7.0}) snap.zone.push_back(vehicle(j, "S-C", d, true, 0, 20));
    snap.time = 100;
    q.begin_step(in);
    EXPECT_EQ(q.active(), std::make_pair(S("E-C"), S("W-C")));
    EXPECT_EQ(q.decide_one(in, 0, nullptr), Action::go);
    EXPECT_EQ(q.decide_one(in, 4, nullptr), Action::stop);
    // Now S-C piles up, but the green lasts 15 s.
    for (auto& v : snap.zone)
        if (v.stream == S("S-C")) v.waiting = 200;
    snap.time = 114;
    q.begin_step(in);
    EXPECT_EQ(q.decide_one(in, 0, nullptr), Action::go);
    EXPECT_EQ(q.decide_one(in, 4, nullptr), Action::stop);
    // At 115 s the green ends: 3 s of clearance (everyone Stops), then S-C with N-C.
    snap.time = 115;
    q.begin_step(in);
    EXPECT_TRUE(q.in_clearance(115));
    EXPECT_EQ(q.decide_one(in, 0, nullptr), Action::stop);
    EXPECT_EQ(q.decide_one(in, 4, nullptr), Action::stop);
    snap.time = 117;
    q.begin_step(in);
    EXPECT_EQ(q.decide_one(in, 4, nullptr), Action::stop);
    snap.time = 118;
    q.begin_step(in);
    EXPECT_FALSE(q.in_clearance(118));
    EXPECT_EQ(q.active().first, S("N-C"));  // the pair (N-C, S-C), lower index first
    EXPECT_EQ(q.active().second, S("S-C"));
    EXPECT_EQ(q.decide_one(in, 4, nullptr), Action::go);
    EXPECT_EQ(q.decide_one(in, 0, nullptr), Action::stop);
    // The junction empties: at the end of the green the pair stays (a tie), without clearance.
    snap.zone.clear();
    snap.time = 133;
    q.begin_step(in);
    EXPECT_FALSE(q.in_clearance(133));
    EXPECT_EQ(q.active().first, S("N-C"));
    EXPECT_EQ(q.active().second, S("S-C"));
}

TEST(Controller, GoWithTheMechanismCountsConflicts) {
    auto j = ControlledJunction::build(fixture("cross"), "C");
    ControlOptions options;
    JunctionController on(j, "go", options);
    options.mechanism = false;
    JunctionController off(j, "go", options);
    JunctionSnapshot snap;
    snap.zone.push_back(vehicle(j, "S-C", 1, true, 0, 30, 1));
    snap.zone.push_back(vehicle(j, "E-C", 1, true, 0, 5, 2));
    snap.zone.push_back(vehicle(j, "E-C", 40, true, 0, 5, 3));  // outside the 30 m zone
    snap.zone.push_back(vehicle(j, "N-R", 1, true, 0, 5, 4));   // right turn: uncontrolled
    snap.zone.push_back(vehicle(j, "W-C", 1, false, 0, 5, 5));  // HV
    std::vector<Action> actions;
    std::vector<uint8_t> controlled;
    on.step(snap, actions, controlled);
    ASSERT_EQ(actions.size(), 5u);
    EXPECT_EQ(controlled, (std::vector<uint8_t>{1, 1, 0, 0, 0}));
    EXPECT_EQ(actions[0], Action::go);
    EXPECT_EQ(actions[1], Action::stop);
    EXPECT_EQ(on.counts().decisions, 2);
    EXPECT_EQ(on.counts().go, 2);
    EXPECT_EQ(on.counts().conflict_decisions, 1);
    EXPECT_NEAR(on.counts().conflict_rate(), 0.5, 1e-12);
    off.step(snap, actions, controlled);
    EXPECT_EQ(actions[1], Action::go);
    EXPECT_EQ(off.counts().conflict_decisions, 0);
    // The unknown policy is refused at construction.
    EXPECT_THROW(JunctionController(j, "nope", options), UsageError);
}

TEST(Controller, MlpUsesTheObservation) {
    auto j = ControlledJunction::build(fixture("cross"), "C");
    ControlOptions options;
    options.mechanism = false;
    JunctionController c(j, "mlp:" + tiny_mlp().string(), options);
    // Ego on S-C at the line; 6 vehicles ahead of the last RV on S-C make l_1 = 1:
    // h0 = relu(1 - 0.5 d + 0.1) > 0 and h1 = 0 => Stop for the last RV (d = 30/30 gives h0 = 0.6).
    JunctionSnapshot snap;
    for (int k = 0; k < 6; ++k) snap.zone.push_back(vehicle(j, "S-C", 1 + 4 * k, false));
    snap.zone.push_back(vehicle(j, "S-C", 29.9, true, 0, 0, 1));
    // A lone RV on N-C: its own stream is empty (l_1 = 0, d = 0.1): h0 = 0.05, h1 = 0 =>
    // Q = (0.05, 0.45): Go.
    snap.zone.push_back(vehicle(j, "N-C", 3, true, 0, 0, 2));
    std::vector<Action> actions;
    std::vector<uint8_t> controlled;
    c.step(snap, actions, controlled);
    EXPECT_EQ(actions[6], Action::stop);
    EXPECT_EQ(actions[7], Action::go);

    // V2V with PER 1: the S-C RV moves (does not broadcast) and nothing arrives: l_1 = 0 => Go.
    options.obs = ObservationSource::v2v;
    options.per = 1.0;
    JunctionController v(j, "mlp:" + tiny_mlp().string(), options);
    snap.zone[6].speed = 3;
    v.step(snap, actions, controlled);
    EXPECT_EQ(actions[6], Action::go);
}

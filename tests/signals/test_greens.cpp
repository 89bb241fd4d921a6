// The conflicting-green check on the committed cross net (tests/eval/packs/cross): its junction C
// has one light with 20 links; link 1 (north through) and link 6 (east through) are foes, and
// link 6 yields to link 1 in C's <request> rows.
#include "signals/greens.hpp"

#include "core/errors.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

using namespace crossroads;

namespace {

net::Network cross_net() {
    return net::Network::load(test::source_dir() / "tests" / "eval" / "packs" / "cross" / "net.net.xml");
}

std::string state_with(std::initializer_list<std::pair<int, char>> links) {
    std::string s(20, 'r');
    for (auto [i, c] : links) s[static_cast<size_t>(i)] = c;
    return s;
}

signals::ProgramSet one_program(const std::string& state) {
    signals::TlProgram p;
    p.tl_id = "C";
    p.intersection = "site-c";
    p.program_id = "utdf";
    p.phases.push_back({30, 30, 30, state, "2+6", {2, 6}});
    signals::ProgramSet set;
    set.programs.push_back(p);
    return set;
}

}  // namespace

TEST(Greens, CrossingGreensAreFoundUnlessOneYields) {
    auto net = cross_net();
    auto found = signals::conflicting_greens(net, "C", "p", {state_with({{1, 'G'}, {6, 'G'}})});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].junction, "C");
    EXPECT_EQ(found[0].link_a, 1);
    EXPECT_EQ(found[0].link_b, 6);
    EXPECT_NE(found[0].describe().find("links 1 and 6"), std::string::npos);
    // 'g' on link 6: it waits for link 1, as its response row says.
    EXPECT_TRUE(signals::conflicting_greens(net, "C", "p", {state_with({{1, 'G'}, {6, 'g'}})}).empty());
    // 'g' on link 1 instead: link 1 does not yield to link 6, and 'G' never yields.
    EXPECT_EQ(signals::conflicting_greens(net, "C", "p", {state_with({{1, 'g'}, {6, 'G'}})}).size(), 1u);
    // Links that are not foes (the two right turns 0 and 10) may be green together.
    EXPECT_TRUE(signals::conflicting_greens(net, "C", "p", {state_with({{0, 'G'}, {10, 'G'}})}).empty());
    // All green: every foe pair, the paper's code's no-lights baseline.
    EXPECT_GT(signals::conflicting_greens(net, "C", "p", {std::string(20, 'G')}).size(), 20u);
}

TEST(Greens, NetconvertsProgramPassesAndAProgramGreeningFoesIsRefused) {
    auto net = cross_net();
    const auto& logic = net.tl_logics().front();
    std::vector<std::string> states;
    for (const auto& phase : logic.phases) states.push_back(phase.state);
    EXPECT_TRUE(signals::conflicting_greens(net, "C", logic.program_id, states).empty());
    EXPECT_TRUE(signals::check_greens(net, {}).empty());
    EXPECT_NO_THROW(signals::check_greens(net, one_program(state_with({{1, 'G'}, {6, 'g'}}))));
    try {
        signals::check_greens(net, one_program(state_with({{1, 'G'}, {6, 'G'}})));
        FAIL() << "a program greening two foes was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ExitCode::failure);  // our bug, not the user's input
        EXPECT_NE(std::string(e.what()).find("intersection site-c"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("links 1 and 6"), std::string::npos) << e.what();
    }
}

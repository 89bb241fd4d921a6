#include "eval/command_line.hpp"
#include "eval/control.hpp"
#include "eval/metrics.hpp"
#include "eval/options.hpp"

#include "core/errors.hpp"
#include "core/text.hpp"

#include <gtest/gtest.h>
#include <CLI/CLI.hpp>

using namespace crossroads;
using namespace crossroads::eval;

// A hand count: two vehicles on stream 6 (S-C) of junction 0, one on stream 3 of junction 1.
// Steps 0-1 are warm-up, 2-7 measured.
TEST(PassageTracker, MatchesAHandCount) {
    PassageTracker t(2);
    // speeds per step (-1: not in the zone)
    const double a[] = {5, 0, 0, 0.05, 3, -1, -1, -1};  // slot 0: enters junction at step 5
    const double b[] = {-1, -1, 4, 0, 0, 0, 2, 1};      // slot 1: still in the zone at the end
    const double c[] = {-1, -1, -1, 0, 8, -1, 0, -1};   // slot 2: two passages of junction 1
    double last_a = -1;
    for (int k = 0; k < 8; ++k) {
        t.begin_step(k, k >= 2);
        if (a[k] >= 0) last_a = t.observe(0, 0, 6, a[k]);
        if (b[k] >= 0) t.observe(1, 0, 6, b[k]);
        if (c[k] >= 0) t.observe(2, 1, 3, c[k]);
        if (k == 3) {
            EXPECT_EQ(t.zone_vehicles(), 3);
            // waiting so far: slot 0 stood at steps 1, 2, 3 -> 3 s; slot 1 at 3 -> 1 s; slot 2 at 3 -> 1 s
            EXPECT_DOUBLE_EQ(t.zone_waiting_mean(), (3.0 + 1.0 + 1.0) / 3.0);
            EXPECT_DOUBLE_EQ(t.zone_speed_mean(), (0.05 + 0 + 0) / 3.0);
        }
        t.end_step();
    }
    t.finish();
    EXPECT_DOUBLE_EQ(last_a, 3.0);
    const auto& s6 = t.totals(0, 6);
    // slot 0: passage ended at step 5 (entered), waiting 3 s (steps 1, 2, 3; step 1 in warm-up
    // still counts: the passage ends in the measured period). slot 1: open at the end, 3 s.
    EXPECT_EQ(s6.passages, 2);
    EXPECT_DOUBLE_EQ(s6.waiting, 6.0);
    EXPECT_DOUBLE_EQ(s6.avg_waiting(), 3.0);
    EXPECT_EQ(s6.entered, 1);
    // samples in the measured steps 2..7: slot 0 at 2, 3, 4; slot 1 at 2..7
    EXPECT_EQ(s6.samples, 3 + 6);
    EXPECT_NEAR(s6.mean_speed(), (0 + 0.05 + 3 + 4 + 0 + 0 + 0 + 2 + 1) / 9.0, 1e-12);
    const auto& s3 = t.totals(1, 3);
    EXPECT_EQ(s3.passages, 2);  // steps 3-4, then 6
    EXPECT_EQ(s3.entered, 2);
    EXPECT_DOUBLE_EQ(s3.waiting, 2.0);
    EXPECT_EQ(t.totals(0, 0).passages, 0);
}

TEST(PassageTracker, PassagesEndingInTheWarmupAreNotCounted) {
    PassageTracker t(1);
    for (int k = 0; k < 4; ++k) {
        t.begin_step(k, k >= 3);
        if (k < 2) t.observe(0, 0, 1, 0.0);
        t.end_step();
    }
    t.finish();
    EXPECT_EQ(t.totals(0, 1).passages, 0);
    EXPECT_EQ(t.totals(0, 1).entered, 0);
}

TEST(PassageTracker, ADroppedVehicleEndsWithoutEntering) {
    PassageTracker t(1);
    t.begin_step(0, true);
    t.observe(4, 0, 0, 0.0);
    t.end_step();
    t.begin_step(1, true);
    t.drop(4);
    t.end_step();
    t.begin_step(2, true);
    t.observe(4, 0, 0, 0.0);  // the slot reused by a new vehicle: a fresh passage
    t.end_step();
    t.finish();
    EXPECT_EQ(t.totals(0, 0).passages, 2);
    EXPECT_EQ(t.totals(0, 0).entered, 0);
    EXPECT_DOUBLE_EQ(t.totals(0, 0).waiting, 2.0);
}

TEST(Control, GoAcceleratesAtAmaxUpToTheLimit) {
    EXPECT_DOUBLE_EQ(go_speed(0, 13.89), 2.6);
    EXPECT_DOUBLE_EQ(go_speed(5, 13.89), 7.6);
    EXPECT_DOUBLE_EQ(go_speed(13, 13.89), 13.89);
}

TEST(Control, StopHaltsAtTheLine) {
    // a = -v^2 / (2 d): 10 m/s at 25.5 m (25 m after the margin) -> a = -2 m/s^2 -> 8 m/s
    EXPECT_NEAR(stop_speed(10, 25.5), 8.0, 1e-12);
    // never farther than the line in one step
    EXPECT_LE(stop_speed(10, 5.5), 5.0);
    EXPECT_EQ(stop_speed(3, 0.4), 0.0);
    // a vehicle standing 10.5 m short of the line creeps (at most half the way, at most 2 m/s)
    EXPECT_DOUBLE_EQ(stop_speed(0, 10.5), 2.0);
    EXPECT_DOUBLE_EQ(stop_speed(0, 2.5), 1.0);
    // simulated with 1 s steps the RV comes to rest within the margin of the line
    double v = 12, d = 40;
    for (int k = 0; k < 40; ++k) {
        v = stop_speed(v, d);
        d -= v;
        ASSERT_GE(d, 0.0) << "passed the line at step " << k;
    }
    EXPECT_LT(d, 0.5 + 0.05);
    EXPECT_LT(v, 0.05);
}

TEST(Options, ParsesRatesListsAndRanges) {
    EXPECT_EQ(parse_rates("0.2,0.5,1"), (std::vector<double>{0.2, 0.5, 1.0}));
    auto r = parse_rates("0.2:1:0.1");
    ASSERT_EQ(r.size(), 9u);
    EXPECT_DOUBLE_EQ(r.front(), 0.2);
    EXPECT_DOUBLE_EQ(r.back(), 1.0);
    EXPECT_THROW(parse_rates("1.5"), UsageError);
    EXPECT_THROW(parse_rates("0.2,,0.3"), UsageError);
    EXPECT_THROW(parse_rates("x"), UsageError);
}

TEST(Options, PolicyFilesMayHoldCommas) {
    EXPECT_EQ(parse_policies("tl, go,mlp:w.json"), (std::vector<std::string>{"tl", "go", "mlp:w.json"}));
    EXPECT_EQ(parse_policies("mlp:runs/a,b/w.json,go,torch:x,y.pt"),
              (std::vector<std::string>{"mlp:runs/a,b/w.json", "go", "torch:x,y.pt"}));
    EXPECT_EQ(parse_policies("go,bogus"), (std::vector<std::string>{"go", "bogus"}));  // refused by validate
}

TEST(Options, ParsesRvDrop) {
    auto d = parse_rv_drop("0.5:0.2@100");
    EXPECT_DOUBLE_EQ(d.from, 0.5);
    EXPECT_DOUBLE_EQ(d.to, 0.2);
    EXPECT_EQ(d.at_step, 100);
    EXPECT_THROW(parse_rv_drop("0.5-0.2@100"), UsageError);
    EXPECT_THROW(parse_rv_drop("0.2:0.5@100"), UsageError);  // a drop, not a rise
    EXPECT_THROW(parse_rv_drop("0.5:0.2@x"), UsageError);
}

TEST(Options, ExpandsTheSweepAndItsCommandLines) {
    EvalConfig c;
    c.scenario = "networks/demo";
    c.policies = {"tl", "go"};
    c.rv_rates = {0.5, 1.0};
    c.seeds = 2;
    c.seed = 7;
    c.out = "out";
    auto cases = expand_cases(c);
    ASSERT_EQ(cases.size(), 8u);
    EXPECT_EQ(cases[0].label(), "tl-rv050-s7");
    EXPECT_EQ(cases[7].label(), "go-rv100-s8");
    auto args = case_arguments(c, cases[3], "out/cases/x");
    auto at = [&](const std::string& opt) {
        for (size_t i = 0; i + 1 < args.size(); ++i)
            if (args[i] == opt) return args[i + 1];
        return std::string("<missing>");
    };
    EXPECT_EQ(at("--policy"), "tl");
    EXPECT_EQ(at("--rv-rate"), "1");
    EXPECT_EQ(at("--seed"), "8");
    EXPECT_EQ(at("--seeds"), "1");
    EXPECT_EQ(at("--out"), "out/cases/x");
}

// A child process runs exactly the case it was given: every option a case carries, set away from
// its default, survives case_arguments and a parse through the same definitions.
TEST(Options, ACaseCommandLineParsesBackToTheCase) {
    EvalConfig c;
    c.scenario = "networks/demo";
    c.policies = {"go", "mlp:runs/a,b/w.json"};
    c.rv_rates = {0.3, 0.6};
    c.steps = 123;
    c.warmup = 45;
    c.seeds = 3;
    c.seed = 9;
    c.obs = "v2v";
    c.v2v = "short";
    c.per = 0.123456789;  // more digits than a rounded formatter would keep
    c.notl = LightsOff::all_green;
    c.blackout_at = 77;
    c.rv_drop = RvDrop{0.6, 0.2, 88};
    c.mechanism = false;
    c.control_right = true;
    c.conflicts = "net";
    c.zone = 42.5;
    c.junctions = "J1,J2";
    c.demand_scale = 1.0 / 3;
    c.jobs = 4;
    c.out = "out";
    auto spec = expand_cases(c)[7];  // the mlp policy whose file has a comma
    ASSERT_EQ(spec.policy, "mlp:runs/a,b/w.json");
    auto args = case_arguments(c, spec, "out/cases/one");

    EvalConfig parsed;
    CLI::App app;
    define_options(app, parsed);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
    app.parse(reversed);

    EvalConfig expected = c;
    expected.policies = {spec.policy};
    expected.rv_rates = {spec.rv_rate};
    expected.seed = spec.seed;
    expected.seeds = 1;
    expected.out = "out/cases/one";
    expected.jobs = 1;  // the parent's own options stay with the parent
    EXPECT_TRUE(parsed == expected) << join(args, " ");
    EXPECT_EQ(parsed.per, c.per);
    EXPECT_EQ(parsed.demand_scale, c.demand_scale);
}

// The same case twice would be reported as two samples (issue 12, finding 5); every number has
// its documented range (finding 3: --demand-scale 1e6 grew without bound).
TEST(Options, RejectsRepeatsAndNumbersOutOfRange) {
    EvalConfig c;
    c.scenario = "p";
    c.policies = {"go"};
    c.rv_rates = {0.5};
    c.out = "o";
    auto message = [](const EvalConfig& bad) {
        try {
            validate(bad);
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    auto bad = c;
    bad.rv_rates = {0.5, 0.5};
    EXPECT_EQ(message(bad), "--rv-rate: 0.5 is given twice (as 0.5 too)");
    bad.rv_rates = {0.2, 0.5, 0.50};
    EXPECT_EQ(message(bad), "--rv-rate: 0.5 is given twice (as 0.5 too)");
    bad = c;
    bad.policies = {"go", "tl", "go"};
    EXPECT_EQ(message(bad), "--policy: 'go' is given twice");
    bad = c;
    bad.demand_scale = 1e6;
    EXPECT_EQ(message(bad), "--demand-scale: expected a number from 0.01 to 10, got 1000000");
    bad = c;
    bad.seeds = 0;
    EXPECT_EQ(message(bad), "--seeds: expected a whole number from 1 to 1000, got 0");
    bad = c;
    bad.seed = -1;
    EXPECT_EQ(message(bad), "--seed: expected a whole number from 0 to 2147483647, got -1");
    bad = c;
    bad.zone = 0;
    EXPECT_EQ(message(bad), "--zone: expected a number from 1 to 1000, got 0");
    bad = c;
    bad.steps = 100000;
    EXPECT_EQ(message(bad), "--steps: expected a whole number from 1 to 86400, got 100000");
    bad = c;
    bad.jobs = 0;
    EXPECT_EQ(message(bad), "--jobs: expected a whole number from 1 to 64, got 0");
    bad = c;
    bad.per = 1.5;
    EXPECT_EQ(message(bad), "--per: expected a number from 0 to 1, got 1.5");
}

TEST(Options, RejectsBadCombinations) {
    EvalConfig c;
    c.scenario = "p";
    c.policies = {"go"};
    c.rv_rates = {0.5};
    c.out = "o";
    EXPECT_NO_THROW(validate(c));
    auto bad = c;
    bad.policies = {"fast"};
    try {
        validate(bad);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown policy 'fast'"), std::string::npos);
    }
    bad = c;
    bad.policies = {"tl"};
    bad.blackout_at = 100;
    EXPECT_THROW(validate(bad), UsageError);
    bad = c;
    bad.rv_drop = RvDrop{0.8, 0.2, 10};
    EXPECT_THROW(validate(bad), UsageError);  // drops from 0.8 but runs at 0.5
    bad = c;
    bad.obs = "radar";
    EXPECT_THROW(validate(bad), UsageError);
}

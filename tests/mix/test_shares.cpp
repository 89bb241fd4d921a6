#include "mix/shares.hpp"
#include "mix/vtypes.hpp"

#include "core/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

using namespace crossroads;

namespace {
long sum(const std::vector<long>& v) {
    return std::accumulate(v.begin(), v.end(), 0L);
}
}  // namespace

TEST(Shares, TotalIsExactAndEachGroupWithinOne) {
    std::mt19937 engine(7);
    std::uniform_int_distribution<long> size(0, 37);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<long> sizes(1 + trial * 3);
        for (auto& s : sizes) s = size(engine);
        std::vector<std::uint64_t> ranks(sizes.size());
        std::iota(ranks.begin(), ranks.end(), 0);
        long total = sum(sizes);
        for (int percent = 0; percent <= 100; ++percent) {
            auto counts = mix::rv_counts(sizes, percent, ranks);
            // Round half up of percent * total / 100, computed independently in floating point.
            long expected = static_cast<long>(std::floor(percent * total / 100.0 + 0.5 + 1e-9));
            ASSERT_EQ(sum(counts), expected) << "percent " << percent << " trial " << trial;
            for (std::size_t g = 0; g < sizes.size(); ++g) {
                double quota = percent * sizes[g] / 100.0;
                EXPECT_LT(std::fabs(counts[g] - quota), 1.0) << "group " << g << " percent " << percent;
                EXPECT_GE(counts[g], 0);
                EXPECT_LE(counts[g], sizes[g]);
            }
        }
    }
}

TEST(Shares, LargestRemaindersGetTheExtraVehicles) {
    // 35% of {3, 5, 10}: quotas 1.05, 1.75, 3.5; floors 1, 1, 3 = 5; total round(6.3) = 6:
    // the one extra goes to the largest remainder (0.75, group 1).
    auto counts = mix::rv_counts({3, 5, 10}, 35, {0, 1, 2});
    EXPECT_EQ(counts, (std::vector<long>{1, 2, 3}));
    // Equal remainders: the tie rank decides, not the position.
    EXPECT_EQ(mix::rv_counts({1, 1, 1, 1}, 50, {3, 0, 2, 1}), (std::vector<long>{0, 1, 0, 1}));
    EXPECT_EQ(mix::rv_counts({4, 4}, 0, {0, 1}), (std::vector<long>{0, 0}));
    EXPECT_EQ(mix::rv_counts({4, 4}, 100, {0, 1}), (std::vector<long>{4, 4}));
    // Exact where floating point is not: 29% of 100 is 28.999999999999996 in doubles.
    EXPECT_EQ(mix::rv_counts({100}, 29, {0}), (std::vector<long>{29}));
    EXPECT_THROW(mix::rv_counts({1}, 101, {0}), Error);
}

TEST(Shares, SeedDecidesWhichVehiclesNotHowMany) {
    std::vector<std::size_t> group_of;
    for (std::size_t i = 0; i < 400; ++i) group_of.push_back(i % 7);
    auto a = mix::choose_rvs(group_of, 7, 30, 1);
    auto b = mix::choose_rvs(group_of, 7, 30, 1);
    auto c = mix::choose_rvs(group_of, 7, 30, 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    for (const auto* pick : {&a, &c}) {
        EXPECT_EQ(std::count(pick->begin(), pick->end(), true), 120);  // 30% of 400
        std::vector<long> per_group(7, 0), sizes(7, 0);
        for (std::size_t i = 0; i < group_of.size(); ++i) {
            ++sizes[group_of[i]];
            per_group[group_of[i]] += (*pick)[i] ? 1 : 0;
        }
        for (int g = 0; g < 7; ++g) EXPECT_LT(std::fabs(per_group[g] - 0.3 * sizes[g]), 1.0);
    }
}

TEST(VehicleTypes, DefaultsAreIdmWithThePapersRvLimits) {
    auto hv = mix::default_hv();
    auto rv = mix::default_rv();
    EXPECT_EQ(hv.id, "hv");
    EXPECT_EQ(rv.id, "rv");
    EXPECT_EQ(*hv.find("carFollowModel"), "IDM");
    EXPECT_EQ(*rv.find("carFollowModel"), "IDM");
    EXPECT_EQ(*rv.find("accel"), "2.6");
    EXPECT_EQ(*rv.find("decel"), "4.5");
    EXPECT_NE(*hv.find("color"), *rv.find("color"));
    sumo::XmlWriter file("routes");
    mix::add_vtype(file, rv);
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_string(file.text().c_str()));
    pugi::xml_node vtype = doc.child("routes").child("vType");
    EXPECT_STREQ(vtype.attribute("id").as_string(), "rv");
    EXPECT_STREQ(vtype.attribute("carFollowModel").as_string(), "IDM");
    EXPECT_STREQ(vtype.attribute("accel").as_string(), "2.6");
    EXPECT_STREQ(vtype.attribute("decel").as_string(), "4.5");
}

TEST(VehicleTypes, ParamsOverrideAndBadOnesAreUsageErrors) {
    auto hv = mix::default_hv();
    mix::set_param(hv, "accel=2.0", "--hv-param");
    mix::set_param(hv, "sigma = 0.3", "--hv-param");
    EXPECT_EQ(*hv.find("accel"), "2.0");
    EXPECT_EQ(*hv.find("sigma"), "0.3");
    EXPECT_THROW(mix::set_param(hv, "accel", "--hv-param"), UsageError);
    EXPECT_THROW(mix::set_param(hv, "acel=2", "--hv-param"), UsageError);
    EXPECT_THROW(mix::set_param(hv, "accel=fast", "--hv-param"), UsageError);
    EXPECT_THROW(mix::set_param(hv, "decel=-1", "--hv-param"), UsageError);
    try {
        mix::set_param(hv, "acel=2", "--rv-param");
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--rv-param"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("acel"), std::string::npos);
    }
}

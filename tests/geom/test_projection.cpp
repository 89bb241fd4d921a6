// WGS 84 to network coordinates and back, against positions PROJ's own command line gives.
#include "geom/projection.hpp"

#include "core/errors.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace crossroads;
using namespace crossroads::geom;

namespace {

// data/fixtures/sites/corridor.net.xml: UTM 16N, network x/y = UTM x/y - (656600, 3877850).
const net::Network& corridor() {
    static net::Network net = net::Network::load(test::source_dir() / "data/fixtures/sites/corridor.net.xml");
    return net;
}

// Computed with PROJ's command line, independently of this code:
//   echo "656800 3878000" | cs2cs -f %.8f +proj=utm +zone=16 +datum=WGS84 +to +proj=longlat +datum=WGS84
constexpr double kLatA = 35.03252147, kLonA = -85.28108326;  // UTM 656800,3878000: junction A
constexpr double kLatK = 35.03242766, kLonK = -85.27447554;  // UTM 657403,3878000: the cluster of K1 and K2

}  // namespace

TEST(Projection, MatchesTheNetworkOffsetAndPROJ) {
    // Tolerance 0.05 m: the reference positions have 8 decimals (about 1 mm).
    net::Point a = project_to_network(corridor(), kLatA, kLonA);
    EXPECT_NEAR(a.x, 200.0, 0.05);
    EXPECT_NEAR(a.y, 150.0, 0.05);
    const net::Junction* j = corridor().find_junction("A");
    ASSERT_NE(j, nullptr);
    EXPECT_NEAR(a.x, j->position.x, 0.05);
    EXPECT_NEAR(a.y, j->position.y, 0.05);
    Projector projector(corridor());
    net::Point k = projector.to_network(kLatK, kLonK);
    EXPECT_NEAR(k.x, 803.0, 0.05);
    auto [lat, lon] = projector.to_geographic(k);
    EXPECT_NEAR(lat, kLatK, 1e-7);
    EXPECT_NEAR(lon, kLonK, 1e-7);
    // Any target CRS with an offset: plain UTM without one.
    Projector utm(utm_proj_string(kLatA, kLonA), 0, 0);
    net::Point u = utm.to_network(kLatA, kLonA);
    EXPECT_NEAR(u.x, 656800.0, 0.05);
    EXPECT_NEAR(u.y, 3878000.0, 0.05);
    EXPECT_EQ(utm_proj_string(35.0, -85.2), "+proj=utm +zone=16 +ellps=WGS84 +datum=WGS84 +units=m +no_defs");
    EXPECT_EQ(utm_proj_string(-33.9, 151.2), "+proj=utm +zone=56 +south +ellps=WGS84 +datum=WGS84 +units=m +no_defs");
}

TEST(Projection, ANetWithoutProjectionIsAnInputErrorNamingIt) {
    net::Network cross = net::Network::load(test::fixture_net("cross"));
    ASSERT_FALSE(cross.location().georeferenced());
    try {
        Projector projector(cross);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(cross.path().string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("has no projection"), std::string::npos) << e.what();
    }
}

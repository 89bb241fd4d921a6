#include "support.hpp"

#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>

namespace crossroads::policy::test {

const net::Network& fixture(const std::string& name) {
    static std::map<std::string, std::unique_ptr<net::Network>> cache;
    auto& slot = cache[name];
    if (!slot) {
        std::filesystem::create_directories((crossroads::test::fixture_dir() / name).parent_path());
        slot = std::make_unique<net::Network>(net::Network::load(crossroads::test::fixture_net(name)));
    }
    return *slot;
}

int S(const char* name) {
    int s = stream_from_name(name);
    EXPECT_GE(s, 0) << name;
    return s;
}

ZoneVehicle vehicle(const ControlledJunction& junction, const char* stream, double distance, bool rv, double speed,
                    double waiting, long rank) {
    ZoneVehicle v;
    v.stream = S(stream);
    v.lane = junction.stream(v.stream).lanes.empty() ? -1 : junction.stream(v.stream).lanes.front();
    v.is_rv = rv;
    v.distance = distance;
    v.speed = speed;
    v.waiting = waiting;
    v.id_rank = rank;
    return v;
}

}  // namespace crossroads::policy::test

#pragma once
// Helpers of the policy tests: fixture nets (data/fixtures/*.xml and data/fixtures/policy/*.xml)
// loaded once per test binary, and hand-made zone vehicles.
#include "net/network.hpp"
#include "policy/snapshot.hpp"
#include "policy/streams.hpp"

#include <string>

namespace crossroads::policy::test {

// "cross", "tee" (data/fixtures) or "policy/skew", "policy/five", "policy/line".
const net::Network& fixture(const std::string& name);

int S(const char* name);  // stream index by name, fails the test on a typo

// A zone vehicle on stream `stream` on the first lane of that stream that carries it.
ZoneVehicle vehicle(const ControlledJunction& junction, const char* stream, double distance, bool rv, double speed = 0,
                    double waiting = 0, long rank = 0);

}  // namespace crossroads::policy::test

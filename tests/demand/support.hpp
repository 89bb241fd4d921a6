#pragma once
// Small hand-made demand problems on the fixture chains.
#include "counts/counts.hpp"
#include "movements/movements.hpp"
#include "net/network.hpp"

#include <string>
#include <vector>

namespace crossroads::test {

// Movement rows for every movement of the given junctions (as the mapping step would give for
// a complete count), with approach bounds from Network::legs and turns from connections.
movements::MovementTable all_movements(const net::Network& net, const std::vector<std::string>& junctions);
std::vector<sites::SiteJunction> sites_of(const std::vector<std::string>& junctions);
size_t row_index(const movements::MovementTable& t, const std::string& from, const std::string& to);

}  // namespace crossroads::test

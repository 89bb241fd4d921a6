// The controller must not allocate per step once its buffers have grown (the runner calls it for
// every junction every step). Counted with a replaced global operator new in this test binary.
#include "support.hpp"

#include "policy/controller.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
    ++g_allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
// Every form that can free what these return must be replaced with them: std::stable_sort takes
// its buffer with the nothrow form, and a mismatch is what AddressSanitizer reports.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    ++g_allocations;
    return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size) {
    return operator new(size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
    return operator new(size, tag);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    std::free(p);
}

using namespace crossroads::policy;
using crossroads::policy::test::fixture;
using crossroads::policy::test::vehicle;

TEST(Allocation, NoAllocationPerStep) {
    auto j = ControlledJunction::build(fixture("cross"), "C");
    std::string mlp = "mlp:" + (crossroads::test::source_dir() / "data/fixtures/policy/tiny-mlp.json").string();
    for (const std::string& spec : {std::string("go"), std::string("queue"), mlp}) {
        for (auto obs : {ObservationSource::truth, ObservationSource::v2v}) {
            ControlOptions options;
            options.obs = obs;
            options.v2v = V2VMode::short_range;
            options.per = 0.2;
            JunctionController c(j, spec, options);
            JunctionSnapshot snap;
            const char* streams[] = {"S-C", "S-L", "N-C", "E-C", "W-L", "E-R"};
            long rank = 0;
            for (const char* s : streams)
                for (double d : {1.0, 8.0, 15.0, 22.0}) {
                    snap.zone.push_back(vehicle(j, s, d, rank % 3 != 0, rank % 2 ? 0.0 : 3.0, double(rank), rank));
                    ++rank;
                }
            snap.occupancy[0][3] = 1;
            snap.inside[0] = true;
            std::vector<Action> actions;
            std::vector<uint8_t> controlled;
            long start = g_allocations.load();
            c.step(snap, actions, controlled);           // the buffers grow here
            EXPECT_GT(g_allocations.load() - start, 0);  // the counter sees them
            long before = g_allocations.load();
            for (int k = 0; k < 100; ++k) {
                snap.time = k;
                c.step(snap, actions, controlled);
            }
            EXPECT_EQ(g_allocations.load() - before, 0) << spec << (obs == ObservationSource::v2v ? " v2v" : " truth");
            EXPECT_GT(c.counts().decisions, 0);
        }
    }
}

// Reading UTDF timing: the combined file, the separate files, and located errors.
#include "signals/utdf.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "support/fixtures.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace crossroads;

namespace {

fs::path fixture(const std::string& name) {
    return test::source_dir() / "data" / "fixtures" / "signals" / name;
}

// The cross fixture with one line replaced (1-based line number), written to a scratch file.
fs::path variant(const std::string& test_name, int line, const std::string& replacement) {
    std::string text = read_file(fixture("cross.utdf.csv"));
    std::vector<std::string> lines;
    size_t pos = 0;
    while (pos < text.size()) {
        size_t end = text.find('\n', pos);
        lines.push_back(text.substr(pos, end - pos));
        pos = end == std::string::npos ? text.size() : end + 1;
    }
    lines.at(static_cast<size_t>(line - 1)) = replacement;
    fs::path out = test::scratch_dir(test_name) / "timing.csv";
    std::ofstream f(out);
    for (const auto& l : lines) f << l << "\n";
    return out;
}

template <typename F>
InputError expect_input_error(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "expected an InputError";
    return InputError("", "none");
}

}  // namespace

TEST(Utdf, ReadsTheCombinedFile) {
    signals::Timing t = signals::read_utdf(fixture("cross.utdf.csv"));
    ASSERT_EQ(t.intersections.size(), 1u);
    const signals::Intersection* in = t.find("7");
    ASSERT_NE(in, nullptr);
    EXPECT_DOUBLE_EQ(in->plan.cycle, 90);
    EXPECT_DOUBLE_EQ(in->plan.offset, 12);
    EXPECT_EQ(in->plan.control_type, 3);
    EXPECT_EQ(in->plan.reference_phases, (std::vector<int>{2, 6}));
    EXPECT_EQ(in->lane_groups.size(), 12u);
    const signals::LaneGroup* ebl = in->find_group("EB", 'L');
    ASSERT_NE(ebl, nullptr);
    EXPECT_EQ(ebl->protected_phases, std::vector<int>{5});
    EXPECT_EQ(ebl->permitted_phases, std::vector<int>{2});
    EXPECT_EQ(ebl->origin.line, 6);  // the Phase1 row
    const signals::LaneGroup* nbl = in->find_group("NB", 'L');
    ASSERT_NE(nbl, nullptr);
    EXPECT_TRUE(nbl->protected_phases.empty());
    EXPECT_EQ(nbl->permitted_phases, std::vector<int>{8});
    EXPECT_TRUE(in->find_group("NB", 'R')->allow_rtor);
    // Phases with a BRP are kept (D3 and D7 too); only phases some group names are "used".
    EXPECT_EQ(in->phases.size(), 8u);
    EXPECT_EQ(in->used_phases(), (std::vector<int>{1, 2, 4, 5, 6, 8}));
    const signals::PhaseTiming& d6 = in->phases.at(6);
    EXPECT_EQ(d6.barrier, 1);
    EXPECT_EQ(d6.ring, 2);
    EXPECT_EQ(d6.position, 2);
    EXPECT_DOUBLE_EQ(d6.min_green, 10);
    EXPECT_DOUBLE_EQ(d6.max_green, 34);
    EXPECT_DOUBLE_EQ(d6.vehicle_extension, 3);
    EXPECT_DOUBLE_EQ(d6.yellow, 4);
    EXPECT_DOUBLE_EQ(d6.all_red, 2);
    EXPECT_DOUBLE_EQ(d6.split(), 40);
    EXPECT_DOUBLE_EQ(in->phases.at(4).vehicle_extension, 2.5);
}

TEST(Utdf, SeparateFilesReadLikeTheCombinedOne) {
    signals::Timing combined = signals::read_utdf(fixture("cross.utdf.csv"));
    signals::Timing separate = signals::read_utdf(fixture("separate"));
    EXPECT_EQ(separate.files.size(), 3u);
    const auto& a = combined.intersections.at("7");
    const auto& b = separate.intersections.at("7");
    EXPECT_DOUBLE_EQ(a.plan.cycle, b.plan.cycle);
    EXPECT_DOUBLE_EQ(a.plan.offset, b.plan.offset);
    EXPECT_EQ(a.plan.reference_phases, b.plan.reference_phases);
    ASSERT_EQ(a.lane_groups.size(), b.lane_groups.size());
    for (size_t i = 0; i < a.lane_groups.size(); ++i) {
        EXPECT_EQ(a.lane_groups[i].name(), b.lane_groups[i].name());
        EXPECT_EQ(a.lane_groups[i].protected_phases, b.lane_groups[i].protected_phases);
        EXPECT_EQ(a.lane_groups[i].permitted_phases, b.lane_groups[i].permitted_phases);
    }
    ASSERT_EQ(a.phases.size(), b.phases.size());
    for (const auto& [n, p] : a.phases) {
        EXPECT_DOUBLE_EQ(p.split(), b.phases.at(n).split()) << "phase " << n;
        EXPECT_DOUBLE_EQ(p.min_green, b.phases.at(n).min_green) << "phase " << n;
    }
}

TEST(Utdf, ANonNumericGreenNamesFileLineAndColumn) {
    fs::path file = variant("utdf_bad_number", 24, "MinGreen,7,4,ten,0,6,4,10,0,6,,,,");
    InputError e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 24);
    EXPECT_EQ(e.field(), "D2");
    EXPECT_NE(std::string(e.what()).find("MinGreen must be a number"), std::string::npos) << e.what();
    EXPECT_EQ(e.code(), ExitCode::input);
}

TEST(Utdf, AMalformedBrpIsLocated) {
    fs::path file = variant("utdf_bad_brp", 23, "BRP,7,111,112,211,212,121,12,221,222,,,,");
    InputError e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.line(), 23);
    EXPECT_EQ(e.field(), "D6");
}

TEST(Utdf, APhaseWithoutTimingIsLocatedAtTheLaneGroup) {
    // NBT is served by phase 3, whose BRP is blank.
    fs::path file = variant("utdf_missing_phase", 23, "BRP,7,111,112,,212,121,122,221,222,,,,");
    // Also point NBT at phase 3 (line 6 is the Phase1 row).
    test::write_edited(file, file, {{"Phase1,7,,8,8", "Phase1,7,,3,8"}});
    InputError e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.field(), "NBT");
    EXPECT_NE(std::string(e.what()).find("phase 3 has no BRP"), std::string::npos) << e.what();
}

TEST(Utdf, APhaseNumberThatIsNoNumber) {
    fs::path file = variant("utdf_bad_phase_number", 6, "Phase1,7,,8,x,,4,4,5,2,2,1,6,6");
    InputError e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.field(), "NBR");
}

TEST(Utdf, AMissingCycleLength) {
    fs::path file = variant("utdf_no_cycle", 15, "Lock Timings,7,1,,,,,,,,,,,");
    InputError e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.field(), "Cycle Length");
    EXPECT_NE(std::string(e.what()).find("INTID 7 has no Cycle Length"), std::string::npos) << e.what();
}

TEST(Utdf, AMissingSection) {
    fs::path file = variant("utdf_no_phases", 20, "[Volumes],,,,,,,,,,,,,");
    InputError e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_NE(std::string(e.what()).find("[Phases]"), std::string::npos) << e.what();
}

// Found by fuzz_utdf: a code beyond an int (Recall 8.9e114) was undefined behaviour in the cast.
TEST(Utdf, ACodeOutOfRangeIsLocated) {
    fs::path file = variant("utdf_huge_recall", 29, "Recall,7,0,0,0,0,08888888888888888888888888,0,0,0,,,,");
    InputError e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.line(), 29);
    EXPECT_EQ(e.field(), "D5");
    EXPECT_NE(std::string(e.what()).find("Recall must be a whole number from 0 to 9999"), std::string::npos)
        << e.what();
    file = variant("utdf_huge_reference", 17, "Reference Phase,7,1e300,,,,,,,,,,,");
    e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.line(), 17);
    EXPECT_EQ(e.code(), ExitCode::input);
    file = variant("utdf_fractional_control", 14, "Control Type,7,2.5,,,,,,,,,,,");
    e = expect_input_error([&] { signals::read_utdf(file); });
    EXPECT_EQ(e.line(), 14);
}

TEST(Utdf, AMissingFile) {
    InputError e = expect_input_error([&] { signals::read_utdf(fixture("no-such-file.csv")); });
    EXPECT_NE(std::string(e.what()).find("no-such-file.csv"), std::string::npos);
}

TEST(Utdf, ReadsTheChattanoogaSynchroFile) {
    CROSSROADS_REQUIRE_REAL_DATA();
    signals::Timing t = signals::read_utdf(test::chattanooga_dir() / "signal" / "Synchro_signal.csv");
    ASSERT_EQ(t.intersections.size(), 6u);
    for (const char* id : {"4", "8", "11", "16", "19", "22"}) {
        const signals::Intersection* in = t.find(id);
        ASSERT_NE(in, nullptr) << id;
        EXPECT_DOUBLE_EQ(in->plan.cycle, std::string(id) == "22" ? 118 : 100) << id;
        EXPECT_EQ(in->plan.reference_phases, (std::vector<int>{2, 6})) << id;
        // Synchro's splits: every ring adds up to the cycle.
        std::map<int, double> ring_sum;
        for (int p : in->used_phases()) ring_sum[in->phases.at(p).ring] += in->phases.at(p).split();
        EXPECT_NEAR(ring_sum[1], in->plan.cycle, 0.01) << id;
    }
    // INTID 16 runs phase 4 before phase 3 (BRP 211 and 212).
    EXPECT_EQ(t.find("16")->phases.at(4).position, 1);
    EXPECT_EQ(t.find("16")->phases.at(3).position, 2);
    // INTID 4: NBR is protected in phase 1 and permitted in phase 8.
    const signals::LaneGroup* nbr = t.find("4")->find_group("NB", 'R');
    ASSERT_NE(nbr, nullptr);
    EXPECT_EQ(nbr->protected_phases, std::vector<int>{1});
    EXPECT_EQ(nbr->permitted_phases, std::vector<int>{8});
    // Lane geometry: 0415 (INTID 22) westbound has a left pocket and four through lanes, the
    // right turn sharing the through; every lane group's IdealFlow is 1900 veh/h per lane.
    EXPECT_EQ(t.find("22")->lane_counts.at("WBT").lanes, 4);
    EXPECT_EQ(t.find("22")->lane_counts.at("WBT").shared, 2);
    EXPECT_DOUBLE_EQ(t.find("22")->lane_counts.at("WBL").storage_ft, 100);
    EXPECT_DOUBLE_EQ(t.ideal_flow(), 1900);
}

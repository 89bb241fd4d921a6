#include "counts/counts.hpp"
#include "counts/fields.hpp"

#include "core/errors.hpp"
#include "core/output.hpp"
#include "core/text.hpp"

#include "support/fixtures.hpp"

#include "format/csv.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

using namespace crossroads;
using namespace crossroads::counts;
namespace fs = std::filesystem;

namespace {

fs::path write_csv(const std::string& name, const std::string& text) {
    static fs::path dir = test::scratch_dir("counts");
    fs::path p = dir / name;
    std::ofstream(p) << text;
    return p;
}

// Reads `text` and returns the InputError it must raise.
InputError error_of(const std::string& name, const std::string& text, const ReadOptions& options = {}) {
    fs::path p = write_csv(name, text);
    try {
        read_counts(p, options);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), p.string());
        return e;
    }
    ADD_FAILURE() << name << ": no InputError";
    return InputError("", "none");
}

const CountRow* find(const Table& t, const std::string& site, const std::string& approach, char movement,
                     double begin) {
    for (const auto& r : t.rows)
        if (r.intersection == site && r.approach == approach && r.movement == movement && r.begin == begin) return &r;
    return nullptr;
}

bool has_warning(const Table& t, const std::string& part) {
    for (const auto& w : t.warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(Counts, ReadsTheLongForm) {
    auto p = write_csv("long.csv",
                       "intersection,approach,movement,begin,end,count\n"
                       "A,NB,L,08:00,08:15,3\n"
                       "A,NB,T,08:00,08:15,10\n"
                       "A,SB,R,08:00,08:15,0\n"
                       "A,NB,L,08:15,08:30,4\n"
                       "B,EB,T,08:00,08:15,7\n");
    Table t = read_counts(p);
    EXPECT_EQ(t.source, p.string());
    EXPECT_FALSE(t.wide);
    ASSERT_EQ(t.rows.size(), 5u);
    EXPECT_EQ(t.intersections(), (std::vector<std::string>{"A", "B"}));
    ASSERT_EQ(t.intervals().size(), 2u);
    EXPECT_EQ(t.intervals()[1], (Interval{8 * 3600 + 900, 8 * 3600 + 1800}));
    EXPECT_DOUBLE_EQ(t.total("A"), 17);
    EXPECT_DOUBLE_EQ(t.total("B"), 7);
    const CountRow* r = find(t, "A", "NB", 'T', 8 * 3600);
    ASSERT_NE(r, nullptr);
    EXPECT_DOUBLE_EQ(r->count, 10);
    EXPECT_DOUBLE_EQ(r->end, 8 * 3600 + 900);
    EXPECT_EQ(r->line, 3);
    EXPECT_TRUE(t.warnings.empty());
}

TEST(Counts, CountsThatAreAllZeroAreAnInputError) {
    // Nothing to reconstruct: such a pack had no vehicle and passed every GEH test.
    auto p = write_csv("zero.csv",
                       "intersection,approach,movement,begin,end,count\n"
                       "A,NB,L,08:00,08:15,0\nA,NB,T,08:00,08:15,0\nA,NB,T,09:00,09:15,5\n");
    ReadOptions morning;
    morning.begin = 8 * 3600;
    morning.end = 9 * 3600;
    try {
        read_counts(p, morning);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), p.string());
        EXPECT_NE(
            std::string(e.what()).find("every count inside the period 08:00-09:00 is zero (2 movement-intervals)"),
            std::string::npos)
            << e.what();
    }
    EXPECT_DOUBLE_EQ(read_counts(p).total("A"), 5);  // the whole file has a count
}

TEST(Counts, ClassTotalsAndRoadUsersThatAreNotVehiclesAreNotCounted) {
    // A vendor export with a class column: Cars and Heavy are the vehicles; Total is their sum,
    // Peds and Bikes are not motor vehicles, Motorcycles are. Summing every class read 2.3 times
    // the traffic.
    auto p = write_csv("classes.csv",
                       "intersection,approach,movement,begin,end,vehicle_class,count\n"
                       "A,NB,T,08:00,08:15,Cars,10\nA,NB,T,08:00,08:15,Heavy,2\nA,NB,T,08:00,08:15,Total,12\n"
                       "A,NB,T,08:00,08:15,Peds,5\nA,NB,T,08:00,08:15,Bikes,3\nA,NB,T,08:00,08:15,Motorcycles,1\n");
    Table t = read_counts(p);
    EXPECT_DOUBLE_EQ(t.total("A"), 13);
    std::string warnings = join(t.warnings, "\n");
    EXPECT_NE(warnings.find("dropped 12 vehicles counted under 'class Total'"), std::string::npos) << warnings;
    EXPECT_NE(warnings.find("a total of the other classes"), std::string::npos) << warnings;
    EXPECT_NE(warnings.find("'class Peds'"), std::string::npos) << warnings;
    EXPECT_NE(warnings.find("'class Bikes'"), std::string::npos) << warnings;
    // A class the user selects is counted whatever it is.
    ReadOptions totals;
    totals.vehicle_class = "Total";
    EXPECT_DOUBLE_EQ(read_counts(p, totals).total("A"), 12);
    EXPECT_EQ(class_kind("All Vehicles"), ClassKind::total);
    EXPECT_EQ(class_kind("Bicycles on Road"), ClassKind::not_vehicles);
    EXPECT_EQ(class_kind("Motorbikes"), ClassKind::vehicles);
    EXPECT_EQ(class_kind("Single-Unit Trucks"), ClassKind::vehicles);
}

TEST(Counts, TimesAsSpreadsheetsAndDatabasesWriteThem) {
    // "4:00 PM" (a spreadsheet's time format) and "2024-05-14T16:00:00" (ISO 8601, a database
    // export) were refused; an end at midnight after a later begin is 24:00 (12:00 AM, 00:00, the
    // next day's 00:00), and the date a timestamp gives is the row's, so two days need --date.
    const std::string header = "intersection,approach,movement,begin,end,count\n";
    Table pm = read_counts(write_csv("ampm.csv", header + "A,NB,T,4:00 PM,4:15 PM,3\nA,NB,T,11:45 PM,12:00 AM,1\n"));
    ASSERT_EQ(pm.rows.size(), 2u);
    EXPECT_DOUBLE_EQ(pm.rows[0].begin, 16 * 3600);
    EXPECT_DOUBLE_EQ(pm.rows[0].end, 16.25 * 3600);
    EXPECT_DOUBLE_EQ(pm.rows[1].end, 24 * 3600);
    Table iso = read_counts(write_csv("iso.csv", header + "A,NB,T,2024-05-14T23:45:00,2024-05-15T00:00:00,2\n"));
    ASSERT_EQ(iso.rows.size(), 1u);
    EXPECT_DOUBLE_EQ(iso.rows[0].begin, 23.75 * 3600);
    EXPECT_DOUBLE_EQ(iso.rows[0].end, 24 * 3600);
    const std::string two_days =
        header + "A,NB,T,2024-05-14 08:00,2024-05-14 08:15,2\nA,NB,T,2024-05-15 08:00,2024-05-15 08:15,5\n";
    auto e = error_of("days.csv", two_days);
    EXPECT_EQ(e.field(), "begin");
    EXPECT_NE(std::string(e.what()).find("2 dates (2024-05-14, 2024-05-15)"), std::string::npos) << e.what();
    ReadOptions day;
    day.date = "2024-05-15";
    EXPECT_DOUBLE_EQ(read_counts(write_csv("days.csv", two_days), day).total("A"), 5);
}

TEST(Counts, TimesWrittenAsHhmmAreRefusedNotReadAsSeconds) {
    // "0700" is 700 s: the rows were read as 15-second intervals after midnight.
    auto hhmm = write_csv("hhmm.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,0700,0715,3\n");
    try {
        read_counts(hhmm);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.field(), "begin");
        EXPECT_NE(std::string(e.what()).find("is 15 s long"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("write 07:00, not 0700"), std::string::npos) << e.what();
    }
    // Seconds past a day are no time of day.
    auto late = write_csv("late.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,90000,90900,3\n");
    EXPECT_THROW(read_counts(late), InputError);
    auto seconds = write_csv("seconds.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,25200,26100,3\n");
    EXPECT_DOUBLE_EQ(read_counts(seconds).rows.front().begin, 7 * 3600);
}

TEST(Counts, LongCsvRoundTrips) {
    auto p = write_csv("round.csv",
                       "site,approach,movement,start,end,volume\n"
                       "A,Northbound,Left,23:45,24:00,3\n"
                       "A,eastbound,thru,23:45,24:00,12\n");
    Table t = read_counts(p);
    std::string csv = to_long_csv(t);
    EXPECT_EQ(csv,
              "intersection,approach,movement,begin,end,count\n"
              "A,EB,T,23:45,24:00,12\n"
              "A,NB,L,23:45,24:00,3\n");
    Table again = read_counts(write_csv("round2.csv", csv));
    ASSERT_EQ(again.rows.size(), t.rows.size());
    for (size_t i = 0; i < t.rows.size(); ++i) {
        EXPECT_EQ(again.rows[i].approach, t.rows[i].approach);
        EXPECT_EQ(again.rows[i].movement, t.rows[i].movement);
        EXPECT_DOUBLE_EQ(again.rows[i].begin, t.rows[i].begin);
        EXPECT_DOUBLE_EQ(again.rows[i].end, 86400);
        EXPECT_DOUBLE_EQ(again.rows[i].count, t.rows[i].count);
    }
}

TEST(Counts, EveryColumnAliasIsAccepted) {
    const std::vector<std::string> sites{"intersection", "intersection_id", "site", "site_id", "Intersection ID"};
    const std::vector<std::string> begins{"begin", "interval_start", "start", "time", "Interval Start"};
    const std::vector<std::string> ends{"end", "interval_end", "END"};
    const std::vector<std::string> counts{"count", "volume", "vehicles", "Volume"};
    int n = 0;
    for (const auto& s : sites)
        for (const auto& b : begins)
            for (const auto& e : ends)
                for (const auto& c : counts) {
                    std::string text = s + ",approach,movement," + b + "," + e + "," + c + "\nX,WB,R,07:00,07:15,5\n";
                    Table t = read_counts(write_csv("alias.csv", text));
                    ASSERT_EQ(t.rows.size(), 1u) << text;
                    EXPECT_EQ(t.rows[0].intersection, "X");
                    EXPECT_EQ(t.rows[0].approach, "WB");
                    EXPECT_EQ(t.rows[0].movement, 'R');
                    EXPECT_DOUBLE_EQ(t.rows[0].begin, 7 * 3600);
                    EXPECT_DOUBLE_EQ(t.rows[0].end, 7 * 3600 + 900);
                    EXPECT_DOUBLE_EQ(t.rows[0].count, 5);
                    ++n;
                }
    EXPECT_EQ(n, 5 * 5 * 3 * 4);
}

TEST(Counts, ApproachSpellings) {
    const std::map<std::string, std::string> cases{{"NB", "NB"},
                                                   {"sb", "SB"},
                                                   {"Eb", "EB"},
                                                   {"WB", "WB"},
                                                   {"NE", "NE"},
                                                   {"nw", "NW"},
                                                   {"SE", "SE"},
                                                   {"SW", "SW"},
                                                   {"Northbound", "NB"},
                                                   {"SOUTHBOUND", "SB"},
                                                   {"eastbound", "EB"},
                                                   {"Westbound", "WB"},
                                                   {"Northeastbound", "NE"},
                                                   {"Northwestbound", "NW"},
                                                   {"southeastbound", "SE"},
                                                   {"Southwestbound", "SW"},
                                                   {" North-eastbound ", "NE"},
                                                   // by the leg it arrives on: from the north, southbound
                                                   {"From North", "SB"},
                                                   {"from_south", "NB"},
                                                   {"North Leg", "SB"},
                                                   {"W Leg", "EB"},
                                                   {"From Northeast", "SW"}};
    for (const auto& [text, canonical] : cases) {
        auto a = parse_approach(text);
        ASSERT_TRUE(a) << text;
        EXPECT_EQ(*a, canonical) << text;
    }
    for (const char* bad : {"", "N", "North", "North Approach", "Nortbound", "Unassigned", "NBX", "From"})
        EXPECT_FALSE(parse_approach(bad)) << bad;
}

TEST(Counts, MovementSpellings) {
    const std::map<std::string, char> cases{{"L", 'L'},     {"t", 'T'},      {"R", 'R'},       {"u", 'U'},
                                            {"Left", 'L'},  {"Thru", 'T'},   {"THROUGH", 'T'}, {"Straight", 'T'},
                                            {"right", 'R'}, {"U-turn", 'U'}, {"UTurn", 'U'},   {"U-Turn", 'U'},
                                            {"C", 'T'}};
    for (const auto& [text, letter] : cases) {
        auto m = parse_movement(text);
        ASSERT_TRUE(m) << text;
        EXPECT_EQ(*m, letter) << text;
    }
    for (const char* bad : {"", "X", "Lft", "Total", "LT"}) EXPECT_FALSE(parse_movement(bad)) << bad;
}

TEST(Counts, SpellingsInAFile) {
    Table t = read_counts(write_csv("spell.csv",
                                    "intersection,approach,movement,begin,end,count\n"
                                    "A,Southwestbound,U-turn,08:00,08:15,1\n"
                                    "A,northbound,C,08:00,08:15,2\n"
                                    "A,NE,Straight,08:00,08:15,4\n"));
    ASSERT_EQ(t.rows.size(), 3u);
    EXPECT_DOUBLE_EQ(find(t, "A", "SW", 'U', 28800)->count, 1);
    EXPECT_DOUBLE_EQ(find(t, "A", "NB", 'T', 28800)->count, 2);
    EXPECT_DOUBLE_EQ(find(t, "A", "NE", 'T', 28800)->count, 4);
}

TEST(Counts, WideLabels) {
    EXPECT_EQ(parse_wide_label("NBL"), (std::pair<std::string, char>{"NB", 'L'}));
    EXPECT_EQ(parse_wide_label("WBU"), (std::pair<std::string, char>{"WB", 'U'}));
    EXPECT_EQ(parse_wide_label("SEBT"), (std::pair<std::string, char>{"SE", 'T'}));
    EXPECT_EQ(parse_wide_label("NE_R"), (std::pair<std::string, char>{"NE", 'R'}));
    EXPECT_EQ(parse_wide_label("Northbound Thru"), (std::pair<std::string, char>{"NB", 'T'}));
    EXPECT_EQ(parse_wide_label("Eastbound U-turn"), (std::pair<std::string, char>{"EB", 'U'}));
    EXPECT_FALSE(parse_wide_label("UnassignedT"));
    EXPECT_FALSE(parse_wide_label("Total"));
    EXPECT_FALSE(parse_wide_label("NB"));
}

TEST(Counts, ReadsTheWideFormAndDropsUnassignedColumnsWithTheirVolume) {
    Table t = read_counts(write_csv("wide.csv",
                                    "intersection,begin,end,NBL,NBT,NBR,NBU,SBL,SBT,EBT,WBT,UnassignedT,UnassignedL\n"
                                    "A,16:00,16:15,1,20,3,0,2,18,40,35,100,7\n"
                                    "A,16:15,16:30,2,22,,0,3,19,41,36,120,0\n"
                                    "B,16:00,16:15,5,5,5,5,5,5,5,5,1,1\n"));
    EXPECT_TRUE(t.wide);
    // A: 8 movements in the first interval, 7 in the second (the blank NBR is no row), B: 8.
    EXPECT_EQ(t.rows.size(), 8u + 7u + 8u);
    EXPECT_DOUBLE_EQ(find(t, "A", "NB", 'T', 16 * 3600 + 900)->count, 22);
    EXPECT_EQ(find(t, "A", "NB", 'R', 16 * 3600 + 900), nullptr);
    EXPECT_DOUBLE_EQ(find(t, "A", "NB", 'U', 16 * 3600)->count, 0);
    EXPECT_DOUBLE_EQ(t.total("A"), 1 + 20 + 3 + 0 + 2 + 18 + 40 + 35 + 2 + 22 + 0 + 3 + 19 + 41 + 36);
    EXPECT_DOUBLE_EQ(t.total("B"), 40);
    // Dropped per intersection and label, with the vehicles each held.
    ASSERT_EQ(t.dropped.size(), 4u);
    std::map<std::pair<std::string, std::string>, double> dropped;
    for (const auto& d : t.dropped) dropped[{d.intersection, d.label}] = d.vehicles;
    EXPECT_DOUBLE_EQ((dropped[{"A", "UnassignedT"}]), 220);
    EXPECT_DOUBLE_EQ((dropped[{"A", "UnassignedL"}]), 7);
    EXPECT_DOUBLE_EQ((dropped[{"B", "UnassignedT"}]), 1);
    EXPECT_TRUE(has_warning(t, "intersection 'A': dropped 220 vehicles counted under 'UnassignedT'"));
    EXPECT_TRUE(has_warning(t, "intersection 'B': dropped 1 vehicles counted under 'UnassignedL'"));
}

TEST(Counts, WideFormErrors) {
    auto e = error_of("wide_bad.csv", "intersection,begin,end,NBL,NBX\nA,08:00,08:15,1,2\n");
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.field(), "NBX");
    e = error_of("wide_neg.csv", "intersection,begin,end,NBL,NBT\nA,08:00,08:15,1,-2\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "NBT");
    EXPECT_NE(std::string(e.what()).find("negative"), std::string::npos);
    e = error_of("wide_nosite.csv", "intersecton,begin,end,NBL\nA,08:00,08:15,1\n");
    EXPECT_EQ(e.field(), "intersection");
    EXPECT_NE(std::string(e.what()).find("did you mean 'intersection'"), std::string::npos) << e.what();
}

TEST(Counts, UnassignedApproachIsDroppedWithAWarningPerIntersection) {
    Table t = read_counts(write_csv("unassigned.csv",
                                    "intersection,approach,movement,begin,end,count\n"
                                    "A,Northbound,T,08:00,08:15,10\n"
                                    "A,Unassigned,T,08:00,08:15,500\n"
                                    "A,Unassigned,L,08:00,08:15,25\n"
                                    "B,Unassigned,T,08:00,08:15,9\n"
                                    "B,EB,Total,08:00,08:15,99\n"
                                    "B,EB,T,08:00,08:15,3\n"));
    EXPECT_DOUBLE_EQ(t.total("A"), 10);
    EXPECT_DOUBLE_EQ(t.total("B"), 3);
    EXPECT_TRUE(has_warning(t, "intersection 'A': dropped 525 vehicles counted under 'Unassigned'"))
        << t.warnings.size();
    EXPECT_TRUE(has_warning(t, "intersection 'B': dropped 9 vehicles counted under 'Unassigned'"));
    EXPECT_TRUE(has_warning(t, "intersection 'B': dropped 99 vehicles counted under 'EB Total'"));
}

TEST(Counts, VehicleClassesAreSummedOrFiltered) {
    std::string text =
        "intersection,approach,movement,begin,end,count,vehicle_class\n"
        "A,NB,T,08:00,08:15,10,car\n"
        "A,NB,T,08:00,08:15,2,truck\n"
        "A,NB,L,08:00,08:15,1,Car\n"
        "A,NB,L,08:00,08:15,4,truck\n";
    Table all = read_counts(write_csv("classes.csv", text));
    ASSERT_EQ(all.rows.size(), 2u);
    EXPECT_DOUBLE_EQ(find(all, "A", "NB", 'T', 28800)->count, 12);
    EXPECT_DOUBLE_EQ(find(all, "A", "NB", 'L', 28800)->count, 5);
    EXPECT_EQ(find(all, "A", "NB", 'T', 28800)->line, 2);
    ReadOptions cars;
    cars.vehicle_class = "car";  // any case
    Table car = read_counts(write_csv("classes.csv", text), cars);
    ASSERT_EQ(car.rows.size(), 2u);
    EXPECT_DOUBLE_EQ(find(car, "A", "NB", 'T', 28800)->count, 10);
    EXPECT_DOUBLE_EQ(find(car, "A", "NB", 'L', 28800)->count, 1);
    ReadOptions bikes;
    bikes.vehicle_class = "bike";
    auto e = error_of("classes.csv", text, bikes);
    EXPECT_EQ(e.field(), "vehicle_class");
    auto no_column = error_of("noclass.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,0,900,1\n", cars);
    EXPECT_EQ(no_column.field(), "vehicle_class");
}

// A row given twice would count its vehicles twice: refused with both lines (issue 12, finding 5),
// in either spelling, in the wide form, for a dropped label and within one vehicle class.
TEST(Counts, DuplicateRowsAreRefusedWithBothLines) {
    auto e = error_of("dup.csv",
                      "intersection,approach,movement,begin,end,count\n"
                      "A,NB,T,08:00,08:15,10\n"
                      "A,NB,L,08:00,08:15,2\n"
                      "A,Northbound,Thru,08:00,08:15,5\n");
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.field(), "count");
    EXPECT_EQ(e.detail(),
              "intersection 'A': NB T 08:00-08:15 is counted twice, on lines 2 and 4; remove the duplicate "
              "row (rows that differ by vehicle class need a vehicle_class column)");
    auto wide = error_of("dup-wide.csv",
                         "intersection,begin,end,NBT,NBL\nA,08:00,08:15,1,2\nA,08:15,08:30,1,2\nA,08:00,08:15,3,4\n");
    EXPECT_EQ(wide.line(), 4);
    EXPECT_NE(wide.detail().find("on lines 2 and 4"), std::string::npos);
    auto dropped = error_of("dup-unassigned.csv",
                            "intersection,approach,movement,begin,end,count\nA,NB,T,0,900,1\nA,Unassigned,T,0,900,5\n"
                            "A,Unassigned,T,0,900,5\n");
    EXPECT_EQ(dropped.line(), 4);
    auto classes =
        error_of("dup-class.csv",
                 "intersection,approach,movement,begin,end,count,class\nA,NB,T,0,900,1,car\nA,NB,T,0,900,2,bus\n"
                 "A,NB,T,0,900,1,Car\n");
    EXPECT_EQ(classes.line(), 4);
    EXPECT_NE(classes.detail().find("(class 'Car') is counted twice, on lines 2 and 4"), std::string::npos);
}

// Sites counted in 5-minute intervals among 15-minute ones are summed to 15 minutes (issue 12,
// finding 2: mixed lengths gave duplicate vehicle ids and 57% more vehicles).
TEST(Counts, ShorterIntervalsAreSummedToTheLongestWithAWarning) {
    std::string text =
        "intersection,approach,movement,begin,end,count\n"
        "A,NB,T,08:00,08:15,30\n"
        "A,NB,T,08:15,08:30,33\n";
    for (int m = 0; m < 30; m += 5)
        text += "B,EB,L," + format_time_of_day(28800 + m * 60) + "," + format_time_of_day(28800 + (m + 5) * 60) + "," +
                std::to_string(m / 5 + 1) + "\n";
    Table t = read_counts(write_csv("mixed.csv", text));
    ASSERT_EQ(t.intervals().size(), 2u);
    EXPECT_EQ(t.intervals()[1].begin, 29700);
    EXPECT_EQ(t.intervals()[1].end, 30600);
    ASSERT_EQ(t.rows.size(), 4u);
    EXPECT_DOUBLE_EQ(find(t, "B", "EB", 'L', 28800)->count, 1 + 2 + 3);
    EXPECT_DOUBLE_EQ(find(t, "B", "EB", 'L', 29700)->count, 4 + 5 + 6);
    EXPECT_EQ(find(t, "B", "EB", 'L', 29700)->line, 7);
    EXPECT_DOUBLE_EQ(t.total("B"), 21);
    EXPECT_TRUE(has_warning(t,
                            "intersection 'B': its 6 shorter intervals are summed to the 15-minute intervals of "
                            "intersection 'A' (08:00-08:15, line 2) (2 intervals after summing)"));
}

TEST(Counts, AnIntervalOnlyPartlyCountedIsLeftOutWithAWarning) {
    Table t = read_counts(write_csv("partial.csv",
                                    "intersection,approach,movement,begin,end,count\n"
                                    "A,NB,T,08:00,08:15,30\nA,NB,T,08:15,08:30,30\n"
                                    "B,EB,L,08:00,08:05,1\nB,EB,L,08:05,08:10,1\nB,EB,L,08:10,08:15,1\n"
                                    "B,EB,L,08:15,08:20,1\n"));
    EXPECT_DOUBLE_EQ(t.total("B"), 3);
    EXPECT_EQ(find(t, "B", "EB", 'L', 29700), nullptr);
    EXPECT_TRUE(has_warning(
        t, "intersection 'B': the 15-minute interval 08:15-08:30 is counted for only 5 minutes of it; left out"));
}

TEST(Counts, IntervalsWithoutACommonGridAreRefused) {
    auto ten = error_of("ten.csv",
                        "intersection,approach,movement,begin,end,count\n"
                        "A,NB,T,08:00,08:15,30\n"
                        "B,EB,L,08:00,08:10,3\n");
    EXPECT_EQ(ten.line(), 3);
    EXPECT_EQ(ten.field(), "begin");
    EXPECT_NE(ten.detail().find("intersection 'B' is counted in 10-minute intervals (08:00-08:10) and intersection 'A' "
                                "(08:00-08:15, line 2) in 15-minute ones"),
              std::string::npos)
        << ten.detail();
    // One site's clock 5 minutes late: its 15-minute intervals start on another grid.
    auto shifted = error_of("shifted.csv",
                            "intersection,approach,movement,begin,end,count\n"
                            "A,NB,T,08:00,08:15,30\nA,NB,T,08:15,08:30,30\n"
                            "B,EB,L,08:05,08:20,3\nB,EB,L,08:20,08:35,3\n");
    EXPECT_EQ(shifted.line(), 4);
    EXPECT_NE(
        shifted.detail().find("intersection 'B': interval 08:05-08:20 does not line up with the 15-minute intervals "
                              "of intersection 'A' (08:00-08:15, line 2)"),
        std::string::npos)
        << shifted.detail();
    // A 5-minute interval across the end of a 15-minute one cannot be summed into either.
    auto straddling = error_of("straddling.csv",
                               "intersection,approach,movement,begin,end,count\n"
                               "A,NB,T,08:00,08:15,30\nB,EB,L,08:10,08:20,3\n");
    EXPECT_EQ(straddling.line(), 3);
}

// A count over the cap is refused at its row, before it sizes anything (issue 12, finding 3:
// 1e9 grew reconstruct by 170 MB/s); one above a lane's saturation flow is warned about.
TEST(Counts, ImpossibleCountsAreRefusedAndImplausibleOnesWarned) {
    for (const char* value : {"1e9", "1e308", "10001"}) {
        auto e =
            error_of("cap.csv", std::string("intersection,approach,movement,begin,end,count\nA,NB,T,08:00,08:15,1\n"
                                            "A,NB,L,08:00,08:15,") +
                                    value + "\n");
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.field(), "count");
        EXPECT_EQ(e.detail(), "count '" + std::string(value) +
                                  "' is impossible: more than 40000 vehicles per hour (10000 in "
                                  "this interval) on one movement; the cap is documented in docs/formats.md");
    }
    // 10000 in 15 minutes is at the cap; a whole day may hold 24 times as many per movement.
    EXPECT_NO_THROW(read_counts(
        write_csv("at-cap.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,08:00,08:15,10000\n")));
    EXPECT_NO_THROW(read_counts(
        write_csv("day.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,00:00,24:00,900000\n")));
    Table t = read_counts(write_csv("busy.csv",
                                    "intersection,approach,movement,begin,end,count\n"
                                    "A,NB,T,08:00,08:15,475\nA,NB,T,08:15,08:30,600\nA,NB,T,08:30,08:45,500\n"
                                    "A,NB,L,08:00,08:15,476\n"));
    EXPECT_TRUE(
        has_warning(t,
                    "intersection 'A': NB T counts 600 vehicles in 08:15-08:30 (line 3), 2400 per hour: more than "
                    "one lane's saturation flow (1900 veh/h), and so do 1 more of its intervals; plausible only if "
                    "the movement has several lanes"));
    EXPECT_TRUE(has_warning(t, "intersection 'A': NB L counts 476 vehicles in 08:00-08:15 (line 5), 1904 per hour"));
    EXPECT_EQ(t.warnings.size(), 2u);
}

// Not a CSV text file: one message that says what the file is (issue 12, finding 8).
TEST(Counts, WorkbooksAndUtf16FilesAreNamedAsSuch) {
    fs::path dir = test::source_dir() / "data/fixtures/counts";
    auto message = [](const fs::path& p) {
        try {
            read_counts(p);
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), p.string());
            return e.detail();
        }
        return std::string("no InputError");
    };
    EXPECT_EQ(
        message(dir / "utf16.csv"),
        "utf16.csv looks like a UTF-16 text file, not a CSV text file; save it as CSV UTF-8 (comma-separated) instead");
    EXPECT_EQ(message(dir / "utf16-nobom.csv").substr(0, 47), "utf16-nobom.csv looks like a UTF-16 text file, ");
    // An OLE2 file is read as a workbook (a GRIDSMART export, counts/workbook.hpp): this one is no
    // valid compound file.
    EXPECT_NE(message(dir / "workbook.xls").find("a damaged OLE2 compound file"), std::string::npos);
    EXPECT_NE(message(dir / "workbook.xlsx").find("looks like a zip archive such as an Excel .xlsx"),
              std::string::npos);
    EXPECT_NE(message(dir / "binary.csv").find("looks like binary data, not a CSV text file"), std::string::npos);
}

// A 1 MB field is quoted cut to 60 bytes, not echoed whole.
TEST(Counts, AHugeFieldIsNotEchoedWhole) {
    std::string huge(1 << 20, '7');
    huge[0] = 'x';
    auto e =
        error_of("huge-field.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,08:00,08:15," + huge + "\n");
    EXPECT_LT(std::string(e.what()).size(), 400u);
    EXPECT_NE(e.detail().find("...' (1048576 bytes)"), std::string::npos);
    auto header = error_of("huge-header.csv", "intersection,begin,end," + huge + "\nA,08:00,08:15,1\n");
    EXPECT_LT(std::string(header.what()).size(), 1200u);
}

TEST(Counts, OptionalColumnsFillNamesAndPositions) {
    Table t = read_counts(write_csv(
        "optional.csv",
        "intersection_id,intersection_name,date,interval_start,interval_end,approach,movement,count,lat,lon\n"
        "0412,\"Shallowford Rd & Amin Dr, west\",7/11/2023,00:00,00:15,Northbound,R,3,35.0433169,-85.1581401\n"
        "0413,I-75 SB,7/11/2023,00:00,00:15,Eastbound,T,4,35.0428949,-85.1569073\n"));
    EXPECT_EQ(t.names.at("0412"), "Shallowford Rd & Amin Dr, west");
    EXPECT_EQ(t.names.at("0413"), "I-75 SB");
    ASSERT_EQ(t.positions.size(), 2u);
    EXPECT_NEAR(t.positions.at("0412").first, 35.0433169, 1e-9);
    EXPECT_NEAR(t.positions.at("0412").second, -85.1581401, 1e-9);
    EXPECT_TRUE(t.warnings.empty());
}

TEST(Counts, UnknownExtraColumnsAreReportedNotSilent) {
    Table t = read_counts(
        write_csv("extra.csv", "intersection,approach,movement,begin,end,count,notes\nA,NB,T,0,900,1,ok\n"));
    EXPECT_TRUE(has_warning(t, "column 'notes' is not a counts column; ignored"));
}

TEST(Counts, TimeForms) {
    Table t = read_counts(write_csv("times.csv",
                                    "intersection,approach,movement,begin,end,count\n"
                                    "A,NB,T,0,900,1\n"
                                    "A,NB,T,00:15:00,00:30,1\n"
                                    "A,NB,T,00:30,2700,1\n"
                                    "A,NB,T,23:45,24:00,1\n"));
    auto iv = t.intervals();
    ASSERT_EQ(iv.size(), 4u);
    EXPECT_EQ(iv[0], (Interval{0, 900}));
    EXPECT_EQ(iv[1], (Interval{900, 1800}));
    EXPECT_EQ(iv[2], (Interval{1800, 2700}));
    EXPECT_EQ(iv[3], (Interval{85500, 86400}));
    // The hole 00:45-23:45 is a gap: allowed, reported.
    EXPECT_TRUE(has_warning(t, "intersection 'A': no counts from 00:45 to 23:45"))
        << (t.warnings.empty() ? "" : t.warnings[0]);
}

TEST(Counts, PeriodSelection) {
    std::string text =
        "intersection,approach,movement,begin,end,count\n"
        "A,NB,T,15:45,16:00,1\n"
        "A,NB,T,16:00,16:15,2\n"
        "A,NB,T,16:15,16:30,4\n"
        "A,NB,T,16:30,17:00,8\n"
        "A,NB,T,17:00,17:15,16\n";
    ReadOptions o;
    o.begin = 16 * 3600;
    o.end = 16 * 3600 + 2700;  // 16:45: the half-hour interval 16:30-17:00 straddles it
    Table t = read_counts(write_csv("period.csv", text), o);
    EXPECT_DOUBLE_EQ(t.total("A"), 6);
    EXPECT_EQ(t.intervals().size(), 2u);
    EXPECT_TRUE(has_warning(t, "interval 16:30-17:00 (line 5) straddles the selected period"));
    ReadOptions none;
    none.begin = 20 * 3600;
    none.end = 21 * 3600;
    auto e = error_of("period.csv", text, none);
    EXPECT_NE(std::string(e.what()).find("no counted movement inside the period 20:00-21:00"), std::string::npos)
        << e.what();
}

TEST(Counts, SeveralDatesNeedASelection) {
    std::string text =
        "intersection,date,approach,movement,begin,end,count\n"
        "A,7/11/2023,NB,T,08:00,08:15,1\n"
        "A,7/12/2023,NB,T,08:00,08:15,2\n";
    auto e = error_of("dates.csv", text);
    EXPECT_EQ(e.field(), "date");
    ReadOptions o;
    o.date = "7/12/2023";
    Table t = read_counts(write_csv("dates.csv", text), o);
    EXPECT_DOUBLE_EQ(t.total("A"), 2);
    o.date = "7/13/2023";
    auto absent = error_of("dates.csv", text, o);
    EXPECT_EQ(absent.field(), "date");
    EXPECT_NE(std::string(absent.what()).find("no row has the date '7/13/2023' (the file has 7/11/2023, 7/12/2023)"),
              std::string::npos)
        << absent.what();
}

TEST(Counts, ADateForAFileWithoutDatesIsWarnedAndEveryRowRead) {
    ReadOptions o;
    o.date = "7/12/2023";
    Table t = read_counts(write_csv("undated.csv",
                                    "intersection,approach,movement,begin,end,count\n"
                                    "A,NB,T,08:00,08:15,3\n"),
                          o);
    EXPECT_DOUBLE_EQ(t.total("A"), 3);
    ASSERT_FALSE(t.warnings.empty());
    EXPECT_NE(t.warnings.front().find("gives no dates, so --date 7/12/2023 does not apply"), std::string::npos)
        << t.warnings.front();
}

TEST(Counts, MissingOrMisspeltColumnsSuggestTheAcceptedName) {
    struct Case {
        std::string header;
        std::string field;
        std::string hint;
    };
    const std::vector<Case> cases{
        {"intersection,aproach,movement,begin,end,count", "approach",
         "the header has 'aproach': did you mean 'approach'?"},
        {"intersection,approach,movment,begin,end,count", "movement", "did you mean 'movement'?"},
        {"intersection,approach,movement,begin,end,cuont", "count", "did you mean 'count'?"},
        {"intersection,approach,movement,interval_strat,end,count", "begin", "did you mean 'interval_start'?"},
        {"intersection,approach,movement,begin,ending,count", "end", ""},
        {"intersectionid,approach,movement,begin,end,count", "intersection", "did you mean 'intersection_id'?"},
        {"approach,movement,begin,end,count", "intersection", "the header is: approach,movement,begin,end,count"},
    };
    for (const auto& c : cases) {
        auto e = error_of("missing.csv", c.header + "\nA,NB,T,08:00,08:15,1\n");
        EXPECT_EQ(e.line(), 1) << c.header;
        EXPECT_EQ(e.field(), c.field) << c.header;
        EXPECT_NE(std::string(e.what()).find("missing column '" + c.field + "'"), std::string::npos) << e.what();
        if (!c.hint.empty()) {
            EXPECT_NE(std::string(e.what()).find(c.hint), std::string::npos) << e.what();
        }
    }
}

TEST(Counts, BadValuesAreLocated) {
    const std::string header = "intersection,approach,movement,interval_start,interval_end,volume\n";
    struct Case {
        std::string row;
        std::string field;
        std::string message;
    };
    const std::vector<Case> cases{
        {"A,NB,T,08:00,08:15,-3", "volume", "negative count -3"},
        {"A,NB,T,08:00,08:15,many", "volume", "expected a non-negative integer number of vehicles, got 'many'"},
        {"A,NB,T,08:00,08:15,", "volume", "expected a non-negative integer"},
        {"A,NB,T,08:00,08:15,2.5", "volume", "expected a whole number of vehicles, got '2.5'"},
        {"A,NB,T,8h00,08:15,1", "interval_start", "expected a time of day as HH:MM, HH:MM:SS, H:MM AM/PM or seconds"},
        {"A,NB,T,08:00,24:15,1", "interval_end", "got '24:15'"},
        {"A,NB,T,08:00,08:61,1", "interval_end", "got '08:61'"},
        {"A,NB,T,08:15,08:00,1", "interval_end", "the interval ends at 08:00, not after its begin 08:15"},
        {"A,NB,T,08:15,08:15,1", "interval_end", "not after its begin"},
        {"A,Nortbound,T,08:00,08:15,1", "approach", "unknown approach 'Nortbound'; expected an approach bound"},
        {"A,NB,Lft,08:00,08:15,1", "movement", "unknown movement 'Lft'"},
        {",NB,T,08:00,08:15,1", "intersection", "empty intersection id"},
    };
    for (const auto& c : cases) {
        auto e = error_of("bad.csv", header + "A,NB,T,07:45,08:00,1\n" + c.row + "\n");
        EXPECT_EQ(e.line(), 3) << c.row;
        EXPECT_EQ(e.field(), c.field) << c.row;
        EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
    auto hint = error_of("hint.csv", header + "A,Nortbound,T,08:00,08:15,1\n");
    EXPECT_NE(std::string(hint.what()).find("did you mean 'Northbound'?"), std::string::npos) << hint.what();
    auto what = std::string(error_of("what.csv", header + "A,NB,T,08:00,08:15,-1\n").what());
    EXPECT_NE(what.find("what.csv:2: column 'volume': negative count"), std::string::npos) << what;
}

TEST(Counts, OverlappingIntervalsNameBothLines) {
    auto e = error_of("overlap.csv",
                      "intersection,approach,movement,begin,end,count\n"
                      "A,NB,T,08:00,08:15,1\n"
                      "B,NB,T,08:05,08:20,1\n"  // another site: no overlap
                      "A,NB,L,08:00,08:15,1\n"  // the same interval: fine
                      "A,NB,T,08:10,08:25,1\n");
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.field(), "begin");
    std::string what = e.what();
    EXPECT_NE(what.find("intersection 'A': interval 08:10-08:25 (line 5) overlaps 08:00-08:15 (line 2)"),
              std::string::npos)
        << what;
}

TEST(Counts, RowsWithTheWrongNumberOfFields) {
    auto e = error_of("short.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,08:00\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "end");
    auto quote = error_of("quote.csv", "intersection,approach,movement,begin,end,count\n\"A,NB,T,08:00,08:15,1\n");
    EXPECT_EQ(quote.line(), 2);
    auto empty = error_of("empty.csv", "");
    EXPECT_NE(std::string(empty.what()).find("empty"), std::string::npos);
    EXPECT_THROW(read_counts(test::scratch_dir("counts-missing") / "nope.csv"), InputError);
}

TEST(Counts, PositionErrors) {
    const std::string header = "intersection,approach,movement,begin,end,count,lat,lon\n";
    auto e = error_of("lat_range.csv", header + "A,NB,T,0,900,1,95.0,-85\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "lat");
    e = error_of("lon_text.csv", header + "A,NB,T,0,900,1,35.0,east\n");
    EXPECT_EQ(e.field(), "lon");
    e = error_of("moved.csv", header + "A,NB,T,0,900,1,35.0,-85.0\nA,NB,L,0,900,1,35.01,-85.0\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("another position"), std::string::npos);
    e = error_of("half.csv", "intersection,approach,movement,begin,end,count,lat\nA,NB,T,0,900,1,35\n");
    EXPECT_EQ(e.field(), "lon");
}

TEST(Counts, HeaderProblems) {
    auto e = error_of("semicolon.csv", "intersection;approach;movement;begin;end;count\nA;NB;T;0;900;1\n");
    EXPECT_NE(std::string(e.what()).find("separated by ';'"), std::string::npos);
    e = error_of("tabs.csv", "intersection\tapproach\tmovement\tbegin\tend\tcount\nA\tNB\tT\t0\t900\t1\n");
    EXPECT_NE(std::string(e.what()).find("separated by tabs; expected a comma-separated file"), std::string::npos)
        << e.what();
    e = error_of("twice.csv", "intersection,site,approach,movement,begin,end,count\nA,A,NB,T,0,900,1\n");
    EXPECT_EQ(e.field(), "site");
    EXPECT_NE(std::string(e.what()).find("both give the intersection"), std::string::npos);
    e = error_of("only_header.csv", "intersection,approach,movement,begin,end,count\n");
    EXPECT_NE(std::string(e.what()).find("no counts"), std::string::npos);
    e = error_of("long_row.csv", "intersection,approach,movement,begin,end,count\nA,NB,T,0,900,1,2\n");
    EXPECT_EQ(e.line(), 2);
    // A blank line and Windows line ends are fine; line numbers still count every line.
    Table t =
        read_counts(write_csv("crlf.csv", "intersection,approach,movement,begin,end,count\r\n\r\nA,NB,T,0,900,1\r\n"));
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0].line, 3);
}

TEST(Counts, ClosestName) {
    EXPECT_EQ(edit_distance("approach", "aproach"), 1u);
    EXPECT_EQ(closest_name("cuont", {"count", "volume"}), "count");
    EXPECT_EQ(closest_name("zzzzzz", {"count", "volume"}), "");
}

// The real GRIDSMART day: the assigned totals per intersection are summed here from the raw
// text, independently of the reader, and must match exactly (whole vehicles).
TEST(Counts, ReadsTheChattanoogaDay) {
    CROSSROADS_REQUIRE_REAL_DATA();
    fs::path path = test::chattanooga_dir() / "tmc_15min_long.csv";
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    ASSERT_EQ(line, "intersection_id,intersection_name,date,interval_start,interval_end,approach,movement,count");
    std::map<std::string, double> assigned, unassigned;
    long raw_rows = 0;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        // intersection_id,"name",date,start,end,approach,movement,count; the name is quoted.
        std::vector<std::string> f = test::naive_csv_fields(line);
        ASSERT_EQ(f.size(), 8u) << line;
        ++raw_rows;
        (f[5] == "Unassigned" ? unassigned : assigned)[f[0]] += std::stod(f[7]);
    }
    EXPECT_EQ(raw_rows, 9792);

    Table t = read_counts(path);
    EXPECT_EQ(t.intersections(), (std::vector<std::string>{"0412", "0413", "0414", "0415", "0416", "0417"}));
    EXPECT_EQ(t.intervals().size(), 96u);
    EXPECT_EQ(t.intervals().back(), (Interval{85500, 86400}));
    ASSERT_EQ(assigned.size(), 6u);
    for (const auto& [site, total] : assigned) {
        EXPECT_DOUBLE_EQ(t.total(site), total) << site;
        EXPECT_GT(total, 30000) << site;  // README: 30k-51k assigned vehicles per intersection
        bool named = false;
        for (const auto& d : t.dropped)
            if (d.intersection == site && d.label == "Unassigned") {
                EXPECT_DOUBLE_EQ(d.vehicles, unassigned[site]);
                named = true;
            }
        EXPECT_TRUE(named) << site;
        EXPECT_TRUE(has_warning(t, "intersection '" + site + "': dropped " +
                                       std::to_string(static_cast<long>(unassigned[site])) +
                                       " vehicles counted under 'Unassigned'"))
            << site;
    }
    // 9,792 rows = assigned rows + 6 sites x 96 intervals x 4 Unassigned movements.
    EXPECT_EQ(t.rows.size(), 9792u - 6 * 96 * 4);
    EXPECT_EQ(t.names.at("0417"), "Shallowford Rd & Gunbarrel Rd");
    EXPECT_EQ(t.dropped.size(), 6u);
}

// The same day pivoted here into the wide form (one column per approach and turn, as vendors
// export, "Unassigned" columns included, blank where a site lacks the approach) must read to the
// same table as the long form.
TEST(Counts, TheChattanoogaDayInTheWideFormReadsTheSame) {
    CROSSROADS_REQUIRE_REAL_DATA();
    fs::path path = test::chattanooga_dir() / "tmc_15min_long.csv";
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    const std::map<std::string, std::string> short_name{{"Northbound", "NB"},
                                                        {"Southbound", "SB"},
                                                        {"Eastbound", "EB"},
                                                        {"Westbound", "WB"},
                                                        {"Unassigned", "Unassigned"}};
    std::vector<std::string> labels;
    std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, std::string>> cells;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::vector<std::string> f = test::naive_csv_fields(line);
        std::string label = short_name.at(f[5]) + f[6];
        if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
        cells[{f[0], f[3], f[4]}][label] = f[7];
    }
    std::ostringstream wide;
    wide << "intersection,begin,end";
    for (const auto& l : labels) wide << "," << l;
    wide << "\n";
    for (const auto& [key, values] : cells) {
        wide << std::get<0>(key) << "," << std::get<1>(key) << "," << std::get<2>(key);
        for (const auto& l : labels) {
            auto it = values.find(l);
            wide << "," << (it == values.end() ? "" : it->second);
        }
        wide << "\n";
    }
    Table w = read_counts(write_csv("chatt_wide.csv", wide.str()));
    Table l = read_counts(path);
    EXPECT_TRUE(w.wide);
    ASSERT_EQ(w.rows.size(), l.rows.size());
    for (size_t i = 0; i < l.rows.size(); ++i) {
        EXPECT_EQ(w.rows[i].intersection, l.rows[i].intersection);
        EXPECT_EQ(w.rows[i].approach, l.rows[i].approach);
        EXPECT_EQ(w.rows[i].movement, l.rows[i].movement);
        EXPECT_DOUBLE_EQ(w.rows[i].begin, l.rows[i].begin);
        EXPECT_DOUBLE_EQ(w.rows[i].end, l.rows[i].end);
        EXPECT_DOUBLE_EQ(w.rows[i].count, l.rows[i].count);
    }
    // Unassigned comes as four columns per site (UnassignedR ... UnassignedU) in the wide form.
    std::map<std::string, double> dropped_wide, dropped_long;
    for (const auto& d : w.dropped) dropped_wide[d.intersection] += d.vehicles;
    for (const auto& d : l.dropped) dropped_long[d.intersection] += d.vehicles;
    EXPECT_EQ(w.dropped.size(), 6u * 4u);
    EXPECT_EQ(dropped_wide, dropped_long);
}

TEST(Period, HoldsWholeIntervalsInsideAndSelectsOnce) {
    Period pm{57600.0, 64800.0};
    EXPECT_TRUE(pm.holds(57600, 58500));
    EXPECT_TRUE(pm.holds(63900, 64800));
    EXPECT_FALSE(pm.holds(56700, 57600));  // the warm-up's interval
    EXPECT_FALSE(pm.holds(64500, 65400));  // straddles the end
    EXPECT_TRUE(Period{}.holds(0, 86400));
    EXPECT_TRUE((Period{std::nullopt, 900.0}.holds(0, 900)));
    Table t;
    t.source = "c.csv";
    t.rows = {{"A", "NB", 'T', 56700, 57600, 5, 2},
              {"A", "NB", 'T', 57600, 58500, 7, 3},
              {"A", "NB", 'L', 64800, 65700, 1, 4}};
    Table period = select_period(t, pm);
    ASSERT_EQ(period.rows.size(), 1u);
    EXPECT_EQ(period.rows[0].count, 7);
    EXPECT_EQ(period.source, "c.csv");
}

TEST(MovementKey, OrdersBySiteThenBoundThenTurn) {
    CountRow row{"A", "NB", 'L', 0, 900, 3, 2};
    EXPECT_EQ(row.key(), (MovementKey{"A", "NB", 'L'}));
    EXPECT_LT((MovementKey{"A", "SB", 'L'}), (MovementKey{"B", "EB", 'L'}));
    EXPECT_LT((MovementKey{"A", "EB", 'T'}), (MovementKey{"A", "NB", 'L'}));
    EXPECT_LT((MovementKey{"A", "NB", 'L'}), (MovementKey{"A", "NB", 'T'}));
}

# reconstruct: success cases with the files they must write, and failures that must leave no DIR.
set(fx @SRC@/data/fixtures)
set(scenario_files @TMP@/out/net.net.xml @TMP@/out/movements.csv @TMP@/out/counts.csv
    @TMP@/out/reconstruct.json @TMP@/out/manifest.json)

crossroads_cli_test(NAME reconstruct.osm_by_osm_node
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out
  STDERR "X1 junction 1: 100.00% of 651 counted vehicles mapped, 0 unmatched"
  FILES ${scenario_files}
  NO_FILES @TMP@/out.partial-*)

crossroads_cli_test(NAME reconstruct.geojson_by_latlon
  COMMAND reconstruct --map ${fx}/crossing.geojson --counts ${fx}/crossing_counts.csv
          --sites ${fx}/crossing_sites_latlon.csv --out @TMP@/out
  STDERR "X1 junction n[0-9]+: 100.00% of 651 counted vehicles mapped"
  FILES ${scenario_files})

crossroads_cli_test(NAME reconstruct.period_and_passthrough
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out -b 08:15 -e 08:30
          --netconvert-option=--tls.default-type --netconvert-option=static
  STDERR "X1 junction 1: 100.00% of 434 counted vehicles mapped"
  FILES ${scenario_files})

# Without --signals the counted signal gets a program timed for its flows (docs/signals.md);
# --keep-net-programs keeps netconvert's and writes none.
crossroads_cli_test(NAME reconstruct.counted_signal_timing
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out
  STDERR "X1 timed for the counted flows: Y 0.2[0-9], L [0-9.]+ s, cycle 40 s"
  FILES ${scenario_files} @TMP@/out/tls.add.xml)

crossroads_cli_test(NAME reconstruct.keep_net_programs
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out --keep-net-programs
  STDERR "X1 junction 1: 100.00% of 651 counted vehicles mapped"
  FILES ${scenario_files}
  NO_FILES @TMP@/out/tls.add.xml)

crossroads_cli_test(NAME reconstruct.no_roads
  COMMAND reconstruct --map ${fx}/noroads.osm.xml --counts ${fx}/crossing_counts.csv --out @TMP@/out
  EXIT 3
  STDERR "noroads.osm.xml: column 'highway': the map has no roads"
  NO_FILES @TMP@/out @TMP@/out.partial-*)

crossroads_cli_test(NAME reconstruct.netconvert_fails
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out -- --no-such-option
  EXIT 4
  STDERR "netconvert failed with exit code [1-9]"
  NO_FILES @TMP@/out @TMP@/out.partial-*)

crossroads_cli_test(NAME reconstruct.map_and_net
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --net ${fx}/x.net.xml --counts ${fx}/crossing_counts.csv --out @TMP@/out
  EXIT 2
  STDERR "exactly one of --map"
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME reconstruct.no_counts_option
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --out @TMP@/out
  EXIT 2
  STDERR "--counts is required"
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME reconstruct.bad_begin
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts.csv --out @TMP@/out -b 8h
  EXIT 2
  STDERR "-b/--begin: expected a time of day"
  NO_FILES @TMP@/out)

crossroads_cli_test(NAME reconstruct.unknown_map_format
  COMMAND reconstruct --map ${fx}/crossing_counts.csv --counts ${fx}/crossing_counts.csv --out @TMP@/out
  EXIT 2
  STDERR "unknown format"
  NO_FILES @TMP@/out)

# An existing net written by a newer SUMO: the unknown vClasses are removed with a warning, the rest
# is used as it is.
crossroads_cli_test(NAME reconstruct.existing_net_newer_sumo
  COMMAND reconstruct -n ${fx}/cross_sumo120.net.xml --counts ${fx}/crossing_counts.csv
          --sites ${fx}/cross_sites.csv --out @TMP@/out
  STDERR "4 allow/disallow lists of .*cross_sumo120.net.xml named vehicle classes SUMO 1.15[.0-9]* does not know.*X1 junction C: 100.00% of 651 counted vehicles mapped"
  FILES ${scenario_files})

# A site placed on the wrong junction (a leg's dead end): its counts find no movement there, and
# the pack would leave its traffic out and still pass, so reconstruct says so.
crossroads_cli_test(NAME reconstruct.site_on_the_wrong_junction_is_warned
  COMMAND sh -c "printf 'intersection,junction\\nX1,N\\n' > @TMP@/sites.csv && ${CMAKE_BINARY_DIR}/bin/reconstruct -n ${PROJECT_SOURCE_DIR}/data/fixtures/cross_sumo120.net.xml --counts ${PROJECT_SOURCE_DIR}/data/fixtures/crossing_counts.csv --sites @TMP@/sites.csv --out @TMP@/out"
  STDERR "warning: intersection X1 \\(junction N\\): only 0\\.5% of its 651 counted vehicles map to a movement of that junction; is the site on the right junction"
  FILES ${scenario_files})

# A synthetic corridor with a known answer (bench/synthetic_corridor.py): three signals in a row
# from netgenerate, counts simulated from random route flows; reconstruct, given only the net,
# the sites and those counts, must find the whole chain from topology (netgenerate's edges have
# no names) and its scenario must reproduce the counts in simulation (GEH < 5 on at least 99%,
# mean GEH at most 0.6, every vehicle inserted, no teleport; exit 5 otherwise). Bigger cases:
# bench/synthetic-corridors.sh.
crossroads_cli_test(NAME reconstruct.synthetic_corridor_known_answer
  COMMAND python3 @SRC@/bench/synthetic_corridor.py --bin @BIN@ --out @TMP@/syn --signals 3 --check
          --reconstruct-option=--travel-time-shift
  STDOUT "synthetic corridor 3 signals seed 1: GEH<5 (99\\.[0-9]|100\\.0)% .* teleports 0(\\.0)?, chain 3 of 3"
  FILES @TMP@/syn/result.json @TMP@/syn/scenario/routes.rou.xml)

# The same driving on the left (netgenerate --lefthand): the counts-timed programs and turn lanes
# assume right-hand traffic, so reconstruct keeps the net's own and says so; before, it gave the
# right turn (there the one across oncoming traffic) a turn on red, and SUMO refused the programs.
crossroads_cli_test(NAME reconstruct.synthetic_corridor_left_hand_known_answer
  COMMAND python3 @SRC@/bench/synthetic_corridor.py --bin @BIN@ --out @TMP@/syn --signals 3 --lefthand --check
  STDOUT "synthetic corridor 3 signals left-hand seed 1: GEH<5 (99\\.[0-9]|100\\.0)% .* teleports 0(\\.0)?, chain 3 of 3"
  FILES @TMP@/syn/result.json @TMP@/syn/scenario/routes.rou.xml
  NO_FILES @TMP@/syn/scenario/tls.add.xml)

# The same with a one-way main road: netconvert --remove-edges leaves the lights' link numbers
# with gaps, so a light's links are no longer the junction's in order; the counts-timed programs
# map one to the other (signals/programs.cpp request_index). They assumed them equal, gave a right
# turn on red beside a crossing through at the first signal, and the check stopped reconstruct.
crossroads_cli_test(NAME reconstruct.synthetic_corridor_one_way_known_answer
  COMMAND python3 @SRC@/bench/synthetic_corridor.py --bin @BIN@ --out @TMP@/syn --signals 3 --one-way --check
          --reconstruct-option=--travel-time-shift
  STDOUT "synthetic corridor 3 signals one-way seed 1: GEH<5 (99\\.[0-9]|100\\.0)% .* teleports 0(\\.0)?, chain 3 of 3"
  FILES @TMP@/syn/result.json @TMP@/syn/scenario/routes.rou.xml)

# Counts of two days: without --date the run stops and names the option; with it, only that day
# is read (the second day's counts are twice the first's: 1302 vehicles, not 651 or 1953).
crossroads_cli_test(NAME reconstruct.counts_of_two_days_need_a_date
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts_two_days.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out
  EXIT 3
  STDERR "crossing_counts_two_days\\.csv:1: column 'date': the counts cover 2 dates \\(2024-05-14, 2024-05-15\\); select one day with --date"
  NO_FILES @TMP@/out @TMP@/out.partial-*)

crossroads_cli_test(NAME reconstruct.date_selects_one_day_of_counts
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts_two_days.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out --date 2024-05-15
  STDERR "X1 junction 1: 100.00% of 1302 counted vehicles mapped"
  FILES ${scenario_files})

crossroads_cli_test(NAME reconstruct.date_the_counts_lack
  COMMAND reconstruct --map ${fx}/crossing.osm.xml --counts ${fx}/crossing_counts_two_days.csv
          --sites ${fx}/crossing_sites_osm.csv --out @TMP@/out --date 2024-05-16
  EXIT 3
  STDERR "column 'date': no row has the date '2024-05-16' \\(the file has 2024-05-14, 2024-05-15\\)"
  NO_FILES @TMP@/out @TMP@/out.partial-*)

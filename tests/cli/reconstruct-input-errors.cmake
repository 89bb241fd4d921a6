# reconstruct: every bad counts or sites input stops with exit code 3, a message that names the
# file, the line and the column, and no output directory (not even a staging one).
# Inputs are small committed files: data/fixtures/counts/*.csv, data/fixtures/sites/*.sites.csv and
# data/fixtures/sites/corridor.net.xml (georeferenced, UTM 16N; see corridor.nod.xml), so no
# fixture has to be built at test time. Intersection "a" of the counts is junction A of the net.
# Paths are expanded here at configure time (run_case.cmake only substitutes @TMP@ reliably).
set(rie_counts "${PROJECT_SOURCE_DIR}/data/fixtures/counts")
set(rie_sites "${PROJECT_SOURCE_DIR}/data/fixtures/sites")
set(rie_net "${rie_sites}/corridor.net.xml")
set(rie_sites_a "${rie_sites}/at-A.sites.csv")

# One bad counts file against the good net and a good sites file.
function(rie_counts_case name file pattern)
  crossroads_cli_test(NAME reconstruct.input-error.${name}
    COMMAND reconstruct --net ${rie_net} --counts ${rie_counts}/${file} --sites ${rie_sites_a} --out @TMP@/out
    EXIT 3
    STDERR "${pattern}"
    NO_FILES @TMP@/out @TMP@/out.partial-*
    LABELS input-errors)
endfunction()

# Good counts, one bad sites file (or net).
function(rie_sites_case name net sites pattern)
  crossroads_cli_test(NAME reconstruct.input-error.${name}
    COMMAND reconstruct --net ${net} --counts ${rie_counts}/good.csv --sites ${sites} --out @TMP@/out
    EXIT 3
    STDERR "${pattern}"
    NO_FILES @TMP@/out @TMP@/out.partial-*
    LABELS input-errors)
endfunction()

# counts
rie_counts_case(missing-column missing-column.csv
  "missing-column\\.csv:1: column 'count': missing column 'count'")
rie_counts_case(misspelt-column misspelt-column.csv
  "misspelt-column\\.csv:1: column 'approach': missing column 'approach'.*did you mean 'approach'")
rie_counts_case(negative-count negative-count.csv
  "negative-count\\.csv:3: column 'count': negative count -3")
rie_counts_case(non-numeric-count non-numeric-count.csv
  "non-numeric-count\\.csv:3: column 'count': expected a non-negative integer number of vehicles, got 'twelve'")
rie_counts_case(overlapping-intervals overlapping-intervals.csv
  "overlapping-intervals\\.csv:4: column 'begin': intersection 'a': interval 08:10-08:25 \\(line 4\\) overlaps 08:00-08:15 \\(line 2\\)")
rie_counts_case(unknown-approach unknown-approach.csv
  "unknown-approach\\.csv:3: column 'approach': unknown approach 'Nortbound'.*did you mean 'Northbound'")
rie_counts_case(unknown-movement unknown-movement.csv
  "unknown-movement\\.csv:2: column 'movement': unknown movement 'Lft'")
rie_counts_case(end-before-begin end-before-begin.csv
  "end-before-begin\\.csv:2: column 'end': the interval ends at 08:00, not after its begin 08:15")
rie_counts_case(bad-time bad-time.csv
  "bad-time\\.csv:2: column 'begin': expected a time of day as HH:MM, HH:MM:SS, H:MM AM/PM or seconds")
rie_counts_case(wide-unknown-column wide-unknown-column.csv
  "wide-unknown-column\\.csv:1: column 'NBX': not a movement column")

# sites
rie_sites_case(site-snaps-to-nothing ${rie_net} ${rie_sites}/nowhere.sites.csv
  "nowhere\\.sites\\.csv:2: column 'lat': no junction within 30 m of lat 35\\.0351944, lon -85\\.2788349")
rie_sites_case(ambiguous-site ${rie_net} ${rie_sites}/ambiguous.sites.csv
  "ambiguous\\.sites\\.csv:2: column 'lat': ambiguous: .* equally near junctions 'P' \\(20 m\\) and 'Q' \\(20 m\\)")
rie_sites_case(misspelt-sites-column ${rie_net} ${rie_sites}/misspelt.sites.csv
  "misspelt\\.sites\\.csv:1: column 'junction': unknown column 'juncton': did you mean 'junction'")
rie_sites_case(unknown-junction ${rie_net} ${rie_sites}/unknown-junction.sites.csv
  "unknown-junction\\.sites\\.csv:2: column 'junction': junction 'NOPE' is not a junction of the network")
rie_sites_case(unknown-osm-node ${rie_net} ${rie_sites}/unknown-node.sites.csv
  "unknown-node\\.sites\\.csv:2: column 'osm_node': OSM node '4711' is not a junction of the network")
rie_sites_case(latlon-on-unprojected-net ${rie_sites}/unprojected.net.xml ${rie_sites_a}
  "at-A\\.sites\\.csv:2: column 'lat': the network .*unprojected\\.net\\.xml has no projection")
rie_sites_case(net-does-not-parse ${rie_sites}/broken.net.xml ${rie_sites_a}
  "broken\\.net\\.xml:[0-9]+: not well-formed XML")

# No sites file, and a count site the net does not know.
crossroads_cli_test(NAME reconstruct.input-error.site-needs-sites-file
  COMMAND reconstruct --net ${rie_net} --counts ${rie_counts}/unknown-site.csv --out @TMP@/out
  EXIT 3
  STDERR "unknown-site\\.csv:2: column 'intersection': count site '0412' is neither a junction id nor an OSM node id.*pass --sites FILE"
  NO_FILES @TMP@/out @TMP@/out.partial-*
  LABELS input-errors)

# Files that are not CSV text (and no vendor export) say what they are and what to export
# (core/file_kind.hpp, docs/formats.md "Vendor files"), whatever their name.
rie_counts_case(utf16 utf16.csv
  "utf16\\.csv: utf16\\.csv looks like a UTF-16 text file, not a CSV text file; save it as CSV UTF-8")
rie_counts_case(utf16-without-bom utf16-nobom.csv
  "utf16-nobom\\.csv looks like a UTF-16 text file")
# An OLE2 file is read as a workbook (GRIDSMART .xls); this one is no valid compound file.
rie_counts_case(xls-workbook workbook.xls
  "workbook\\.xls: a damaged OLE2 compound file \\(.*\\); open it in a spreadsheet and save it again as CSV")
rie_counts_case(xlsx-workbook workbook.xlsx
  "workbook\\.xlsx looks like a zip archive such as an Excel \\.xlsx")
rie_counts_case(binary binary.csv
  "binary\\.csv looks like binary data, not a CSV text file")
# Counts that cannot be used as they are (counts/counts.hpp, docs/formats.md "Limits").
rie_counts_case(count-over-cap huge-count.csv
  "huge-count\\.csv:7: column 'count': count '1e9' is impossible: more than 40000 vehicles per hour \\(10000 in this interval\\)")
rie_counts_case(duplicate-row duplicate-row.csv
  "duplicate-row\\.csv:8: column 'count': intersection 'a': NB L 08:00-08:15 is counted twice, on lines 3 and 8")
rie_counts_case(interval-lengths-without-common-grid mixed-10-15.csv
  "mixed-10-15\\.csv:8: column 'begin': intersection 'a' is counted in 10-minute intervals \\(08:30-08:40\\) and intersection 'a' \\(08:00-08:15, line 2\\) in 15-minute ones")
rie_counts_case(shifted-grid shifted-grid.csv
  "shifted-grid\\.csv:8: column 'begin': intersection 'a': interval 08:35-08:50 does not line up with the 15-minute intervals of intersection 'a' \\(08:00-08:15, line 2\\)")

# --counts takes several files: one site in two of them is refused.
crossroads_cli_test(NAME reconstruct.input-error.site-in-two-counts-files
  COMMAND reconstruct --net ${rie_net} --counts ${rie_counts}/good.csv ${rie_counts}/good.csv --sites ${rie_sites_a} --out @TMP@/out
  EXIT 3
  STDERR "good\\.csv:[0-9]+: column 'intersection': intersection 'a' is also in an earlier counts file"
  NO_FILES @TMP@/out @TMP@/out.partial-*
  LABELS input-errors)

# 5-minute intervals among 15-minute ones are summed to 15 minutes, with a warning that
# CROSSROADS_QUIET does not hide (it silences progress only).
crossroads_cli_test(NAME reconstruct.mixed-interval-lengths-summed-and-warned-when-quiet
  COMMAND env CROSSROADS_QUIET=1 @BIN@/reconstruct --net ${rie_net} --counts ${rie_counts}/mixed-5-15.csv
          --sites ${rie_sites_a} --out @TMP@/out
  STDERR "reconstruct: warning: intersection 'a': its 3 shorter intervals are summed to the 15-minute intervals of intersection 'a' \\(08:00-08:15, line 2\\) \\(3 intervals after summing\\)"
  FILES @TMP@/out/routes.rou.xml @TMP@/out/counts.csv
  LABELS input-errors)

# The foe-link collisions of an eval results.csv, summed over its runs' "all, all" rows, and the
# number of runs (cli.eval.*-tl-no-foe-link-collisions). Columns are found by name, so a renamed
# or moved column makes the case fail (exit 2) instead of summing another one.
# Usage: awk -F, -f foe_link_collisions.awk results.csv
NR == 1 {
    for (i = 1; i <= NF; i++) col[$i] = i
    if (!col["collisions_foe_links"] || !col["intersection"] || !col["stream"]) { bad = 1; exit 2 }
    next
}
$col["intersection"] == "all" && $col["stream"] == "all" { n += $col["collisions_foe_links"]; runs++ }
END { if (!bad) print "foe-link collisions: " n + 0 " in " runs + 0 " runs" }

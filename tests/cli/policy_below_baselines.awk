# Whether a policy waits less than baselines at every junction of every seed of an eval
# results.csv (cli.eval.demo-go-12-streams-below-tl-and-notl). Junction rows are those with
# stream "all" and a junction id; columns are found by name (a moved column fails, exit 2).
# Usage: awk -F, -v policy=go -v baselines=tl,notl -f policy_below_baselines.awk results.csv
NR == 1 {
    for (i = 1; i <= NF; i++) col[$i] = i
    if (!col["policy"] || !col["seed"] || !col["intersection"] || !col["stream"] || !col["avg_waiting_time"]) {
        bad = 1
        exit 2
    }
    next
}
$col["stream"] == "all" && $col["intersection"] != "all" {
    wait[$col["policy"], $col["seed"], $col["intersection"]] = $col["avg_waiting_time"]
    if ($col["policy"] == policy) cases[$col["seed"], $col["intersection"]] = 1
}
END {
    if (bad) exit 2
    nb = split(baselines, base, ",")
    for (c in cases) {
        total++
        below = 1
        for (b = 1; b <= nb; b++) {
            key = base[b] SUBSEP c
            if (!(key in wait) || wait[policy, c] + 0 >= wait[key] + 0) below = 0
        }
        n += below
    }
    print policy " below " baselines ": " n + 0 " of " total + 0 " junction runs"
}

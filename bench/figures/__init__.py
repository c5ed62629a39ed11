"""bench/figures: every figure of README.md and docs/, measured at one commit in
one run, then written into the docs' marked blocks.

    python3 -m bench.figures [--quick] [--only STEPS] ...   measure, then render
    python3 -m bench.figures measure ... --results FILE      measure only
    python3 -m bench.figures render FILE                     rewrite the docs from FILE

The modules: server (one `phongd serve` for any bench program), results (the
results file: runs, their commands and units, the commit and the machine),
parse (raw outputs of benchmarks, wrk, curl, into plain data), steps (what is
run, one function per step), render (results into the docs' text, no I/O but
reading the results) and blocks (the docs' marked blocks)."""

#!/usr/bin/env bash
# Every figure of README.md and docs/, measured and written by bench/figures/ (bench/README.md: its steps, options, blocks).
cd "$(dirname "$0")/.." && exec python3 -m bench.figures "$@"

#!/usr/bin/env bash
# The libFuzzer run of test/fuzz: the driver writes its seeds, libFuzzer mutates them for a
# bounded time with a fixed seed, keeping what it finds in WORK_DIR/corpus.
# Usage: run_libfuzzer.sh FUZZ_DECODE FUZZ_DECODE_LIBFUZZER WORK_DIR SECONDS
set -euo pipefail
driver=$1 libfuzzer=$2 work=$3 seconds=$4
rm -rf "$work"
mkdir -p "$work/seeds" "$work/corpus"
"$driver" --write-seeds "$work/seeds"
cd "$work"
"$libfuzzer" -seed=1 -max_total_time="$seconds" -max_len=65536 -print_final_stats=1 \
  corpus seeds

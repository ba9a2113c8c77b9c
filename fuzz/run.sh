#!/usr/bin/env bash
# Builds the fuzz target and runs it for SECONDS (default 20) on the corpus in
# fuzz/corpus/reset_update, which grows from run to run. Prints libFuzzer's execution count
# and the target's status counts; a policy violation fails the run, and libFuzzer leaves
# the input that caused it in fuzz/artifacts/ (replay: the binary with that file).
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-20}"
# The host's own triple, given explicitly so that the coverage flags of .cargo/config.toml
# stay off build scripts (which would not link with them).
host="$(rustc -vV | sed -n 's/^host: //p')"
# Its own target directory whatever the caller's CARGO_TARGET_DIR: the instrumented build
# shares nothing with an ordinary one.
cargo build --release --quiet --locked --target "$host" --target-dir target
mkdir -p corpus/reset_update artifacts
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
if "./target/$host/release/reset_update" -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix=artifacts/ corpus/reset_update > "$log" 2>&1; then
    grep -E '^(Done [0-9]+ runs|stat::number_of_executed_units|fuzz (reset|update) calls)' "$log"
else
    tail -n 60 "$log"
    exit 1
fi

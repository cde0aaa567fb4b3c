#!/usr/bin/env bash
# Builds the libFuzzer target over scene, sweep and --set input (clang 14,
# ASan + UBSan) and runs it for a bounded time from a seed corpus of every
# shipped scene and sweep and the bad-input corpus:
#   bash scripts/fuzz.sh [SECONDS]      (default 60)
# A crash, leak or hang fails the run and is saved in build-fuzz/findings/;
# copy it into tests/fuzz/crashes/ (the test replays that folder) with its fix.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds="${1:-60}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

# Seeds: the first byte picks the reader (0 scene, 1 sweep, 2 --set lines).
seeds=build-fuzz/seeds
rm -rf "$seeds" && mkdir -p "$seeds" build-fuzz/corpus build-fuzz/findings
n=0
add() {  # MODE FILE
  n=$((n + 1))
  { printf "\\x0$1"; cat "$2"; } >"$seeds/seed_$n"
}
while IFS= read -r f; do add 0 "$f"; done < <(find scenes tests/bad_input/scenes tests/golden/scenes -name '*.toml' ! -path 'scenes/paper/fig*' | sort)
while IFS= read -r f; do add 0 "$f"; done < <(find scenes/paper -name '*_base.toml' | sort)
# Sweeps are read from tests/fuzz/corpus/, as the fuzzer does: bases resolve from there.
while IFS= read -r f; do
  sed 's|base = "\.\./\.\./\.\./|base = "../../../|; s|base = "\.\./|base = "../../../scenes/|' "$f" >build-fuzz/sweep.tmp
  add 1 build-fuzz/sweep.tmp
done < <(find scenes/paper -name 'fig*.toml' ! -name '*_base.toml' | sort)
while IFS= read -r f; do add 1 "$f"; done < <(find tests/bad_input/sweeps tests/golden/sweeps -name '*.toml' | sort)
printf '\x02model.g=0.5\ninitial.v=[0.3,0.0]\nrender.layout="both"\n' >"$seeds/set_1"
printf '\x02time.duration=1e300\nmodel..g=1\n=3\nmodel.gamma.x=1\n' >"$seeds/set_2"
for f in tests/fuzz/crashes/*; do [[ -f "$f" ]] && cp "$f" "$seeds/"; done

# Leaks are checked (LeakSanitizer) and every input must finish in 10 s.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  build-fuzz/tests/fuzz/scene_fuzzer build-fuzz/corpus "$seeds" \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 2>&1 | tee build-fuzz/fuzz.log |
  grep -E "^(#[0-9]+\s+(INITED|DONE)|Done|==|SUMMARY|stat::number_of_executed_units)" || true
if grep -q -E "^==[0-9]+==ERROR|SUMMARY: |deadly signal|Timeout" build-fuzz/fuzz.log; then
  echo "fuzz: a finding, saved in build-fuzz/findings/ (build-fuzz/fuzz.log)" >&2
  exit 1
fi
echo "fuzz: $(grep -E '^Done [0-9]+ runs' build-fuzz/fuzz.log || echo 'no summary')"

#!/usr/bin/env bash
# Re-renders every golden image of tests/golden/ and rewrites only those whose
# decoded pixels changed, printing which; the tests never write a golden.
#   bash scripts/update_goldens.sh        (after bash scripts/setup.sh build)
# Look at each rewritten image (and at build/golden/report.html, which the
# run leaves for what differed) before committing it.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

cmake --build build --target golden_tests spp >/dev/null
rm -rf build/golden/actual
# The run fails where images changed: that is what this script is for.
build/tests/golden_tests --gtest_filter='Images/*:Figures/*:GoldenRenderer.*' >/dev/null || true

changed=0
for actual in build/golden/actual/*.png; do
  name="$(basename "$actual")"
  golden="tests/golden/$name"
  if [[ ! -f "$golden" ]]; then
    cp "$actual" "$golden"
    echo "added   $golden"
    changed=$((changed + 1))
  elif ! build/spp compare "$golden" "$actual" --max-diff 0 --fraction 0 --rms 0 >/dev/null 2>&1; then
    cp "$actual" "$golden"
    echo "updated $golden"
    changed=$((changed + 1))
  fi
done
for golden in tests/golden/*.png; do
  [[ -f "build/golden/actual/$(basename "$golden")" ]] || echo "stale   $golden (no test makes it)"
done
echo "update_goldens: $changed golden image(s) rewritten"

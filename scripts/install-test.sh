#!/usr/bin/env bash
# Installs the build into a temporary prefix and runs the installed binary from an empty folder:
# it must find its configs, the thesis's reference tables and the vendored HuRIC corpus under
# PREFIX/share/hribench, write its run folder and cache under the working directory, and give the
# golden tables of chapter6-small. Usage: scripts/install-test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "$1"); src=$(realpath "$2")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix; work=$tmp/work; mkdir -p "$work"
cmake --install "$build" --prefix "$prefix" > /dev/null
bin=$prefix/bin/hribench
fail() { echo "install-test: $*" >&2; exit 1; }
[ -x "$bin" ] || fail "no executable at $bin"
[ -f "$prefix/share/hribench/results/reference/thesis/table_6_2_asr_wer_ser.csv" ] ||
  fail "reference tables not installed"
cd "$work"
unset HRIBENCH_HOME HRIBENCH_CACHE
diff <("$bin" list) <("$build/hribench" list) > /dev/null || fail "installed 'hribench list' differs"
"$bin" run "$prefix/share/hribench/configs/chapter6-small.yaml" --jobs 2 --quiet > run.log 2>&1 ||
  { cat run.log; fail "installed run failed"; }
run=$work/results/runs/chapter6-small/latest
[ -f "$run/report.html" ] || fail "no run folder under the working directory ($run)"
[ -d "$work/results/cache/jobs" ] || fail "no cache under the working directory"
home=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["home"])' "$run/provenance.json")
[ "$home" = "$(realpath "$prefix/share/hribench")" ] || fail "binary read its data from '$home'"
grep -q "Thesis (reference): .table_6_3_nlu_acc_agc" "$run/report.md" || fail "no thesis Table 6.3 in the report"
! grep -q "reference table .* not found" "$run/report.md" || fail "report could not read the thesis's tables"
"$bin" check "$run" --against "$src/results/golden/chapter6-small" || fail "tables differ from golden"
echo "install-test: ok (prefix $prefix, run $run)"

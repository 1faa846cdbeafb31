#!/usr/bin/env bash
# Builds examples/pattern-plugin out of tree against an OriStudio package and runs its workflows:
# zigzag.yaml (a planar pattern, analysis) and kresling-storey.yaml (a face-based 3D pattern, a design
# with the plugin's exact node Jacobian, checked against central differences first).
#
# usage: pattern_plugin.sh CLI EXAMPLE_SRC ORISTUDIO_DIR WORK CMAKE GENERATOR CXX CC [NEEDED_FILE...]
#   (example_common.sh says what they are)
set -u
source "$(dirname "$0")/example_common.sh"
plugin="$work/build/plugins/ori-zigzag.so"
[ -f "$plugin" ] || fail "the build did not produce $plugin"
[ -f "$work/build/plugins/ori-kresling-storey.so" ] || fail "the build did not produce $work/build/plugins/ori-kresling-storey.so"

step "oristudio plugins --path $work/build/plugins"
"$cli" plugins --path "$work/build/plugins" > "$work/plugins.txt" 2> "$work/plugins.err"
rc=$?
cat "$work/plugins.txt"
cat "$work/plugins.err" >&2
[ $rc -eq 0 ] || fail "oristudio plugins exited with $rc"
grep -q "zigzag  ($plugin)" "$work/plugins.txt" || fail "oristudio plugins does not list zigzag from $plugin"
for p in "- n (integer" "- span (real" "- height (real"; do
  grep -qF -- "$p" "$work/plugins.txt" || fail "oristudio plugins does not document zigzag parameter '$p'"
done

grep -q "kresling-storey  ($work/build/plugins/ori-kresling-storey.so)" "$work/plugins.txt" || fail "oristudio plugins does not list kresling-storey"

step "the kresling-storey plugin's node Jacobian against central differences"
"$work/build/check_jacobian" "$work/build/plugins" kresling-storey n=5 radius=1.3 height=1.1 twist=37 ||
  fail "check_jacobian kresling-storey failed"

step "without the plugin folder the workflow is refused (exit 2)"
sed '/^plugin_paths:/d' "$work/zigzag.yaml" > "$work/no-path.yaml"
"$cli" run "$work/no-path.yaml" -o "$work/out-no-path" > "$work/no-path.log" 2>&1
rc=$?
cat "$work/no-path.log"
[ $rc -eq 2 ] || fail "expected exit 2 without the plugin on the path, got $rc"
grep -q "no pattern plugin named 'zigzag'" "$work/no-path.log" || fail "no 'missing plugin' message"
[ ! -e "$work/out-no-path" ] || fail "a refused workflow created its output folder"

step "oristudio validate / run $work/zigzag.yaml (plugin_paths)"
"$cli" validate "$work/zigzag.yaml" || fail "oristudio validate failed"
"$cli" run "$work/zigzag.yaml" -o "$work/out"
rc=$?
[ $rc -eq 0 ] || fail "oristudio run exited with $rc"
[ -f "$work/out/summary.json" ] || fail "no $work/out/summary.json"
grep -q '"status"' "$work/out/summary.json" || fail "summary.json has no \"status\""
grep -q 'zigzag' "$work/out/summary.json" || fail "summary.json does not mention the zigzag pattern"

step "oristudio validate / run $work/kresling-storey.yaml: triangles need no bend material; a design with the exact Jacobian"
"$cli" validate "$work/kresling-storey.yaml" 2> "$work/kresling-storey-validate.err" || { cat "$work/kresling-storey-validate.err" >&2; fail "validate kresling-storey.yaml failed"; }
if grep -q "warning" "$work/kresling-storey-validate.err"; then cat "$work/kresling-storey-validate.err" >&2; fail "validate kresling-storey.yaml warned"; fi
"$cli" run "$work/kresling-storey.yaml" -o "$work/out-kresling-storey" -q
rc=$?
[ $rc -eq 0 ] || fail "oristudio run kresling-storey.yaml exited with $rc"
summary="$work/out-kresling-storey/summary.json"
for want in '"numerical_geometry_jacobian": false' '"bistable": true' '"status": "converged"'; do
  grep -qF -- "$want" "$summary" || { cat "$summary" >&2; fail "kresling-storey.yaml: summary.json lacks $want"; }
done
# The optimum twist (measured 23.84 degrees) lies between the lower bound and the start.
twist=$(sed -n '/"design": {/,/}/s/.*"twist": \([0-9.]*\).*/\1/p' "$summary" | head -1)
echo "kresling-storey: optimal twist $twist"
case "$twist" in 2[1-9].*) ;; *) cat "$summary" >&2; fail "kresling-storey.yaml: optimal twist '$twist' is not in (21, 30)";; esac

step "oristudio run with ORISTUDIO_PLUGIN_PATH instead of plugin_paths"
mkdir -p "$work/env"
cp "$work/no-path.yaml" "$work/env/zigzag.yaml"
ORISTUDIO_PLUGIN_PATH="$work/build/plugins" "$cli" run "$work/env/zigzag.yaml" -o "$work/out-env" -q
rc=$?
[ $rc -eq 0 ] || fail "oristudio run with ORISTUDIO_PLUGIN_PATH exited with $rc"
grep -q '"status"' "$work/out-env/summary.json" || fail "no status in $work/out-env/summary.json"

echo
echo "OK: the out-of-tree zigzag and kresling-storey plugins build against $pkg and their workflows run"

#!/usr/bin/env bash
# Builds examples/objective-plugin out of tree against an OriStudio package, checks its objective's
# adjoint gradient with `oristudio check-gradient` and runs its design: node-target.yaml places
# the three-crease structure's joint 1 at a target that the design theta10 = 0.45, theta20 = 0.70
# reaches, so the optimum is known.
#
# usage: objective_plugin.sh CLI EXAMPLE_SRC ORISTUDIO_DIR WORK CMAKE GENERATOR CXX CC [NEEDED_FILE...]
#   (example_common.sh says what they are)
set -u
source "$(dirname "$0")/example_common.sh"
plugin="$work/build/plugins/ori-node-target.so"
[ -f "$plugin" ] || fail "the build did not produce $plugin"

step "oristudio plugins --path $work/build/plugins"
"$cli" plugins --path "$work/build/plugins" > "$work/plugins.txt" || fail "oristudio plugins failed"
grep -q "node-target  ($plugin)" "$work/plugins.txt" || fail "oristudio plugins does not list node-target from $plugin"
for p in "- node (integer, [0, inf), required" "- x (real" "- state (integer"; do
  grep -qF -- "$p" "$work/plugins.txt" || fail "oristudio plugins does not document node-target parameter '$p'"
done

step "oristudio check-gradient $work/node-target.yaml"
"$cli" check-gradient "$work/node-target.yaml" > "$work/check.txt" 2>&1
rc=$?
cat "$work/check.txt"
[ $rc -eq 0 ] || fail "check-gradient exited with $rc"
[ "$(grep -c ' ok$' "$work/check.txt")" -eq 2 ] || fail "check-gradient did not list both variables as ok"

step "oristudio run $work/node-target.yaml"
"$cli" run "$work/node-target.yaml" -o "$work/out" -q || fail "oristudio run exited with $?"
summary="$work/out/summary.json"
grep -qF '"status": "converged"' "$summary" || { cat "$summary" >&2; fail "the design did not converge"; }
# The target was measured at (0.45, 0.70) to 7 digits: the optimum is there to about 1e-6.
for want in "theta10 0.45" "theta20 0.70"; do
  set -- $want
  got=$(sed -n '/"design": {/,/}/s/.*"'"$1"'": \([-0-9.e]*\).*/\1/p' "$summary" | head -1)
  awk -v g="$got" -v w="$2" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(g != "" && d < 1e-5) }' ||
    { cat "$summary" >&2; fail "optimal $1 is '$got', expected $2 within 1e-5"; }
  echo "optimal $1 = $got (expected $2)"
done
echo
echo "OK: the out-of-tree node-target objective builds against $pkg, its gradient checks and its design converges"

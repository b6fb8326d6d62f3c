#!/usr/bin/env bash
# One CLI scenario per call: cli_test.sh CASE STUNTMAN_EXE THIS_DIR
set -uo pipefail
case_name="$1"; exe="$2"; here="$3"; src="${STUNTMAN_SOURCE_DIR:?}"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; echo "--- output:"; cat "$tmp/out"; exit 1; }
expect() { grep -qF -- "$1" "$tmp/out" || fail "expected '$1' in the output"; }

case "$case_name" in
  check_typo)
    # A typo on line 6 of the scene: the message names file, line and column, and suggests the key.
    "$exe" check "$here/data/typo_scene.yaml" >"$tmp/out" 2>&1 && fail "check accepted a scene with a typo"
    expect "typo_scene.yaml:6:5 (systems[0].modle)"
    expect "did you mean 'model'?"
    ;;
  check_ok)
    "$exe" check "$src/assets/scenes/robot_standing.yaml" >"$tmp/out" 2>&1 || fail "check refused a good scene"
    expect "ok"
    ;;
  plugins)
    "$exe" plugins >"$tmp/out" 2>&1 || fail "plugins failed"
    expect "actuator  pd_hold"
    expect "simulator featherstone"
    expect "system    articulated"
    expect "not a shared library (no ELF header)"
    expect "plugin API version 999"
    expect "no entry symbol"
    expect "this actuator always throws in its constructor"
    expect "undefined symbol: stuntman_function_nobody_defines"
    ;;
  run_error)
    # A load error exits non-zero with the message; a missing plugin type lists the known ones.
    "$exe" run "$here/data/unknown_type_scene.yaml" >"$tmp/out" 2>&1 && fail "run accepted an unknown type"
    expect "unknown simulator type 'featherstoen', did you mean 'featherstone'?"
    expect "known simulator types:"
    expect "plugin folders searched:"
    ;;
  model)
    "$exe" model "$src/assets/models/robot.yaml" >"$tmp/out" 2>&1 || fail "model failed"
    expect "16"
    expect "89.57"
    "$exe" model "$src/assets/models/skeleton.yaml" >"$tmp/out" 2>&1 || fail "model failed on the skeleton"
    expect "37"
    ;;
  dynamics)
    printf 'q: [0.1, 0.9, 0.2, 0.3, -0.2, 0.1, 0.5, -0.4, 0.2, 0.3, -0.6, 0.8, 0.1, -0.3, 0.4, -0.2]\nv: [0.5, -0.2, 1.0, 0.3, 0.2, -0.1, 0.4, 0.2, -0.3, 0.1, 0.6, -0.5, 0.2, 0.1, -0.2, 0.3]\ntau: [0, 0, 0, 5, -3, 2, 1, 0, -1, 2, 10, -8, 3, 4, -2, 1]\n' >"$tmp/state.yaml"
    "$exe" dynamics "$src/assets/models/robot.yaml" --state "$tmp/state.yaml" >"$tmp/out" 2>&1 || fail "dynamics failed"
    expect "nq = 16, nv = 16"
    diff="$(sed -n 's/^max |qdd_ABA - qdd_CRBA| = //p' "$tmp/out")"
    awk -v d="$diff" 'BEGIN { exit !(d < 1e-9) }' || fail "ABA and CRBA disagree by $diff"
    printf 'q: [1, 2]\n' >"$tmp/bad.yaml"
    "$exe" dynamics "$src/assets/models/robot.yaml" --state "$tmp/bad.yaml" >"$tmp/out" 2>&1 && fail "accepted a bad state"
    expect "'q' must have 16 numbers for this model, found 2"
    ;;
  sweep)
    # Three seeded runs of the balance row: the same seed gives the same table, twice.
    args=(sweep "$src/assets/sweeps/robot.yaml" --rows balance --runs 3 --frictions 0.6 --no-timing)
    "$exe" "${args[@]}" --markdown "$tmp/a.md" >"$tmp/out" 2>&1 || fail "sweep failed"
    cp "$tmp/out" "$tmp/first"
    expect "top failure reason (count)"
    grep -qE '^balance +balance +0\.60  [0-9]+% \([0-3]/3\)' "$tmp/out" || fail "no table row for balance"
    "$exe" "${args[@]}" --markdown "$tmp/b.md" >"$tmp/out" 2>&1 || fail "sweep failed the second time"
    cmp -s "$tmp/first" "$tmp/out" || fail "two sweeps with the same seed printed different tables"
    cmp -s "$tmp/a.md" "$tmp/b.md" || fail "two sweeps with the same seed wrote different Markdown"
    cp "$tmp/a.md" "$tmp/out"
    expect "| row | controller | μ = 0.6 |"
    expect "| balance | balance |"
    # --only K replays run K alone, with the outcome it has in the whole sweep; --log adds its log.
    "$exe" "${args[@]}" --verbose >"$tmp/all" 2>&1 || fail "verbose sweep failed"
    "$exe" "${args[@]}" --only 2 --log >"$tmp/out" 2>&1 || fail "sweep --only 2 --log failed"
    [ "$(grep -c ' run [0-9]*:' "$tmp/out")" = 1 ] || fail "--only 2 ran other runs"
    grep -qF -- "$(grep ' run 2:' "$tmp/all")" "$tmp/out" || fail "--only 2 gave another outcome than run 2 of the sweep"
    expect "transition supervisor: none -> default"
    grep -qE '^balance +balance +0\.60  [0-9]+% \([01]/1\)' "$tmp/out" || fail "--only 2: no one-run table row"
    "$exe" "${args[@]}" --log >"$tmp/out" 2>&1 && fail "sweep accepted --log without --only"
    expect "--log needs --only K"
    # A malformed sweep file: non-zero exit, the file, line and key named.
    "$exe" sweep "$here/data/bad_sweep.yaml" >"$tmp/out" 2>&1 && fail "sweep accepted a sweep file with a typo"
    expect "bad_sweep.yaml:6:5 (rows[0].scen): unknown key 'scen'"
    "$exe" sweep "$here/data/bad_template_sweep.yaml" >"$tmp/out" 2>&1 && fail "sweep accepted a bad event template"
    expect "bad_template_sweep.yaml:9:9 (rows[0].events[0])"
    expect "expected {A..B} with numbers"
    # {ground A..B}: pushes from any side; the skeleton's fall row, two runs, both pushes expanded.
    "$exe" sweep "$src/assets/sweeps/skeleton.yaml" --rows fall --runs 2 --frictions 0.6 --no-timing --no-speed \
      --only 1 --log >"$tmp/out" 2>&1 || fail "the skeleton's fall row failed to run"
    grep -qE 'command +push: push pelvis -?[0-9.e+]+ 0 -?[0-9.e+]+ 0\.005' "$tmp/out" || fail "{ground A..B} did not expand to 'X 0 Z'"
    # success: order with optional entries ("roll_over?"): the skeleton's sequence row, run 0 landing
    # face down (no roll) and run 1 on its back (the roll), both in order.
    for k in 0 1; do
      "$exe" sweep "$src/assets/sweeps/skeleton.yaml" --rows sequence --runs 2 --frictions 0.6 --no-timing --no-speed \
        --only $k --log >"$tmp/out" 2>&1 || fail "the skeleton's sequence row failed to run"
      grep -q "sequence mu=0.6 run $k: ok" "$tmp/out" || fail "sequence run $k was not judged in order"
      rolls=$(grep -c 'transition.*-> roll_over' "$tmp/out" || true)
      [ "$rolls" = "$k" ] || fail "sequence run $k: $rolls roll-overs, expected $k"
    done
    # A row's own count stands beside the sweep's (the lie_flat row: 500 runs, the sweep 100), and a
    # run whose fall does not end on the side is outside lie_flat's P, not counted; run 499 ends on
    # the side and lies flat.
    "$exe" sweep "$src/assets/sweeps/skeleton.yaml" --rows lie_flat --frictions 1.0 --no-timing --no-speed \
      --only 499 --log >"$tmp/out" 2>&1 || fail "the skeleton's lie_flat row failed to run"
    grep -q "lie_flat mu=1 run 499: ok" "$tmp/out" || fail "run 499 of the lie_flat row (500 runs) was not run, or not ok"
    "$exe" sweep "$src/assets/sweeps/skeleton.yaml" --rows lie_flat --frictions 1.0 --no-timing --no-speed \
      --only 1 --log >"$tmp/out" 2>&1 || fail "the skeleton's lie_flat row failed to run"
    grep -q "lie_flat mu=1 run 1: outside P, not counted" "$tmp/out" || fail "run 1 of the lie_flat row was counted"
    ;;
  *) echo "unknown case $case_name"; exit 2 ;;
esac
echo "ok: $case_name"

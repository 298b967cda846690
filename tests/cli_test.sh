#!/usr/bin/env bash
# Command-line checks run by CTest: cli_test.sh CASE BIN_DIR SOURCE_DIR
# Bad input must give one "error:" line on stderr, a non-zero exit, and no summary file.
set -u
case_name=$1 bin=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"

fail() { echo "FAIL: $*"; exit 1; }

# expect_error EXPECTED_FRAGMENT COMMAND... : non-zero exit, exactly one stderr line with the fragment
expect_error() {
  local fragment=$1; shift
  "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  [ $rc -ne 0 ] || fail "exit 0 for: $*"
  [ "$(wc -l <"$work/err")" -eq 1 ] || { cat "$work/err"; fail "expected one error line for: $*"; }
  grep -q -- "error:" "$work/err" || { cat "$work/err"; fail "no 'error:' in: $*"; }
  grep -q -- "$fragment" "$work/err" || { cat "$work/err"; fail "expected '$fragment' for: $*"; }
  [ ! -e "$work/o/summary.json" ] || fail "summary.json left behind by: $*"
  ls "$work/o" 2>/dev/null | grep -q '\.tmp' && fail "temporary file left behind by: $*"
  return 0
}

# A small training run, and update_switch FLAG VALUE DEFAULT "ARGS1" "ARGS2": runs it with the
# default (switch-0) and twice with --FLAG VALUE (switch-1 with ARGS1, switch-2 with ARGS2); the
# switch is recorded in settings.yaml, changes the run, and the two runs with it are the same bytes.
small_run=(--maps easy --episodes 120 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32
           --learning-starts 64 --validate-every 60 --validation-episodes 4)
update_switch() {
  local flag=$1 value=$2 default=$3
  "$bin/train_leader" "${small_run[@]}" --out "$work/switch-0" >/dev/null 2>&1 || fail "run with --$flag $default"
  # shellcheck disable=SC2086  # ARGS1 and ARGS2 are lists of words
  "$bin/train_leader" "${small_run[@]}" --$flag "$value" $4 --out "$work/switch-1" >/dev/null 2>&1 || fail "run with --$flag $value"
  # shellcheck disable=SC2086
  "$bin/train_leader" "${small_run[@]}" --$flag "$value" $5 --out "$work/switch-2" >/dev/null 2>&1 || fail "rerun with --$flag $value"
  grep -q "^$flag: \"$value\"\$" "$work/switch-1/settings.yaml" || fail "settings.yaml lacks $flag: $value"
  grep -q "^$flag: \"$default\"\$" "$work/switch-0/settings.yaml" || fail "settings.yaml lacks $flag: $default"
  cmp -s "$work/switch-1/diagnostics.csv" "$work/switch-0/diagnostics.csv" && fail "--$flag $value trained as $default"
  for f in training.csv validation.csv diagnostics.csv model_last.pt; do
    cmp -s "$work/switch-1/$f" "$work/switch-2/$f" || fail "$f of --$flag $value differs between two runs"
  done
}

case "$case_name" in
  compare_unknown_controller)
    expect_error "unknown controller or preset 'mpc'" "$bin/compare" --controllers apf,mpc --episodes 2 --out "$work/o" ;;
  compare_controller_text)
    # a key given twice is refused naming it; a model path with ',' or ':' goes through quoted or escaped
    expect_error "'wait' is given twice" "$bin/compare" --controllers dqn:shield=1,wait=0.5,wait=0.8 --episodes 2 --out "$work/o"
    expect_error "quote is left open" "$bin/compare" --controllers 'dqn:model="data/models/leader.pt' --episodes 2 --out "$work/o"
    mkdir -p "$work/a,b:c"
    cp data/models/leader.pt "$work/a,b:c/m.pt"
    "$bin/compare" --controllers "dqn:model=\"$work/a,b:c/m.pt\",apf" --maps hard --episodes 2 --out "$work/q" --quiet >/dev/null 2>"$work/err" ||
      { cat "$work/err"; fail "a quoted model path with ',' and ':'"; }
    grep -q '"episodes": 2' "$work/q/summary.json" || fail "summary of the quoted run"
    esc=$(printf '%s' "$work/a,b:c/m.pt" | sed 's/[,:]/\\&/g')
    "$bin/compare" --controllers "dqn:model=$esc" --maps hard --episodes 2 --out "$work/e" --quiet >/dev/null 2>"$work/err" ||
      { cat "$work/err"; fail "an escaped model path with ',' and ':'"; }
    expect_error "--episodes" "$bin/compare" --controllers apf --episodes 1000001 --out "$work/o" ;;
  atomic_writes_sync)
    # every atomic write flushes the file before its rename and the folder after it
    command -v strace >/dev/null || fail "strace not found (scripts/install_deps.sh installs it)"
    # (LeakSanitizer cannot run under ptrace: a sanitizer build checks leaks everywhere else)
    ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
      strace -f -e trace=fsync,rename,renameat,renameat2 -o "$work/trace" "$bin/make_maps" --family varied --count 1 --seed 3 --out "$work/m" >/dev/null 2>&1 ||
      fail "make_maps under strace"
    awk '/fsync/ { f++ } /rename/ { if (f < 1) exit 1; r++ } END { if (r < 1 || f < 2) exit 1 }' "$work/trace" ||
      { cat "$work/trace"; fail "no fsync before the rename, or none of the folder after it"; }
    grep -v 'exited with' "$work/trace" | tail -1 | grep -q fsync || { cat "$work/trace"; fail "the folder is not fsync'd after the last rename"; } ;;
  train_leader_damaged_checkpoint)
    # a damaged or truncated checkpoint: one error line, no backtrace, logs untouched
    args=(--maps easy --episodes 40 --envs 2 --hidden 16 --head 8 --buffer 1000 --batch 16 --learning-starts 32
          --validate-every 0)
    "$bin/train_leader" "${args[@]}" --out "$work/r" --stop-after 20 >/dev/null 2>&1 || fail "stopped run"
    cp "$work/r/checkpoint.pt" "$work/good.pt"
    before=$(md5sum <"$work/r/training.csv")
    size=$(stat -c %s "$work/good.pt")
    python3 - "$work/r/checkpoint.pt" <<'PY'
import sys
p = sys.argv[1]; b = bytearray(open(p, 'rb').read())
for k in range(5): b[len(b) // 4 + (k * 7919) % (3 * len(b) // 4)] ^= 0x5A
open(p, 'wb').write(bytes(b))
PY
    expect_error "checkpoint" "$bin/train_leader" "${args[@]}" --out "$work/r" --resume
    [ "$(md5sum <"$work/r/training.csv")" = "$before" ] || fail "a refused resume touched training.csv"
    head -c $((size / 2)) "$work/good.pt" >"$work/r/checkpoint.pt"
    expect_error "truncated" "$bin/train_leader" "${args[@]}" --out "$work/r" --resume
    cp "$work/good.pt" "$work/r/checkpoint.pt"
    "$bin/train_leader" "${args[@]}" --out "$work/r" --resume >/dev/null 2>&1 || fail "the sound checkpoint does not resume" ;;
  readme_blocks)
    # every shell command of the README runs as written, with the small counts of its block's
    # "# test:" line, from this build's programs; the README stays within 300 lines
    [ "$(wc -l <README.md)" -le 300 ] || fail "README.md has more than 300 lines"
    # the headline table is the committed runs' (scripts/headline.py prints it from summary.json)
    python3 scripts/headline.py >"$work/table" || fail "headline.py"
    while IFS= read -r line; do
      grep -qxF -- "$line" README.md || fail "README's headline table lacks: $line"
    done <"$work/table"
    python3 scripts/robustness_table.py >"$work/table" || fail "robustness_table.py"
    while IFS= read -r line; do
      grep -qxF -- "$line" docs/robustness.md || fail "docs/robustness.md's table lacks: $line"
    done <"$work/table"
    python3 scripts/readme_blocks.py README.md "$work/rb" >"$work/cmds" || fail "readme_blocks.py"
    [ "$(wc -l <"$work/cmds")" -ge 3 ] || fail "too few README commands found: $(cat "$work/cmds")"
    while IFS= read -r cmd; do
      cmd=${cmd/#build\/bin\//$bin/}
      # the Python module of this build (none in the sanitizer build: its commands are skipped)
      if [[ $cmd == PYTHONPATH=build/python* ]]; then
        [ -d "$bin/../python/formation_bench" ] || continue
        cmd=${cmd/#PYTHONPATH=build\/python/PYTHONPATH=$bin/../python}
      fi
      bash -c "$cmd" >"$work/out" 2>&1 || { tail -5 "$work/out"; fail "README command failed: $cmd"; }
    done <"$work/cmds" ;;
  compare_presets)
    # presets by name or path, with overrides, labelled by their text; from any folder; bad files
    # get one line
    "$bin/compare" --list-controllers >"$work/list" || fail "--list-controllers"
    for n in dqn apf ompl shipped shipped-robust network paper apf-path ompl-predict; do grep -q "^  $n  " "$work/list" || fail "--list-controllers lacks $n"; done
    (cd "$work" && "$bin/compare" --controllers network,apf-path:lookahead=1.0 --maps hard --episodes 2 --out "$work/p" --quiet >/dev/null 2>"$work/err") ||
      { cat "$work/err"; fail "presets from another folder"; }
    grep -q '"label": "network"' "$work/p/summary.json" || fail "the run is not labelled by the preset's name"
    grep -q '"label": "apf-path:lookahead=1.0"' "$work/p/summary.json" && grep -q '"lookahead": "1.0"' "$work/p/summary.json" ||
      fail "an override of a preset"
    grep -q '^dqn,network,' "$work/p/episodes.csv" || fail "episodes.csv labels"
    grep -q '"intervention_rate": null' "$work/p/summary.json" || fail "an unshielded run has no intervention rate"
    "$bin/compare" --controllers shipped --maps hard --episodes 2 --out "$work/s" >"$work/table" 2>/dev/null || fail "shipped on hard"
    grep -Eq '"intervention_rate": [0-9.]+' "$work/s/summary.json" || fail "the shielded run's intervention rate"
    grep -q 'Shield %' "$work/table" || fail "the table's intervention column"
    head -1 "$work/s/episodes.csv" | grep -q ',shielded,interventions$' || fail "episodes.csv's intervention columns"
    printf 'description: mine\ncontroller: apf\nsettings:\n  waypoints: 1\n' >"$work/mine.yaml"
    "$bin/compare" --controllers "$work/mine.yaml" --maps hard --episodes 2 --out "$work/q" --quiet >/dev/null 2>&1 || fail "a preset by its path"
    grep -q '"waypoints": "1"' "$work/q/summary.json" || fail "a preset file's settings"
    printf 'description: x\ncontroller: apf\nsettings: [1, 2\n' >"$work/bad1.yaml"
    expect_error "malformed preset" "$bin/compare" --controllers "$work/bad1.yaml" --episodes 2 --out "$work/o"
    printf 'description: x\ncontroller: apf\ncolour: red\n' >"$work/bad2.yaml"
    expect_error "unknown key 'colour'" "$bin/compare" --controllers "$work/bad2.yaml" --episodes 2 --out "$work/o"
    printf 'description: x\ncontroller: mpc\n' >"$work/bad3.yaml"
    expect_error "unknown controller 'mpc'" "$bin/compare" --controllers "$work/bad3.yaml" --episodes 2 --out "$work/o"
    printf 'description: x\ncontroller: apf\nsettings:\n  speeed: 2\n' >"$work/bad4.yaml"
    expect_error "no parameter 'speeed'" "$bin/compare" --controllers "$work/bad4.yaml" --episodes 2 --out "$work/o"
    printf 'description: x\ncontroller: apf\nsettings:\n  v_max: 9\n' >"$work/bad5.yaml"
    expect_error "v_max=9" "$bin/compare" --controllers "$work/bad5.yaml" --episodes 2 --out "$work/o"
    expect_error "no parameter 'speeed'" "$bin/compare" --controllers apf-path:speeed=1 --episodes 2 --out "$work/o"
    expect_error "unknown controller or preset 'shiped'" "$bin/compare" --controllers shiped --episodes 2 --out "$work/o"
    expect_error "cannot read the preset file" "$bin/compare" --controllers "$work/none.yaml" --episodes 2 --out "$work/o" ;;
  compare_followers)
    # several followers: flags checked first, per-follower columns and summary, one line on error
    expect_error "followers must be in \[1, 4\]" "$bin/compare" --controllers apf --followers 5 --episodes 2 --out "$work/o"
    expect_error "followers must be in \[1, 4\]" "$bin/compare" --controllers apf --followers 0 --episodes 2 --out "$work/o"
    expect_error "formation must be chain or wedge" "$bin/compare" --controllers apf --formation circle --episodes 2 --out "$work/o"
    "$bin/compare" --controllers apf --maps hard --episodes 4 --followers 3 --formation wedge --out "$work/w" --quiet >/dev/null || fail "compare --followers 3"
    grep -q '"followers": 3, "formation": "wedge"' "$work/w/summary.json" || fail "summary.json names the formation"
    grep -q '"per_follower": \[{"follower": 1,' "$work/w/summary.json" || fail "summary.json's per-follower figures"
    grep -q -- '--followers 3 --formation wedge' "$work/w/summary.json" || fail "the recorded command has the formation"
    head -1 "$work/w/episodes.csv" | grep -q ',collision,f1_min_clear_m,.*,f3_path_m$' || fail "episodes.csv's per-follower columns"
    "$bin/compare" --controllers apf --maps hard --episodes 4 --out "$work/one" --quiet >/dev/null || fail "compare with one follower"
    if head -1 "$work/one/episodes.csv" | grep -q collision; then fail "one follower: no per-follower columns"; fi
    if grep -q '"formation"' "$work/one/summary.json"; then fail "one follower: the summary as before"; fi
    ;;
  compare_conditions)
    # a condition set by name or file; bad ones give one error line and write nothing
    expect_error "no such condition set" "$bin/compare" --controllers apf --conditions nosuch --episodes 2 --out "$work/o"
    printf 'follower:\n  delays: [2, 6]\n' >"$work/bad.yaml"
    expect_error "unknown key follower.delays" "$bin/compare" --controllers apf --conditions "$work/bad.yaml" --episodes 2 --out "$work/o"
    printf 'sensing:\n  lidar_dropout: 0.8\n' >"$work/bad.yaml"
    expect_error "lidar_dropout must be in" "$bin/compare" --controllers apf --conditions "$work/bad.yaml" --episodes 2 --out "$work/o"
    printf 'follower: [1\n' >"$work/bad.yaml"
    expect_error "not valid YAML" "$bin/compare" --controllers apf --conditions "$work/bad.yaml" --episodes 2 --out "$work/o"
    "$bin/compare" --controllers apf,apf:waypoints=1 --maps hard --conditions realistic --episodes 6 --out "$work/r" --quiet >"$work/t" || fail "compare --conditions realistic"
    grep -q "hard (realistic)" "$work/t" || { cat "$work/t"; fail "the table names the condition set"; }
    grep -q '"conditions": "realistic", "delay_drawn": true' "$work/r/summary.json" || fail "summary.json's conditions"
    head -1 "$work/r/episodes.csv" | grep -q ',true_delay,true_kv_p,.*,true_w_max_radps$' || fail "episodes.csv's drawn follower"
    python3 - "$work/r/episodes.csv" <<'PY' || fail "the same episode draws the same follower for every controller"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {}
for r in rows:
    by.setdefault(r["episode"], set()).add((r["true_delay"], r["true_kv_p"], r["true_w_max_radps"]))
assert len(by) == 6 and all(len(v) == 1 for v in by.values()), by
assert all(2 <= int(r["true_delay"]) <= 6 for r in rows)
assert len({r["true_delay"] for r in rows}) > 1
PY
    "$bin/compare" --controllers apf --maps hard --conditions realistic --delay 8 --episodes 3 --out "$work/d" --quiet >/dev/null || fail "--delay under conditions"
    cut -d, -f1 --complement "$work/d/episodes.csv" | tail -3 | awk -F, '{print $(NF-6)}' | sort -u | grep -qx 8 || fail "--delay fixes the true delay"
    "$bin/compare" --controllers apf --maps hard --episodes 3 --out "$work/n" --quiet >/dev/null || fail "compare nominal"
    head -1 "$work/n/episodes.csv" | grep -q true_delay && fail "nominal episodes.csv has the drawn follower's columns"
    grep -q '"conditions": "nominal", "delay_drawn": false' "$work/n/summary.json" || fail "nominal summary" ;;
  compare_unknown_parameter)
    expect_error "no parameter 'speeed'" "$bin/compare" --controllers ompl:speeed=2 --episodes 2 --out "$work/o" ;;
  compare_bad_numbers)
    expect_error "--episodes" "$bin/compare" --controllers apf --episodes -3 --out "$work/o"
    expect_error "episodes" "$bin/compare" --controllers apf --episodes abc --out "$work/o"
    expect_error "--delays" "$bin/compare" --controllers apf --delays 0,x --out "$work/o"
    expect_error "--delays takes integers in \[0, 100\], got '101'" "$bin/compare" --controllers apf --delays 0,101 --out "$work/o"
    expect_error "--seed" "$bin/compare" --controllers apf --seed -4 --out "$work/o"
    expect_error "delay" "$bin/compare" --controllers apf --delay nan --out "$work/o"
    expect_error "time=nan" "$bin/compare" --controllers ompl:time=nan --out "$work/o"
    expect_error "time=-1" "$bin/compare" --controllers ompl:time=-1 --out "$work/o"
    expect_error "horizon=0" "$bin/compare" --controllers dqn:shield=1,horizon=0 --out "$work/o"
    expect_error "wait=nan" "$bin/compare" --controllers dqn:shield=1,wait=nan --out "$work/o"
    expect_error "rim_margin=2" "$bin/compare" --controllers dqn:shield=1,rim_margin=2 --out "$work/o"
    expect_error "horizon= needs shield=1" "$bin/compare" --controllers dqn:horizon=20 --out "$work/o"
    expect_error "wait_speed= needs wait > 0" "$bin/compare" --controllers dqn:shield=1,wait_speed=0.31 --out "$work/o"
    expect_error "pace= needs wait > 0" "$bin/compare" --controllers dqn:shield=1,pace=1 --out "$work/o"
    expect_error "pace= needs shield=1" "$bin/compare" --controllers dqn:pace=1 --out "$work/o"
    expect_error "margin_lag= needs rim_margin > 0 or berth_rank > 0" "$bin/compare" --controllers dqn:shield=1,margin_lag=0.2 --out "$work/o"
    expect_error "margin_lag=nan" "$bin/compare" --controllers dqn:shield=1,rim_margin=0.1,margin_lag=nan --out "$work/o"
    expect_error "berth_rank= needs shield=1" "$bin/compare" --controllers dqn:berth_rank=3 --out "$work/o"
    expect_error "berth= needs berth_rank > 0" "$bin/compare" --controllers dqn:shield=1,berth=0.2 --out "$work/o"
    expect_error "berth_pair= needs berth_rank > 0" "$bin/compare" --controllers dqn:shield=1,berth_pair=1 --out "$work/o"
    expect_error "berth_rank=-1" "$bin/compare" --controllers dqn:shield=1,berth_rank=-1 --out "$work/o"
    expect_error "hurry= needs wait > 0 or berth_rank > 0" "$bin/compare" --controllers dqn:shield=1,hurry=0.5 --out "$work/o"
    expect_error "hurry=2" "$bin/compare" --controllers dqn:shield=1,wait=0.5,hurry=2 --out "$work/o"
    expect_error "recover= needs shield=1" "$bin/compare" --controllers dqn:recover=1 --out "$work/o"
    expect_error "recover_for= needs recover=1" "$bin/compare" --controllers dqn:shield=1,recover_for=40 --out "$work/o"
    expect_error "recover_after=0" "$bin/compare" --controllers dqn:shield=1,recover=1,recover_after=0 --out "$work/o" ;;
  compare_missing_map)
    expect_error "no such map" "$bin/compare" --controllers apf --maps /no/such.yaml --out "$work/o" ;;
  compare_malformed_map)
    printf 'format: formation-bench-map/1\nname: [broken\n' >"$work/bad.yaml"
    expect_error "bad.yaml:" "$bin/compare" --controllers apf --maps "$work/bad.yaml" --out "$work/o"
    sed 's/tolerance: 0.3/tolerance: -1/' data/maps/hard.yaml >"$work/neg.yaml"
    expect_error "positive" "$bin/compare" --controllers apf --maps "$work/neg.yaml" --out "$work/o"
    mkdir -p "$work/empty"
    expect_error "no \*.yaml" "$bin/compare" --controllers apf --maps "$work/empty" --out "$work/o"
    # A start region that admits no fair start (the follower would reverse into the bottom wall
    # behind a leader standing 0.8 m above it), alone and inside a folder of good maps.
    sed 's/leader: {x: \[1, 7\], y: \[1, 2\], yaw: \[[0-9.]*, [0-9.]*\]}/leader: {x: [1, 7], y: [0.8, 0.8], yaw: [1.5708, 1.5708]}/' \
      data/maps/hard.yaml >"$work/unfair.yaml"
    grep -q "y: \[0.8, 0.8\]" "$work/unfair.yaml" || fail "test map not edited"
    expect_error "fair start" "$bin/compare" --controllers apf --maps "$work/unfair.yaml" --episodes 2 --out "$work/o"
    mkdir -p "$work/set" && cp data/maps/easy.yaml "$work/unfair.yaml" "$work/set/"
    expect_error "fair start" "$bin/compare" --controllers apf --maps "$work/set" --episodes 2 --out "$work/o"
    # No reference path through the gates (the gap closed): infeasible for every command.
    sed 's/^obstacles:/obstacles:\n  - {center: [4.0, 4.0], size: [2.2, 0.1], yaw: 0}/' data/maps/hard.yaml >"$work/closed.yaml"
    expect_error "no reference path" "$bin/compare" --controllers apf --maps "$work/closed.yaml" --episodes 2 --out "$work/o"
    expect_error "gate 'gap'" "$bin/train_leader" --maps "$work/closed.yaml" --episodes 2 --out "$work/t"
    [ ! -e "$work/t" ] || fail "train_leader wrote into --out for an infeasible map" ;;
  compare_bad_model)
    head -c 3000 /dev/urandom >"$work/random.pt"
    expect_error "not a formation-bench model" "$bin/compare" --controllers dqn --model "$work/random.pt" --out "$work/o"
    expect_error "cannot open" "$bin/compare" --controllers dqn --model "$work/none.pt" --out "$work/o" ;;
  compare_unwritable_out)
    touch "$work/file"
    expect_error "output folder" "$bin/compare" --controllers apf --episodes 2 --out "$work/file/sub" ;;
  compare_writes_outputs)
    "$bin/compare" --controllers apf,apf:waypoints=1 --maps easy --episodes 4 --out "$work/o" --quiet >"$work/table" || fail "compare failed"
    for f in summary.json episodes.csv trajectories.png trajectories.svg; do [ -s "$work/o/$f" ] || fail "missing $f"; done
    grep -q '"format": "formation-bench-summary/1"' "$work/o/summary.json" || fail "summary format tag"
    grep -q '"command": "compare --controllers apf:waypoints=1 --maps easy --episodes 4 --seed 1 --delay 4"' "$work/o/summary.json" || fail "reproducing command"
    [ "$(wc -l <"$work/o/episodes.csv")" -eq 9 ] || fail "episodes.csv should have 8 rows and a header"
    grep -q "Success" "$work/table" || fail "no table on stdout"
    # the same seed gives the same rates
    "$bin/compare" --controllers apf:waypoints=1 --maps easy --episodes 4 --out "$work/p" --quiet --threads 1 >/dev/null || fail "second run"
    cut -d, -f8,10 "$work/o/episodes.csv" | tail -4 >"$work/a"; cut -d, -f8,10 "$work/p/episodes.csv" | tail -4 >"$work/b"
    cmp -s "$work/a" "$work/b" || fail "results differ between runs with the same seed" ;;
  compare_delay_sweep)
    "$bin/compare" --controllers apf:waypoints=1 --maps easy --episodes 5 --delays 0,4,8 --out "$work/o" --quiet >/dev/null || fail "sweep failed"
    [ -s "$work/o/formation_error.png" ] && [ -s "$work/o/formation_error.svg" ] || fail "missing sweep figure"
    [ -s "$work/o/success_vs_delay.png" ] && [ -s "$work/o/success_vs_delay.svg" ] || fail "missing success figure"
    [ "$(grep -c '"delay":' "$work/o/summary.json")" -eq 3 ] || fail "three runs expected" ;;
  make_maps_deterministic)
    "$bin/make_maps" --count 3 --seed 5 --out "$work/a" 2>/dev/null || fail "make_maps"
    "$bin/make_maps" --count 3 --seed 5 --out "$work/b" 2>/dev/null || fail "make_maps"
    "$bin/make_maps" --count 3 --seed 6 --out "$work/c" 2>/dev/null || fail "make_maps"
    diff -r "$work/a" "$work/b" >/dev/null || fail "same seed, different maps"
    [ "$(cat "$work/a"/* | md5sum)" != "$(cat "$work/c"/* | md5sum)" ] || fail "other seed, same maps"
    [ "$(ls "$work/a" | wc -l)" -eq 3 ] || fail "three files expected"
    "$bin/compare" --controllers apf:waypoints=1 --maps "$work/a" --episodes 3 --out "$work/o" --quiet >/dev/null || fail "generated maps do not load"
    rm -rf "$work/o"
    expect_error "--count" "$bin/make_maps" --count -1 --out "$work/d"
    # varied layouts: doors in other walls, rotated and mirrored rooms; still deterministic and loadable
    "$bin/make_maps" --count 8 --seed 5 --layout varied --out "$work/v" 2>/dev/null || fail "make_maps --layout varied"
    "$bin/make_maps" --count 8 --seed 5 --layout varied --out "$work/w" 2>/dev/null || fail "make_maps --layout varied"
    diff -r "$work/v" "$work/w" >/dev/null || fail "same seed, different varied maps"
    [ "$(grep -h -A0 '^goal' "$work/v"/*.yaml | grep -vc 'position: \[8.7')" -ge 3 ] || fail "varied maps keep the door in the right wall"
    "$bin/compare" --controllers apf:waypoints=1 --maps "$work/v" --episodes 8 --out "$work/o" --quiet >/dev/null || fail "varied maps do not load"
    rm -rf "$work/o"
    expect_error "--family" "$bin/make_maps" --count 2 --layout diagonal --out "$work/d"
    expect_error "--family" "$bin/make_maps" --count 2 --family diagonal --out "$work/d" ;;
  make_maps_clutter)
    # clutter worlds: deterministic, an index ordered by difficulty with the draws; compare runs
    # the committed set by name; train_leader takes the family
    expect_error "--family must be paper, varied, suite or clutter" "$bin/make_maps" --family maze --count 2 --out "$work/x"
    "$bin/make_maps" --family clutter --count 4 --seed 21 --out "$work/c1" 2>/dev/null || fail "make_maps --family clutter"
    "$bin/make_maps" --family clutter --count 4 --seed 21 --out "$work/c2" 2>/dev/null || fail "make_maps --family clutter"
    diff -r "$work/c1" "$work/c2" >/dev/null || fail "same seed, different clutter worlds"
    [ "$(ls "$work/c1"/*.yaml | wc -l)" -eq 4 ] && [ "$(wc -l <"$work/c1/index.csv")" -eq 5 ] || fail "4 worlds and an index expected"
    head -1 "$work/c1/index.csv" | grep -q "difficulty_bin,width_m,length_m,fill,smoothing,corridor_m,boxes" || fail "index header"
    awk -F, 'NR > 2 && $13 < prev { exit 1 } NR > 1 { prev = $13 }' "$work/c1/index.csv" || fail "index not ordered by difficulty"
    [ "$(ls data/maps/clutter/*.yaml | wc -l)" -eq 300 ] || fail "the committed clutter set has 300 worlds"
    "$bin/compare" --controllers apf --maps clutter --episodes 2 --out "$work/o" --quiet >/dev/null 2>&1 || fail "compare --maps clutter"
    grep -q '"maps": "clutter"' "$work/o/summary.json" || fail "the run is not labelled clutter"
    "$bin/train_leader" --curriculum --layouts clutter --episodes 12 --envs 2 --phase1-end 0 --phase2-end 0 --hidden 16 --head 8 \
      --buffer 500 --batch 8 --learning-starts 16 --validate-every 6 --validation-episodes 1 --out "$work/t" >/dev/null 2>&1 ||
      fail "train_leader --layouts clutter"
    grep -q ',clutter-' "$work/t/training.csv" || fail "no clutter world in phase 3"
    grep -q ',suite-' "$work/t/training.csv" || fail "no suite room in phase 3"
    ;;
  make_maps_suite)
    # suite rooms: deterministic, an index ordered by difficulty, loadable and describable
    "$bin/make_maps" --family suite --count 6 --seed 11 --out "$work/s1" 2>"$work/log" || fail "make_maps --family suite"
    "$bin/make_maps" --family suite --count 6 --seed 11 --out "$work/s2" 2>/dev/null || fail "make_maps --family suite"
    diff -r "$work/s1" "$work/s2" >/dev/null || fail "same seed, different suite rooms"
    grep -q "a tilted inner wall" "$work/log" || fail "feature shares not printed"
    [ "$(ls "$work/s1"/*.yaml | wc -l)" -eq 6 ] && [ "$(wc -l <"$work/s1/index.csv")" -eq 7 ] || fail "6 rooms and an index expected"
    awk -F, 'NR > 2 && $13 < prev { exit 1 } NR > 1 { prev = $13 }' "$work/s1/index.csv" || fail "index not ordered by difficulty"
    "$bin/make_maps" --describe "$work/s1" --csv "$work/d.csv" >"$work/out" || fail "--describe a folder"
    [ "$(grep -c 'difficulty ' "$work/out")" -eq 6 ] && [ "$(wc -l <"$work/d.csv")" -eq 7 ] || fail "six descriptions expected"
    "$bin/make_maps" --describe data/maps/hard.yaml | grep -q "narrowest_passage_m *1.0000" || fail "hard's narrowest passage is its 1 m door"
    # a map whose gap is closed has no reference path: one line, non-zero exit, no CSV
    sed 's/^obstacles:/obstacles:\n  - {center: [4.0, 4.0], size: [2.2, 0.1], yaw: 0}/' data/maps/hard.yaml >"$work/closed.yaml"
    expect_error "no reference path" "$bin/make_maps" --describe "$work/closed.yaml" --csv "$work/c.csv"
    [ ! -e "$work/c.csv" ] || fail "CSV written for a map without a reference path"
    printf 'format: formation-bench-map/1\nname: [\n' >"$work/bad.yaml"
    expect_error "malformed YAML" "$bin/make_maps" --describe "$work/bad.yaml"
    expect_error "no such map" "$bin/make_maps" --describe "$work/none.yaml"
    expect_error "--csv" "$bin/make_maps" --count 2 --csv "$work/x.csv" --out "$work/d" ;;
  make_maps_scale)
    # --scale enlarges every map written: names, positions, sizes and the index's lengths scale,
    # robot-sized numbers stay; a scale that leaves a map infeasible writes nothing
    "$bin/make_maps" --family suite --count 3 --seed 11 --out "$work/s1" 2>/dev/null || fail "make_maps --family suite"
    "$bin/make_maps" --family suite --count 3 --seed 11 --scale 1.5 --fixed hard --out "$work/s2" 2>/dev/null || fail "make_maps --scale 1.5"
    python3 - "$work/s1" "$work/s2" <<'PY' || fail "scaled maps"
import csv, re, sys
one, big = sys.argv[1:]
NUM = r"-?\d+\.?\d*(?:e-?\d+)?"
def numbers(path):  # the map's lengths and positions up to its start region, and what stays
    body = "\n".join(l for l in open(path).read().split("start:")[0].splitlines() if not l.startswith(("format:", "name:")))
    body = re.sub(r"name: [^,}]*", "", body)  # gate names
    kept = r"(?:yaw|bonus|tolerance): (" + NUM + ")"  # angles, rewards and the robot-sized tolerance
    return [float(x) for x in re.findall(NUM, re.sub(kept, "", body))], re.findall(kept, body)
for name in ("suite-00011", "suite-00012", "suite-00013"):
    text = open(f"{big}/{name}-x1.5.yaml").read()
    assert f"name: {name}-x1.5" in text, name
    (a, yaw_a), (b, yaw_b) = numbers(f"{one}/{name}.yaml"), numbers(f"{big}/{name}-x1.5.yaml")
    assert len(a) == len(b) > 20 and yaw_a == yaw_b, name
    for x, y in zip(a, b):
        assert abs(y - 1.5 * x) < 1e-6 * max(1, abs(x)), (name, x, y)
    assert "tolerance: 0.3" in text and "follower_max_distance: 0.8" in text, name
rows = {r["file"]: r for r in csv.DictReader(open(f"{one}/index.csv"))}
for r in csv.DictReader(open(f"{big}/index.csv")):
    small = rows[r["file"].replace("-x1.5", "")]
    for k in ("width_m", "height_m", "door_m"):
        assert abs(float(r[k]) - 1.5 * float(small[k])) < 2e-3, (k, r[k], small[k])
    assert float(r["path_length_m"]) > 1.4 * float(small["path_length_m"]), r["file"]
PY
    [ -s "$work/s2/hard-x1.5.yaml" ] || fail "no scaled fixed map"
    expect_error "leaves a map infeasible" "$bin/make_maps" --family suite --count 3 --seed 11 --scale 0.25 --out "$work/s3"
    [ -z "$(ls "$work/s3")" ] || fail "maps written under a refused scale"
    expect_error "--scale must be in" "$bin/make_maps" --count 2 --scale nan --out "$work/s4"
    expect_error "--scale must be in" "$bin/make_maps" --count 2 --scale 9 --out "$work/s4" ;;
  compare_suite)
    # the committed suite: descriptors and score per episode, success by difficulty, its figure
    "$bin/compare" --controllers apf:waypoints=1,apf --maps suite --episodes 12 --out "$work/o" --quiet >/dev/null || fail "compare --maps suite"
    [ -s "$work/o/success_vs_difficulty.png" ] && [ -s "$work/o/success_vs_difficulty.svg" ] || fail "no success_vs_difficulty figure"
    python3 - "$work/o" <<'PY' || fail "suite outputs"
import csv, json, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/episodes.csv")))
assert len(rows) == 24, len(rows)
index = {r["name"]: r for r in csv.DictReader(open("data/maps/suite/index.csv"))}
for r in rows:
    assert r["map"] == "suite-%05d" % (int(r["episode"]) + 1), (r["map"], r["episode"])  # room i mod 300, by name
    d = index[r["map"]]
    assert abs(float(r["difficulty"]) - float(d["difficulty"])) < 1e-3 and r["difficulty_bin"] == d["difficulty_bin"]
    assert abs(float(r["path_length_m"]) - float(d["path_length_m"])) < 1e-3
    t_ref = float(r["path_length_m"]) / 0.5
    want = 0.0 if r["outcome"] != "success" else t_ref / min(max(float(r["time_s"]), 2 * t_ref), 8 * t_ref)
    assert abs(float(r["score"]) - want) < 1e-4, (r["score"], want)
s = json.load(open(out + "/summary.json"))
for run in s["runs"]:
    bins = run["by_difficulty"]
    assert sum(b["episodes"] for b in bins) == 12 and len(bins) >= 2, bins
    mine = [r for r in rows if r["label"] == run["label"]]
    for b in bins:
        eps = [r for r in mine if int(r["difficulty_bin"]) == b["bin"]]
        assert len(eps) == b["episodes"]
        assert abs(b["success_rate"] - sum(r["outcome"] == "success" for r in eps) / len(eps)) < 1e-5
        assert b["success_rate_ci95"][0] - 1e-9 <= b["success_rate"] <= b["success_rate_ci95"][1] + 1e-9, b
    assert abs(run["score_mean"] - sum(float(r["score"]) for r in mine) / 12) < 1e-4
PY
    rm -rf "$work/o"
    # one map: one bin, no difficulty figure
    "$bin/compare" --controllers apf:waypoints=1 --maps hard --episodes 3 --out "$work/o" --quiet >/dev/null || fail "compare hard"
    [ ! -e "$work/o/success_vs_difficulty.png" ] || fail "difficulty figure for a single bin"
    grep -q '"by_difficulty": \[{"bin": 1, "label": "1 (easiest)", "episodes": 3' "$work/o/summary.json" || fail "hard is in bin 1" ;;
  compare_models_side_by_side)
    # one dqn per model file: labels, model paths, ablations and a paired comparison in summary.json
    "$bin/compare" --controllers dqn,dqn:model=data/models/ablations/no-dueling.pt --maps easy --episodes 3 --out "$work/o" --quiet >"$work/table" || fail "two models"
    grep -q '"label": "dqn:model=data/models/ablations/no-dueling.pt"' "$work/o/summary.json" || fail "label"
    grep -q '"ablation": \["no-dueling"\]' "$work/o/summary.json" || fail "the second model's ablation"
    grep -q '"path": "data/models/ablations/no-dueling.pt"' "$work/o/summary.json" || fail "the second model's path"
    grep -q '"command": "compare --controllers dqn:model=data/models/ablations/no-dueling.pt --maps easy --episodes 3 --seed 1 --delay 4"' "$work/o/summary.json" || fail "command"
    grep -q '"paired": \[' "$work/o/summary.json" && grep -q '"a": "dqn", "b": "dqn:model=' "$work/o/summary.json" || fail "paired comparison"
    rm -rf "$work/o"
    expect_error "cannot open" "$bin/compare" --controllers dqn:model=/no/such.pt --episodes 2 --out "$work/o" ;;
  train_leader_bad_input)
    expect_error "--episodes must be in" "$bin/train_leader" --episodes 100000001 --out "$work/t"
    expect_error "--validation-episodes must be in" "$bin/train_leader" --validation-episodes 1000001 --out "$work/t"
    expect_error "--seed must be in" "$bin/train_leader" --seed 268435456 --out "$work/t"
    expect_error "--hold-at-stop needs --stop-after" "$bin/train_leader" --hold-at-stop --out "$work/t"
    expect_error "--lr" "$bin/train_leader" --lr nan --out "$work/t"
    expect_error "unknown ablation" "$bin/train_leader" --ablation no-brain --out "$work/t"
    expect_error "--envs" "$bin/train_leader" --envs 0 --out "$work/t"
    expect_error "--layouts" "$bin/train_leader" --curriculum --layouts sideways --out "$work/t"
    expect_error "--guidance must be gate or path" "$bin/train_leader" --guidance teleport --out "$work/t"
    expect_error "--guidance-margin" "$bin/train_leader" --guidance path --guidance-margin 2 --out "$work/t"
    expect_error "--formation-cap" "$bin/train_leader" --formation-cap 0 --out "$work/t"
    expect_error "--follower-buffer must be in (0, 1]" "$bin/train_leader" --follower-buffer 1.5 --out "$work/t"
    expect_error "--follower-penalty must be in" "$bin/train_leader" --follower-penalty -1 --out "$work/t"
    expect_error "--follower-penalty must be a finite number" "$bin/train_leader" --follower-penalty inf --out "$work/t"
    expect_error "--leader-buffer must be in (0, 1]" "$bin/train_leader" --leader-buffer 0 --out "$work/t"
    expect_error "--leader-penalty must be in" "$bin/train_leader" --leader-penalty 11 --out "$work/t"
    expect_error "--formation-weight must be in" "$bin/train_leader" --formation-weight -0.1 --out "$work/t"
    expect_error "--max-speed must be in (0, 0.5]" "$bin/train_leader" --max-speed 0.6 --out "$work/t"
    expect_error "--max-speed must be a finite number" "$bin/train_leader" --max-speed nan --out "$work/t"
    expect_error "--sensing must be paper or follower" "$bin/train_leader" --sensing sonar --out "$work/t"
    expect_error "--followers must be in \[1, 4\]" "$bin/train_leader" --followers 5 --out "$work/t"
    expect_error "--formation must be chain or wedge" "$bin/train_leader" --formation ring --out "$work/t" ;;
  train_leader_resume_path)
    # A path-guided run with follower sensing in suite rooms stopped by --max-minutes and resumed
    # gives the bytes of the uninterrupted run: the guide's progress and route and the 57-feature
    # observations are in the environment states.
    args=(--curriculum --layouts suite --guidance path --guidance-margin 0.25 --sensing follower --phase1-end 0.05 --phase2-end 0.15
          --episodes 160 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32 --learning-starts 64
          --validate-every 80 --validation-episodes 4)
    "$bin/train_leader" "${args[@]}" --out "$work/ref" --update-threads 1 >/dev/null 2>&1 || fail "uninterrupted run"
    grep -q 'guidance: path' "$work/ref/model_last.pt" || fail "model_last.pt does not record its guidance"
    grep -aq '^sensing: follower' "$work/ref/model_last.pt" && grep -aq '^observation_size: 57' "$work/ref/model_last.pt" ||
      fail "model_last.pt does not record its sensing"
    # compare gives the model the world it was trained in (a 57-feature model in a 36-feature
    # world would be refused)
    "$bin/compare" --controllers dqn:model="$work/ref/model_last.pt" --maps suite --episodes 2 --out "$work/c" --quiet >/dev/null 2>&1 ||
      fail "compare with a follower-sensing model"
    grep -q '"episodes": 2' "$work/c/summary.json" || fail "compare summary of the follower-sensing model"
    "$bin/train_leader" "${args[@]}" --out "$work/a" --stop-after 60 --update-threads 2 >/dev/null 2>&1 || fail "stopped run"
    [ "$(wc -l <"$work/a/training.csv")" -lt "$(wc -l <"$work/ref/training.csv")" ] || fail "the run was not interrupted"
    "$bin/train_leader" "${args[@]}" --out "$work/a" --resume --update-threads 2 >/dev/null 2>&1 || fail "resume"
    for f in training.csv validation.csv model_last.pt; do
      cmp -s "$work/ref/$f" "$work/a/$f" || fail "$f differs from the uninterrupted run"
    done ;;
  train_leader_followers)
    # A curriculum with a wedge of three stopped and resumed gives the bytes of the uninterrupted
    # run (every follower's state is in the saved environments), and the model records its formation.
    args=(--curriculum --layouts suite --followers 3 --formation wedge --phase1-end 0.05 --phase2-end 0.15
          --episodes 120 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32 --learning-starts 64
          --validate-every 60 --validation-episodes 3)
    "$bin/train_leader" "${args[@]}" --out "$work/ref" --update-threads 1 >/dev/null 2>&1 || fail "uninterrupted run"
    grep -aq 'followers: 3' "$work/ref/model_last.pt" && grep -aq 'formation: wedge' "$work/ref/model_last.pt" ||
      fail "model_last.pt does not record its formation"
    "$bin/train_leader" "${args[@]}" --out "$work/a" --stop-after 50 --update-threads 1 >/dev/null 2>&1 || fail "stopped run"
    [ "$(wc -l <"$work/a/training.csv")" -lt "$(wc -l <"$work/ref/training.csv")" ] || fail "the run was not interrupted"
    "$bin/train_leader" "${args[@]}" --out "$work/a" --resume --update-threads 1 >/dev/null 2>&1 || fail "resume"
    for f in training.csv validation.csv model_last.pt; do
      cmp -s "$work/ref/$f" "$work/a/$f" || fail "$f differs from the uninterrupted run"
    done ;;
  train_leader_throughput)
    # throughput.csv: the learner's and the actor's rates over the run, a row at the end of a
    # session at least; the progress line gives both rates
    args=(--maps easy --episodes 120 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32
          --learning-starts 64 --validate-every 0 --update-threads 1)
    "$bin/train_leader" "${args[@]}" --out "$work/t" >/dev/null 2>"$work/err" || { cat "$work/err"; fail "run"; }
    grep -q "upd/s [0-9.]* dec/s" "$work/err" || fail "the progress line lacks the actor's rate"
    python3 - "$work/t/throughput.csv" <<'PY' || fail "throughput.csv"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows, "no row"
last = rows[-1]
assert int(last["episode"]) == 120, last
assert float(last["updates_per_s"]) > 0 and float(last["decisions_per_s"]) > 0, last
assert float(last["learner_updates_per_busy_s"]) >= float(last["updates_per_s"]), last
assert 0 < float(last["learner_busy"]) <= 1 and 0 < float(last["actor_busy"]) <= 1, last
PY
    ;;
  train_leader_average)
    # --average-tau: the run trains exactly as without it (training.csv), validates and saves the
    # average (at rate 1 the average is the online network: validation.csv and the final network
    # are the plain run's), keeps the online network as model_last_online.pt, and an interrupted
    # and resumed run ends with the same average (it is in the checkpoint).
    args=(--maps easy --episodes 120 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32
          --learning-starts 64 --validate-every 60 --validation-episodes 4 --update-threads 1)
    "$bin/train_leader" "${args[@]}" --out "$work/plain" >/dev/null 2>&1 || fail "plain run"
    "$bin/train_leader" "${args[@]}" --average-tau 1 --out "$work/one" >/dev/null 2>&1 || fail "rate-1 run"
    for f in training.csv validation.csv; do
      cmp -s "$work/plain/$f" "$work/one/$f" || fail "--average-tau 1: $f differs from the plain run"
    done
    cmp -s "$work/one/model_last.pt" "$work/one/model_last_online.pt" || fail "--average-tau 1: the average is not the online network"
    "$bin/train_leader" "${args[@]}" --average-tau 0.05 --out "$work/avg" >/dev/null 2>&1 || fail "averaged run"
    cmp -s "$work/plain/training.csv" "$work/avg/training.csv" || fail "averaging changed the training"
    cmp -s "$work/avg/model_last.pt" "$work/avg/model_last_online.pt" && fail "the average is the online network"
    grep -aq '^  average-tau: 0.050000000000000003$' "$work/avg/model_last.pt" || fail "the model does not record its averaging"
    "$bin/train_leader" "${args[@]}" --average-tau 0.05 --out "$work/cut" --stop-after 40 >/dev/null 2>&1 || fail "stopped run"
    [ "$(wc -l <"$work/cut/training.csv")" -lt "$(wc -l <"$work/avg/training.csv")" ] || fail "the run was not interrupted"
    "$bin/train_leader" "${args[@]}" --average-tau 0.05 --out "$work/cut" --resume >/dev/null 2>&1 || fail "resume"
    for f in training.csv validation.csv model_last.pt model_best.pt model_last_online.pt; do
      cmp -s "$work/avg/$f" "$work/cut/$f" || fail "resumed: $f differs from the uninterrupted run"
    done
    expect_error "average-tau must be in" "$bin/train_leader" --average-tau 2 --out "$work/bad" ;;
  train_leader_preset)
    # --preset stable is its flags (the same run as with them spelled out, recorded in
    # settings.yaml), a flag given on the command line wins over the preset, and an unknown
    # preset is refused
    args=(--maps easy --episodes 60 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32
          --learning-starts 64 --validate-every 30 --validation-episodes 4 --update-threads 1)
    "$bin/train_leader" "${args[@]}" --preset stable --out "$work/p" >/dev/null 2>&1 || fail "preset run"
    "$bin/train_leader" "${args[@]}" --lr 1e-4 --lr-end 0 --average-tau 1e-4 --out "$work/f" >/dev/null 2>&1 || fail "flags run"
    for f in training.csv validation.csv; do
      cmp -s "$work/p/$f" "$work/f/$f" || fail "--preset stable: $f differs from the run with its flags"
    done
    for kv in 'preset: "stable"' 'lr: "0.0001' 'lr-end: "0"' 'average-tau: "0.0001'; do
      grep -q "^$kv" "$work/p/settings.yaml" || fail "settings.yaml lacks $kv"
    done
    "$bin/train_leader" "${args[@]}" --preset stable --lr 3e-4 --out "$work/o" >/dev/null 2>&1 || fail "preset with --lr"
    grep -q '^lr: "0.0002999' "$work/o/settings.yaml" && grep -q '^lr-end: "0"' "$work/o/settings.yaml" || fail "--lr does not win over the preset"
    expect_error "preset must be paper or stable" "$bin/train_leader" --preset fast --out "$work/bad" ;;
  compare_unknown_maps)
    # maps in other layouts: two inner walls, a door in the top wall, a door in the left wall
    "$bin/compare" --controllers apf:waypoints=1,ompl:checks=300 --maps data/maps/extra --episodes 2 --out "$work/o" --quiet >"$work/table" || fail "compare on extra maps"
    grep -q '"maps": "data/maps/extra"' "$work/o/summary.json" || fail "summary" ;;
  train_leader_kill_resume)
    # A run stopped at a checkpoint (--max-minutes, SIGTERM, kill -9 after a checkpoint) and
    # resumed gives the same training.csv, validation.csv and final network bytes as the same
    # run uninterrupted: the episodes in flight, frame stacks, delay lines and generators are
    # all in the checkpoint. diagnostics.csv has a line per validation (3 here) with finite
    # learner statistics.
    args=(--maps easy --episodes 240 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32
          --learning-starts 64 --validate-every 80 --validation-episodes 4)
    "$bin/train_leader" "${args[@]}" --out "$work/ref" --update-threads 1 >/dev/null 2>&1 || fail "uninterrupted run"
    full=$(wc -l <"$work/ref/training.csv")
    [ "$(wc -l <"$work/ref/diagnostics.csv")" -eq 4 ] || fail "diagnostics.csv: want a header and 3 validations"
    awk -F, 'NR == 1 { if ($1 != "episode" || $3 != "loss_mean" || $4 != "q_mean" || $21 != "hard_greedy_q" || NF != 24) exit 1; next }
             { if ($2 <= 0 || $4 == "nan" || $5 <= 0 || $7 <= 0 || $9 < 0 || $12 <= 0 || NF != 24) exit 1
               for (k = 21; k <= 24; ++k) if ($k == "nan" || $k == "inf" || $k == "-nan" || $k == 0) exit 1 }' "$work/ref/diagnostics.csv" ||
      fail "diagnostics.csv: bad header or non-positive statistics: $(cat "$work/ref/diagnostics.csv")"
    # its failure fractions and validation.csv's success add up to 1 on each set
    paste -d, "$work/ref/validation.csv" "$work/ref/diagnostics.csv" | awk -F, 'NR > 1 {
        h = $2 + $18 + $19 + $20 + $21; g = $3 + $22 + $23 + $24 + $25
        if (h < 0.999 || h > 1.001 || g < 0.999 || g > 1.001) exit 1 }' ||
      fail "diagnostics.csv: failures and successes do not add up: $(paste -d, "$work/ref/validation.csv" "$work/ref/diagnostics.csv")"
    same_as_ref() {  # $1: run folder, $2: how it was stopped
      cmp -s "$work/ref/training.csv" "$1/training.csv" || fail "$2: training.csv differs from the uninterrupted run"
      cmp -s "$work/ref/validation.csv" "$1/validation.csv" || fail "$2: validation.csv differs"
      cmp -s "$work/ref/diagnostics.csv" "$1/diagnostics.csv" || fail "$2: diagnostics.csv differs"
      cmp -s "$work/ref/model_last.pt" "$1/model_last.pt" || fail "$2: model_last.pt differs"
      cmp -s "$work/ref/model_best.pt" "$1/model_best.pt" || fail "$2: model_best.pt differs"
    }
    stopped_early() {  # $1: run folder, $2: how
      [ "$(wc -l <"$1/training.csv")" -lt "$full" ] || fail "$2: the run was not interrupted (too fast a machine?)"
    }
    # 1. --stop-after: a clean stop at a defined point, whatever the machine's speed
    "$bin/train_leader" "${args[@]}" --out "$work/a" --stop-after 60 >/dev/null 2>&1 || fail "stopped run"
    stopped_early "$work/a" "--max-minutes"
    "$bin/train_leader" "${args[@]}" --out "$work/a" --resume >/dev/null 2>"$work/err" || { cat "$work/err"; fail "resume"; }
    grep -q "resuming" "$work/err" || fail "resume did not say so"
    same_as_ref "$work/a" "--max-minutes"
    # 2. SIGTERM, sent while the run holds at a defined point (--hold-at-stop)
    hold_then() {  # $1: folder, $2: signal; the run holds at episode 100 until the signal comes
      "$bin/train_leader" "${args[@]}" --out "$1" --stop-after 100 --hold-at-stop >/dev/null 2>"$1.err" &
      pid=$!
      for _ in $(seq 1 600); do grep -q "holding at episode" "$1.err" 2>/dev/null && break; sleep 0.1; done
      grep -q "holding at episode" "$1.err" || fail "$2: the run never held"
      kill "-$2" $pid
    }
    hold_then "$work/b" TERM
    wait $pid || fail "SIGTERM: no clean stop"
    stopped_early "$work/b" "SIGTERM"
    "$bin/train_leader" "${args[@]}" --out "$work/b" --resume >/dev/null 2>&1 || fail "resume after SIGTERM"
    same_as_ref "$work/b" "SIGTERM"
    # 3. kill -9 while it holds, after its checkpoint
    hold_then "$work/c" KILL
    wait $pid 2>/dev/null
    [ -s "$work/c/checkpoint.pt" ] || fail "no checkpoint before the kill"
    stopped_early "$work/c" "kill -9"
    "$bin/train_leader" "${args[@]}" --out "$work/c" --resume >/dev/null 2>&1 || fail "resume after kill -9"
    same_as_ref "$work/c" "kill -9"
    ls "$work/c" | grep -q '\.tmp' && fail "temporary checkpoint left behind"
    grep -Eq '^source-version: "([0-9a-f]{12}(-dirty)?|unknown)"$' "$work/c/settings.yaml" || fail "settings.yaml lacks the source version"
    # resuming a finished run changes nothing: no validation line appended (240 episodes, not a
    # multiple of --validate-every 100, so the run ends with a validation of its own), same networks
    fargs=("${args[@]/#80/100}")  # --validate-every 100
    "$bin/train_leader" "${fargs[@]}" --out "$work/f" >/dev/null 2>&1 || fail "run to finish"
    before=$(cat "$work/f"/validation.csv "$work/f"/diagnostics.csv "$work/f"/training.csv "$work/f"/model_*.pt | md5sum)
    "$bin/train_leader" "${fargs[@]}" --out "$work/f" --resume >"$work/out2" 2>&1 || fail "resume of a finished run"
    grep -q "(finished)" "$work/out2" || fail "a finished run should say so when resumed"
    [ "$(cat "$work/f"/validation.csv "$work/f"/diagnostics.csv "$work/f"/training.csv "$work/f"/model_*.pt | md5sum)" = "$before" ] ||
      fail "resuming a finished run changed its logs or networks"
    expect_error "--resume" "$bin/train_leader" "${args[@]}" --out "$work/c" ;;
  train_leader_nstep_resume)
    # --n-step 3: the steps waiting to become n-step transitions are in the checkpoint, so a run
    # stopped and resumed gives the uninterrupted run's bytes; and the switch changes the run.
    # The uninterrupted run updates on one thread, the other on two: the same bytes again (the
    # model file does not record the threads).
    args=(--maps easy --episodes 240 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32
          --learning-starts 64 --validate-every 80 --validation-episodes 4)
    "$bin/train_leader" "${args[@]}" --out "$work/one" >/dev/null 2>&1 || fail "one-step run"
    args+=(--n-step 3)
    "$bin/train_leader" "${args[@]}" --out "$work/ref" --update-threads 1 >/dev/null 2>&1 || fail "uninterrupted run"
    grep -q '^n-step: "3"$' "$work/ref/settings.yaml" || fail "settings.yaml lacks n-step"
    cmp -s "$work/ref/training.csv" "$work/one/training.csv" && fail "--n-step 3 trained as --n-step 1"
    "$bin/train_leader" "${args[@]}" --out "$work/a" --stop-after 60 --update-threads 2 >/dev/null 2>&1 || fail "stopped run"
    [ "$(wc -l <"$work/a/training.csv")" -lt "$(wc -l <"$work/ref/training.csv")" ] || fail "the run was not interrupted"
    "$bin/train_leader" "${args[@]}" --out "$work/a" --resume --update-threads 2 >/dev/null 2>&1 || fail "resume"
    for f in training.csv validation.csv diagnostics.csv model_last.pt model_best.pt; do
      cmp -s "$work/ref/$f" "$work/a/$f" || fail "$f differs from the uninterrupted run"
    done
    expect_error "--n-step must be in" "$bin/train_leader" --n-step 0 --out "$work/x"
    expect_error "--update-threads must be 0, 1 or 2" "$bin/train_leader" --update-threads 3 --out "$work/x" ;;
  train_leader_learner)
    # --learner torch: LibTorch's autograd and Adam compute the updates. The switch reaches the
    # update (the run differs from the native one in its losses), is recorded, and repeats.
    update_switch learner torch native "" ""
    expect_error "--learner must be native or torch" "$bin/train_leader" --learner autograd --out "$work/x" ;;
  train_leader_gemm)
    # --gemm onednn: oneDNN's sgemm computes the native update's products. The switch reaches the
    # update (another run than OpenBLAS's), is recorded, repeats byte for byte on one thread or two,
    # and a checkpoint resumes on it.
    update_switch gemm onednn openblas "--update-threads 2" "--update-threads 1"
    "$bin/train_leader" "${small_run[@]}" --gemm onednn --stop-after 60 --out "$work/r" >/dev/null 2>&1 || fail "interrupted run"
    [ "$(wc -l <"$work/r/training.csv")" -lt "$(wc -l <"$work/switch-1/training.csv")" ] || fail "the run was not interrupted"
    "$bin/train_leader" "${small_run[@]}" --gemm onednn --resume --out "$work/r" >/dev/null 2>&1 || fail "resumed run"
    for f in training.csv validation.csv model_last.pt; do
      cmp -s "$work/r/$f" "$work/switch-1/$f" || fail "$f of the resumed onednn run differs from the uninterrupted one"
    done
    expect_error "--gemm must be openblas or onednn" "$bin/train_leader" --gemm mkl --out "$work/x"
    expect_error "--gemm onednn needs --learner native" "$bin/train_leader" --gemm onednn --learner torch --out "$work/x" ;;
  compare_ompl_log)
    # OMPL benchmark logs -> Debian's ompl_benchmark_statistics -> the SQLite database of
    # Planner Arena: one experiment per map set and delay, one planner config per controller,
    # one run per episode carrying the values of episodes.csv.
    command -v ompl_benchmark_statistics >/dev/null || fail "ompl_benchmark_statistics missing (Debian package ompl-demos)"
    "$bin/compare" --controllers apf:waypoints=1,ompl:checks=300 --maps easy,hard --episodes 3 --out "$work/o" \
      --ompl-log "$work/logs" --sqlite "$work/direct.db" --quiet >/dev/null || fail "compare --ompl-log --sqlite"
    [ "$(ls "$work/logs" | wc -l)" -eq 2 ] || fail "one log per map set and delay expected"
    ompl_benchmark_statistics "$work"/logs/*.log -d "$work/b.db" >/dev/null || fail "ompl_benchmark_statistics refused the logs"
    python3 - "$work/b.db" "$work/o/episodes.csv" <<'PY' || fail "database content"
import csv, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
q = lambda s: db.execute(s).fetchall()
exps = q("SELECT id, name, version, runcount, maps, delay FROM experiments ORDER BY id")
assert [(e[4], e[5]) for e in exps] == [("easy", 4), ("hard", 4)], exps
assert all(e[2] == "OMPL 1.5.2" and e[3] == 3 for e in exps), exps
planners = q("SELECT name FROM plannerConfigs ORDER BY id")
assert [p[0] for p in planners] == ["apf:waypoints=1", "ompl:checks=300"], planners
status = [r[0] for r in q("SELECT description FROM enums WHERE name = 'status' ORDER BY value")]
rows = q("""SELECT e.maps, p.name, r.episode, r.seed, r.status, r.solved, r.decisions, r.episode_time,
                   r.final_distance, r.solution_length, r.formation_error_mean, r.follower_min_clearance, r.plans
            FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id""")
assert len(rows) == 12, len(rows)
got = {(r[0], r[1], r[2]): r for r in rows}
close = lambda a, b: abs(float(a) - float(b)) <= 1e-5 * max(1.0, abs(float(b)))
for e in csv.DictReader(open(sys.argv[2])):
    r = got[(e["maps"], e["label"], int(e["episode"]))]
    assert str(r[3]) == e["seed"], (r, e)
    assert status[r[4]] == e["outcome"] and r[5] == (e["outcome"] == "success"), (r, e)
    assert r[6] == int(e["decisions"]) and r[12] == int(e["plans"]), (r, e)
    for v, k in zip(r[7:12], ["time_s", "final_dist_m", "leader_path_m", "formation_err_mean_m", "follower_min_clear_m"]):
        assert close(v, e[k]), (k, v, e[k])
PY
    # compare --sqlite writes the same database directly: same tables, columns and values.
    python3 - "$work/b.db" "$work/direct.db" <<'PY' || fail "--sqlite differs from ompl_benchmark_statistics"
import sqlite3, sys
a, b = sqlite3.connect(sys.argv[1]), sqlite3.connect(sys.argv[2])
for table in ["experiments", "plannerConfigs", "enums", "runs", "progress"]:
    ca = [c[1:3] for c in a.execute("PRAGMA table_info(%s)" % table)]
    cb = [c[1:3] for c in b.execute("PRAGMA table_info(%s)" % table)]
    assert ca == cb, (table, ca, cb)
    ra = a.execute("SELECT * FROM %s ORDER BY 1, 2" % table).fetchall()
    rb = b.execute("SELECT * FROM %s ORDER BY 1, 2" % table).fetchall()
    assert ra == rb, (table, [x for x in zip(ra, rb) if x[0] != x[1]][:2])
    if table == "runs":
        assert len(ra) == 12, len(ra)
PY
    ;;
  study_merge)
    # make study's merge: group summaries -> study.json with groups, commands and paired results,
    # and the generated tables of docs/study.md
    mkdir -p "$work/r/build/study/full-maps" "$work/r/build/study/baselines-maps" "$work/r/docs"
    "$bin/compare" --controllers apf:waypoints=1 --maps easy,hard --episodes 3 --out "$work/r/build/study/full-maps" --quiet >/dev/null || fail "compare"
    "$bin/compare" --controllers apf,apf:waypoints=1 --maps easy --episodes 3 --out "$work/r/build/study/baselines-maps" --quiet >/dev/null || fail "compare"
    printf 'intro\n<!-- study:full-maps -->\nstale\n<!-- /study:full-maps -->\n<!-- study:paired -->\n<!-- /study:paired -->\nend\n' >"$work/r/docs/study.md"
    # with jobs missing the merge refuses and names them; --partial merges and says so
    FB_STUDY_ROOT="$work/r" python3 scripts/study.py --merge-only 2>"$work/err" && fail "merge of an incomplete study"
    grep -q "cannot merge, 26 jobs not done: train/full/seed-1; " "$work/err" || { cat "$work/err"; fail "missing jobs not named"; }
    [ ! -e "$work/r/data/results/study.json" ] || fail "study.json written by a refused merge"
    FB_STUDY_ROOT="$work/r" python3 scripts/study.py --merge-only --partial 2>"$work/err" || { cat "$work/err"; fail "merge"; }
    j="$work/r/data/results/study.json"
    python3 - "$j" <<'PY' || fail "study.json content"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["format"] == "formation-bench-study/1"
groups = [r["group"] for r in s["runs"]]
assert groups == ["full-maps", "full-maps", "baselines-maps", "baselines-maps"], groups
assert all(r["command"].startswith("compare --controllers ") and "--out" not in r["command"] for r in s["runs"])
assert [(p["group"], p["a"], p["b"]) for p in s["paired"]] == [("baselines-maps", "apf", "apf:waypoints=1")], s["paired"]
assert len(s["groups"]) >= 6
assert s["complete"] is False and s["seeds"] == [1, 2, 3]
PY
    grep -q "stale" "$work/r/docs/study.md" && fail "table not refreshed"
    grep -q "| hard | " "$work/r/docs/study.md" || fail "full-maps table"
    grep -q "| baselines-maps | easy | 4 | apf | apf:waypoints=1 |" "$work/r/docs/study.md" || fail "paired table"
    grep -q "ablations-hard has not run yet" "$work/err" || fail "missing groups not reported"
    # the verdict grades the pooled p-value by how many seeds point the same way
    python3 - <<'PY' || fail "verdicts"
import sys
sys.path.insert(0, "scripts")
from study_merge import verdict, mcnemar_p
def entry(a_only, b_only, diffs):
    return {"variant": "no-per", "seeds": list(range(1, len(diffs) + 1)), "per_seed_vs_full": list(enumerate(diffs, 1)),
            "paired_vs_full": {"a_only": a_only, "b_only": b_only, "mcnemar_p": mcnemar_p(a_only, b_only)}}
v = verdict(entry(40, 14, [-0.002, -0.02, -0.01]))
assert v.startswith("worse than the full system: strong evidence") and "3 of 3 worse" in v, v
v = verdict(entry(84, 46, [0.006, -0.07, 0.02]))
assert v.startswith("seeds disagree: pooled worse") and "1 of 3" in v, v
v = verdict(entry(26, 66, [0.004, 0.064, 0.012]))
assert v.startswith("better than the full system: strong evidence"), v
v = verdict(entry(16, 4, [-0.002, -0.014, -0.008]))
assert v.startswith("worse than the full system: weak evidence"), v
v = verdict(entry(9, 0, [-0.018]))
assert v == "worse than the full system on these episodes (p = 0.0039), but from 1 seed only", v
assert verdict(entry(0, 0, [0, 0, 0])) == "no episode differs (3 seeds)"
assert verdict(entry(9, 4, [-0.018, 0, 0.008])).startswith("no detectable difference (p = 0.27")
PY
    ;;
  paired_script)
    # scripts/paired.py pairs leaders of separate runs as compare pairs those of one run, and
    # refuses runs whose episodes differ
    "$bin/compare" --controllers apf,apf:waypoints=1 --maps hard --episodes 12 --out "$work/both" --quiet >/dev/null || fail "compare"
    "$bin/compare" --controllers apf --maps hard --episodes 12 --out "$work/a" --quiet >/dev/null || fail "compare a"
    "$bin/compare" --controllers apf:waypoints=1 --maps hard --episodes 12 --out "$work/b" --quiet >/dev/null || fail "compare b"
    want=$(python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['paired'][0]; print('%d / %d' % (p['a_only'], p['b_only']))" "$work/both/summary.json")
    python3 scripts/paired.py "$work/a" "$work/b" --ref apf >"$work/out" || fail "paired.py"
    grep -q "apf:waypoints=1 .* $want, p = " "$work/out" || { cat "$work/out"; fail "paired.py does not give compare's $want"; }
    gzip "$work/b/episodes.csv"  # committed runs keep their episodes compressed
    python3 scripts/paired.py "$work/a" "$work/b" --ref apf >"$work/out2" || fail "paired.py on episodes.csv.gz"
    cmp -s "$work/out" "$work/out2" || fail "paired.py reads a compressed episodes.csv otherwise"
    # and the clearance and formation error on the episodes both succeed in, as compare's
    "$bin/compare" --controllers apf:waypoints=1,apf:waypoints=1,v_max=0.3 --maps hard --episodes 12 --out "$work/slow" --quiet >/dev/null || fail "compare slow"
    both=$(python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['paired'][0]; c=p['both_follower_min_clearance_m']; f=p['both_formation_error_m']; print('both %d: clearance %.3f / %.3f m, formation error %.3f / %.3f m' % (p['both'], c[0], c[1], f[0], f[1]))" "$work/slow/summary.json")
    case "$both" in "both 0:"*) fail "no episode both succeed in: the check would be empty" ;; esac
    python3 scripts/paired.py "$work/slow" --ref apf:waypoints=1 >"$work/out" || fail "paired.py slow"
    grep -qF "$both" "$work/out" || { cat "$work/out"; fail "paired.py does not give compare's '$both'"; }
    # --label keeps a leader whose label holds commas, and only it beside the reference
    python3 scripts/paired.py "$work/slow" "$work/both" --ref apf:waypoints=1 --label apf:waypoints=1,v_max=0.3 >"$work/out" || fail "paired.py --label"
    grep -qF "$both" "$work/out" || { cat "$work/out"; fail "--label dropped the leader it names"; }
    grep -q "^apf " "$work/out" && { cat "$work/out"; fail "--label kept a leader it does not name"; }
    "$bin/compare" --controllers apf:waypoints=1 --maps hard --episodes 12 --seed 2 --out "$work/c" --quiet >/dev/null || fail "compare c"
    python3 scripts/paired.py "$work/a" "$work/c" --ref apf 2>"$work/err" && fail "paired runs of other episodes"
    grep -q "not the same episodes" "$work/err" || fail "no reason given" ;;
  plot_runs)
    # leaders of separate runs in one success-by-difficulty figure; bad input gets one line
    "$bin/compare" --controllers apf:waypoints=1 --maps suite --episodes 10 --out "$work/a" --quiet >/dev/null || fail "compare a"
    "$bin/compare" --controllers apf --maps suite --episodes 10 --out "$work/b" --quiet >/dev/null || fail "compare b"
    "$bin/plot_runs" --maps suite --out "$work/fig" "$work/a" "$work/b/summary.json" 2>"$work/err" || { cat "$work/err"; fail "plot_runs"; }
    grep -q "2 leaders" "$work/err" || fail "both runs drawn"
    "$bin/plot_runs" --maps suite --out "$work/one" --only apf:waypoints=1 "$work/a" "$work/b" 2>"$work/err" || fail "plot_runs --only"
    grep -q "1 leaders" "$work/err" || fail "--only draws the one leader"
    expect_error "some --only labels are in no run given" "$bin/plot_runs" --out "$work/x" --only ompl "$work/a"
    expect_error "give one --name per --only" "$bin/plot_runs" --out "$work/x" --only apf:waypoints=1 --name A --name B "$work/a"
    "$bin/plot_runs" --maps suite --out "$work/named" --only apf:waypoints=1 --name "APF, gate waypoints" "$work/a" 2>"$work/err" || { cat "$work/err"; fail "plot_runs --name"; }
    "$bin/plot_runs" --maps suite --out "$work/one2" --only apf:waypoints=1 "$work/a" 2>/dev/null || fail "plot_runs again"
    cmp -s "$work/one.svg" "$work/one2.svg" || fail "plot_runs: the same figure drawn twice differs"
    cmp -s "$work/one.svg" "$work/named.svg" && fail "plot_runs --name: the legend did not change"
    [ -s "$work/fig.png" ] && [ -s "$work/fig.svg" ] || fail "figure files"
    expect_error "no such file" "$bin/plot_runs" --out "$work/x" "$work/none"
    # success against the number of followers: a point per run at its followers
    "$bin/compare" --controllers apf --maps suite --episodes 10 --followers 3 --out "$work/f3" --quiet >/dev/null || fail "compare f3"
    "$bin/plot_runs" --against followers --out "$work/nf" "$work/b" "$work/f3" 2>"$work/err" || { cat "$work/err"; fail "plot_runs --against followers"; }
    grep -q "1 leaders" "$work/err" && [ -s "$work/nf.png" ] || fail "one leader at 1 and 3 followers"
    expect_error "a second run of 'apf' with 3 followers" "$bin/plot_runs" --against followers --out "$work/x" "$work/f3" "$work/f3/summary.json"
    expect_error "--against must be difficulty or followers" "$bin/plot_runs" --against delay --out "$work/x" "$work/b"
    printf 'runs: [' >"$work/bad.json"
    expect_error "not a readable summary.json" "$bin/plot_runs" --out "$work/x" "$work/bad.json"
    expect_error "no run with difficulty bins on hard" "$bin/plot_runs" --maps hard --out "$work/x" "$work/a"
    [ ! -e "$work/x.png" ] || fail "figure written after an error" ;;
  stability_script)
    # the stability criterion of a run's validation: first check at 95% hard, lowest after it
    python3 scripts/stability.py data/results/stability/probe-paper-seed-2 data/results/stability/probe-tau0.001-seed-2 >"$work/t" || fail "stability.py"
    grep -q '^| probe-paper-seed-2 | 20 | 250 | 0% | 100% / 100% |$' "$work/t" || { cat "$work/t"; fail "paper probe row"; }
    grep -q '^| probe-tau0.001-seed-2 | 20 | 500 | 0% | 26% / 12% |$' "$work/t" || { cat "$work/t"; fail "tau probe row"; }
    python3 scripts/stability.py --labels s2 data/results/stability/screening/lr1e4-now-s2 >"$work/t" || fail "stability.py with a final network"
    grep -q '^| s2 | 12 | 2,000 | 90% | 100% / 100% | hard 100.0% / generalization 98.0% |$' "$work/t" || { cat "$work/t"; fail "final network column"; }
    python3 scripts/stability.py --reach 1.01 data/models/leader.validation.csv 2>"$work/err" && fail "--reach above 1"
    python3 scripts/stability.py README.md 2>"$work/err" && fail "not a run"
    grep -q "not a training folder" "$work/err" || fail "no reason given" ;;
  docs_links)
    # every relative link and #anchor of the README and docs/ resolves; a broken one is reported
    python3 scripts/check_docs.py README.md docs/*.md docs/notebook/*.md >"$work/t" 2>"$work/err" || { cat "$work/t"; fail "broken links in the docs"; }
    grep -q "^$(ls docs/*.md docs/notebook/*.md | wc -l | awk '{print $1 + 1}') files, 0 broken links$" "$work/err" || { cat "$work/err"; fail "files not counted"; }
    mkdir -p "$work/d/sub"
    printf '# Top\n\n## A `code` heading (x)\n\n[ok](#a-code-heading-x) [ok](sub/b.md#b) [gone](missing.md)\n[bad](#nowhere) ![img](sub/b.md) `[code](nothing.md)`\n\n```\n[fenced](nothing.md)\n```\n' >"$work/d/a.md"
    printf '# B\n[up](../a.md#top) [bad](../a.md#b)\n' >"$work/d/sub/b.md"
    python3 scripts/check_docs.py "$work/d/a.md" "$work/d/sub/b.md" >"$work/t" 2>"$work/err" && fail "broken links passed"
    [ "$(wc -l <"$work/t")" -eq 3 ] || { cat "$work/t"; fail "expected three broken links"; }
    grep -q "a.md:5: link to a missing file: missing.md$" "$work/t" || { cat "$work/t"; fail "missing file"; }
    grep -q "a.md:6: no heading for anchor: #nowhere$" "$work/t" || { cat "$work/t"; fail "missing anchor"; }
    grep -q "b.md:2: no heading for anchor: ../a.md#b$" "$work/t" || { cat "$work/t"; fail "missing anchor in another file"; }
    python3 scripts/check_docs.py "$work/none.md" 2>"$work/err" && fail "a missing file passed"
    grep -q "^error: no such file" "$work/err" || fail "no error line" ;;
  tree_size)
    # the tracked files stay under 60 MB (a clone stays light); skipped outside a git checkout
    git rev-parse --is-inside-work-tree >/dev/null 2>&1 || { echo "not a git checkout"; exit 77; }
    total=$(git ls-files -z | xargs -0 -r stat -c %s -- 2>/dev/null | awk '{s += $1} END {print s + 0}')
    [ "$total" -le 60000000 ] || fail "tracked files are $total bytes, over 60 MB" ;;
  selection_script)
    # scripts/selection.py: a row per validated network (--keep-validated), the trainer's pick is
    # model_best.pt and scores what compare gives that file on the same episodes, the oracle is
    # the best test row, and a run without validated networks is refused with its reason
    args=(--maps easy --episodes 60 --envs 4 --hidden 32 --head 16 --buffer 4000 --batch 32
          --learning-starts 64 --validate-every 20 --validation-episodes 4 --update-threads 1)
    "$bin/train_leader" "${args[@]}" --keep-validated --out "$work/run" >/dev/null 2>&1 || fail "train_leader"
    [ "$(ls "$work/run/validated" | wc -l)" -eq 3 ] || fail "three validated networks"
    python3 scripts/selection.py "$work/run" --bin "$bin" --out "$work/sel" --maps easy,hard --episodes 8 \
      --select-episodes 6 >"$work/t" || fail "selection.py"
    [ "$(($(wc -l <"$work/sel/run.csv") - 1))" -eq 3 ] || { cat "$work/sel/run.csv"; fail "one row per validated network"; }
    best=$(awk -F, 'NR > 1 && $5 == "1" { e = $1 } END { print e }' "$work/run/validation.csv")
    grep -q "^run,trainer,$best," "$work/sel/selection.csv" || { cat "$work/sel/selection.csv"; fail "the trainer's pick is not episode $best"; }
    "$bin/compare" --controllers dqn:model="$work/run/model_best.pt" --maps easy,hard --episodes 8 --out "$work/c" --quiet >/dev/null || fail "compare"
    want=$(python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['runs']; print(sum(x['success_rate'] for x in r) / len(r))" "$work/c/summary.json")
    python3 - "$work/sel/selection.csv" "$work/sel/run.csv" "$want" <<'PY' || fail "selection.py rows"
import csv, sys
rules = {r["rule"]: r for r in csv.DictReader(open(sys.argv[1]))}
rows = list(csv.DictReader(open(sys.argv[2])))
assert set(rules) == {"trainer", "select", "last", "oracle"}, rules
assert abs(float(rules["trainer"]["test_mean"]) - float(sys.argv[3])) < 1e-9, (rules["trainer"], sys.argv[3])
assert float(rules["oracle"]["test_mean"]) == max(float(r["test"]) for r in rows)
assert int(rules["last"]["episode"]) == max(int(r["episode"]) for r in rows)
PY
    # with the default maps, the test set also as a validation.csv that plot_training draws
    python3 scripts/selection.py "$work/run" --bin "$bin" --out "$work/sel3" --episodes 4 --select-episodes 2 >/dev/null || fail "selection.py, default maps"
    [ "$(wc -l <"$work/sel3/run.test.validation.csv")" -eq 4 ] || fail "the test set's validation.csv: a row per network"
    "$bin/plot_training" --out "$work/fig" "$work/sel3/run.test.validation.csv" 2>/dev/null || fail "plot_training of the test set"
    "$bin/train_leader" "${args[@]}" --out "$work/plain" >/dev/null 2>&1 || fail "plain run"
    python3 scripts/selection.py "$work/plain" --bin "$bin" --out "$work/sel2" 2>"$work/err" && fail "a run without validated/"
    grep -q "train it with --keep-validated" "$work/err" || { cat "$work/err"; fail "no reason given"; }
    python3 scripts/selection.py "$work/run" --bin "$bin" --test-seed 3 --select-seed 3 2>"$work/err" && fail "one seed for both sets"
    grep -q "must differ" "$work/err" || fail "no reason given for the seeds" ;;
  plot_training)
    # validation curves and diagnostics of several runs in one figure; bad input gets one line
    "$bin/plot_training" --out "$work/fig" data/results/stability/probe-paper-seed-2 data/models/leader.validation.csv 2>"$work/err" || { cat "$work/err"; fail "plot_training"; }
    grep -q "2 runs, 6 panels" "$work/err" || { cat "$work/err"; fail "both runs, every panel"; }
    [ -s "$work/fig.png" ] && [ -s "$work/fig.svg" ] || fail "figure files"
    mkdir -p "$work/val-only" && cp data/models/leader.validation.csv "$work/val-only/validation.csv"
    "$bin/plot_training" --out "$work/fig2" "$work/val-only" 2>"$work/err" || fail "plot_training without diagnostics"
    grep -q "1 runs, 2 panels" "$work/err" || { cat "$work/err"; fail "validation panels only"; }
    # a run whose logs are kept compressed (.csv.gz) plots as the plain one
    mkdir -p "$work/gz" && cp data/results/stability/probe-paper-seed-2/settings.yaml "$work/gz/"
    for f in validation diagnostics; do gzip -c data/results/stability/probe-paper-seed-2/$f.csv >"$work/gz/$f.csv.gz"; done
    "$bin/plot_training" --out "$work/fig3" "$work/gz" 2>"$work/err" || { cat "$work/err"; fail "plot_training on .csv.gz logs"; }
    grep -q "1 runs, 6 panels" "$work/err" || { cat "$work/err"; fail "compressed logs: every panel"; }
    printf 'not gzip' | gzip -c | head -c 12 >"$work/gz/validation.csv.gz"
    expect_error "corrupt compressed file" "$bin/plot_training" --out "$work/x" "$work/gz"
    expect_error "no such file" "$bin/plot_training" --out "$work/x" "$work/none.validation.csv"
    expect_error "not a training folder" "$bin/plot_training" --out "$work/x" README.md
    mkdir -p "$work/bad" && printf 'episode,hard_success\n250,abc\n' >"$work/bad/validation.csv"
    expect_error "'abc' is not a number" "$bin/plot_training" --out "$work/x" "$work/bad"
    printf 'episode,hard_success\n250\n' >"$work/bad/validation.csv"
    expect_error "fewer cells than columns" "$bin/plot_training" --out "$work/x" "$work/bad"
    printf 'episode,hard_success\n250,1\n' >"$work/bad/validation.csv"
    expect_error "no column generalization_success" "$bin/plot_training" --out "$work/x" "$work/val-only" "$work/bad" --label a --label b
    expect_error "1 labels for 2 runs" "$bin/plot_training" --out "$work/x" "$work/val-only" "$work/val-only" --label a
    [ ! -e "$work/x.png" ] || fail "figure written after an error" ;;
  bench_machine_probes)
    # the machine probes and the update's FLOPs counter run and report (no speed is asserted): a
    # rate for each probe the CPU has, the reason for each it has not, and the update's products
    "$bin/bench_learning" --benchmark_filter='BM_FmaPeak|BM_CoreRoundTrip|BM_DqnUpdate/threads:1' \
      --benchmark_min_time=0.01 --benchmark_format=json >"$work/b.json" 2>"$work/err" || { cat "$work/err"; fail "bench_learning"; }
    python3 - "$work/b.json" <<'PY' || fail "the probes' report"
import json, re, sys
runs = {re.sub(r"/min_time:[^/]*", "", b["name"]): b for b in json.load(open(sys.argv[1]))["benchmarks"]}
def rate(name):
    b = runs.get(name)
    if b is None:  # not an x86-64 build: the probes are not compiled
        return None
    if b.get("error_occurred"):
        assert b["error_message"].startswith("this CPU has no"), b["error_message"]
        return None
    assert b["FLOPs"] > 0, b
    return b["FLOPs"]
avx2, avx512 = rate("BM_FmaPeak/floats:8"), rate("BM_FmaPeak/floats:16")
assert avx2 is not None or avx512 is None, "AVX-512 without AVX2"
trip = runs["BM_CoreRoundTrip/real_time"]
assert trip.get("error_occurred") or trip["real_time"] > 0, trip
update = runs["BM_DqnUpdate/threads:1/real_time"]
flops = update["FLOPs"] * update["real_time"] / 1e3  # per update: the counter is a rate, time in ms
assert abs(flops - 286687232) < 1e-3 * 286687232, flops
PY
    ;;
  help)
    for c in compare train_leader make_maps plot_runs plot_training; do "$bin/$c" --help | grep -q "usage:" || fail "$c --help"; done ;;
  *) fail "unknown case $case_name" ;;
esac
echo "ok: $case_name"

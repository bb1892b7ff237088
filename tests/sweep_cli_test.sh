#!/usr/bin/env bash
# `autotelic sweep` from the command line: planning (counts, ids, order, every bad input refused with exit 2,
# naming the key, and no folder), idempotence, SIGKILL mid-sweep then a rerun ending byte-identical to an
# unbroken sweep, two concurrent `sweep run` running each task once, status and aggregate.
# Usage: tests/sweep_cli_test.sh AUTOTELIC_BIN BASE_CONFIG [SWEEPS_DIR: every sweep file there must plan]
set -u
bin=$1 base=$2 sweeps=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "sweep-cli: FAIL: $*" >&2; failures=$((failures + 1)); }

# sweep NAME TRIALS SEEDS [EXTRA TOML LINES]: a sweep file over two signals and two wall radii.
sweep() {
  cat > "$work/$1.toml" <<SWEEP
base = "$base"
seeds = "$3"
trials = $2
[grid]
"learning.signal" = ["error-centroid", "visual-centroid"]
"world.wall_radius_m" = [2.0, 2.5]
[set]
"run.checkpoint_every" = 1
${4:-}
SWEEP
}

# refused NAME WORD TOML...: planning the sweep file (lines given) exits 2, names WORD, and leaves no folder.
refused() {
  local name=$1 word=$2
  shift 2
  printf '%s\n' "$@" > "$work/$name.toml"
  out=$("$bin" sweep plan "$work/$name.toml" --out "$work/out-$name" 2>&1)
  rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, not 2 ($out)"
  grep -q -- "$word" <<<"$out" || fail "$name: the message does not name $word: $out"
  [ -e "$work/out-$name" ] && fail "$name: left a folder behind"
  ls "$work" | grep -q "out-$name" && fail "$name: left a temporary folder behind"
}

sweep plan 3 1-3
out=$("$bin" sweep plan "$work/plan.toml" --out "$work/plan")
[ $? -eq 0 ] || fail "plan: exit code"
grep -q "4 points x 3 seeds = 12 tasks" <<<"$out" || fail "plan: counts: $out"
[ "$(tail -n +2 "$work/plan/tasks.tsv" | wc -l)" -eq 12 ] || fail "plan: tasks.tsv rows"
[ "$(sed -n 2p "$work/plan/tasks.tsv")" = $'0\tp000\t1\tlearning.signal="error-centroid" world.wall_radius_m=2.0' ] ||
  fail "plan: first task: $(sed -n 2p "$work/plan/tasks.tsv")"
[ "$(sed -n 6p "$work/plan/tasks.tsv")" = $'4\tp001\t2\tlearning.signal="error-centroid" world.wall_radius_m=2.5' ] ||
  fail "plan: the last key varies fastest after the seeds: $(sed -n 6p "$work/plan/tasks.tsv")"
[ "$(tail -1 "$work/plan/tasks.tsv" | cut -f1-3)" = $'11\tp003\t3' ] || fail "plan: last task"
# The resolved sweep.toml is itself a sweep file: planned again it gives the same tasks.
"$bin" sweep plan "$work/plan/sweep.toml" --out "$work/replan" >/dev/null || fail "replan of the resolved sweep.toml"
cmp -s "$work/plan/tasks.tsv" "$work/replan/tasks.tsv" || fail "replan: different tasks"
cmp -s "$work/plan/sweep.toml" "$work/replan/sweep.toml" || fail "replan: different sweep.toml"
"$bin" sweep plan "$work/plan.toml" --out "$work/slash/" >/dev/null && cmp -s "$work/plan/tasks.tsv" "$work/slash/tasks.tsv" ||
  fail "plan into DIR/ (a trailing slash)"
# Planning the same sweep into its folder again is fine; another sweep there is refused.
"$bin" sweep plan "$work/plan.toml" --out "$work/plan" >/dev/null || fail "plan twice: exit code"
sweep other 4 1-3
before=$(cat "$work/plan/sweep.toml")
out=$("$bin" sweep plan "$work/other.toml" --out "$work/plan" 2>&1)
[ $? -eq 2 ] && grep -q "another sweep" <<<"$out" || fail "another sweep into a planned folder: $out"
[ "$(cat "$work/plan/sweep.toml")" = "$before" ] || fail "another sweep changed the planned folder"
# A folder planned by another version (a sweep resumed after an upgrade) goes on: status, run, slurm and
# aggregate warn naming both versions, run notes it in DIR/resumed.log; plan into it is refused.
cp -r "$work/plan" "$work/oldver"
sed -i 's/^version = .*/version = "0.0.1+000000000000"/' "$work/oldver/sweep.toml"
for cmd in status run slurm aggregate; do
  out=$("$bin" sweep $cmd "$work/oldver" 2>&1)
  [ $? -eq 0 ] || fail "$cmd of another version's folder: exit code: $out"
  grep -q "warning: .*planned by autotelic 0.0.1+000000000000, run by autotelic " <<<"$out" ||
    fail "$cmd of another version's folder: no warning naming both versions: $out"
done
[ "$(ls "$work"/oldver/points/*/seed-*/summary.json | wc -l)" -eq "$(($(wc -l <"$work/oldver/tasks.tsv") - 1))" ] ||
  fail "run of another version's folder did not finish its tasks"
grep -q "^sweep run by autotelic .*; planned by autotelic 0.0.1+000000000000$" "$work/oldver/resumed.log" ||
  fail "run of another version's folder: resumed.log: $(cat "$work/oldver/resumed.log" 2>&1)"
out=$("$bin" sweep status "$work/plan" 2>&1)
grep -q "warning" <<<"$out" && fail "status of this version's folder warns: $out"
[ -e "$work/plan/resumed.log" ] && fail "this version's folder has a resumed.log"
out=$("$bin" sweep plan "$work/plan.toml" --out "$work/oldver" 2>&1)
[ $? -eq 2 ] && grep -q "version" <<<"$out" || fail "plan into another version's folder: $out"
mkdir -p "$work/notasweep" && touch "$work/notasweep/x"
out=$("$bin" sweep plan "$work/plan.toml" --out "$work/notasweep" 2>&1)
[ $? -eq 2 ] || fail "plan into a folder holding something else: $out"
out=$("$bin" sweep run "$work/notasweep" 2>&1)
[ $? -eq 2 ] && grep -q "not a sweep folder" <<<"$out" || fail "run of a folder that is no sweep: $out"

b="base = \"$base\""
refused unknown_key learning.no_such_key "$b" 'seeds = "1-2"' '[grid]' '"learning.no_such_key" = [1, 2]'
refused empty_list world.wall_radius_m "$b" 'seeds = "1-2"' '[grid]' '"world.wall_radius_m" = []'
refused out_of_range world.wall_radius_m "$b" 'seeds = "1-2"' '[grid]' '"world.wall_radius_m" = [2.0, -1.0]'
refused bad_set_value run.checkpoint_every "$b" 'seeds = "1-2"' '[set]' '"run.checkpoint_every" = -3'
refused bad_seeds seeds "$b" 'seeds = "5-2"' '[grid]' '"world.wall_radius_m" = [2.0]'
refused junk_seeds seeds "$b" 'seeds = "one"' '[grid]' '"world.wall_radius_m" = [2.0]'
refused no_seeds seeds "$b" '[grid]' '"world.wall_radius_m" = [2.0]'
refused seed_in_grid run.seed "$b" 'seeds = "1-2"' '[grid]' '"run.seed" = [1, 2]'
refused not_a_list world.wall_radius_m "$b" 'seeds = "1-2"' '[grid]' '"world.wall_radius_m" = 2.0'
refused twice world.wall_radius_m "$b" 'seeds = "1-2"' '[grid]' '"world.wall_radius_m" = [2.0, 2.0]'
refused grid_and_set world.wall_radius_m "$b" 'seeds = "1-2"' '[grid]' '"world.wall_radius_m" = [2.0]' '[set]' '"world.wall_radius_m" = 2.5'
refused bad_trials trials "$b" 'seeds = "1-2"' 'trials = 0'
refused unknown_top seedz "$b" 'seedz = "1-2"' 'seeds = "1-2"'
refused no_base base 'seeds = "1-2"'
refused missing_base nowhere.toml 'base = "nowhere.toml"' 'seeds = "1-2"'
refused bad_signal learning.signal "$b" 'seeds = "1-2"' '[grid]' '"learning.signal" = ["error-centroid", "no-such-signal"]'
refused malformed malformed.toml 'base = ' 
# --seeds, --trials and --set on `sweep plan` override the sweep file for every point; sweep.toml keeps the
# effective values, so that it plans again (and runs) the same; bad values exit 2 naming the flag, no folder.
out=$("$bin" sweep plan "$work/plan.toml" --out "$work/over" --seeds 4-5 --trials 2 --set run.checkpoint_every=2 --set learning.eta_predict=0.25)
[ $? -eq 0 ] || fail "plan with overrides: exit code"
grep -q "4 points x 2 seeds = 8 tasks of 2 trials" <<<"$out" || fail "plan with overrides: counts: $out"
grep -q '^seeds = "4-5"$' "$work/over/sweep.toml" && grep -q '^trials = 2$' "$work/over/sweep.toml" ||
  fail "plan with overrides: sweep.toml does not keep the seeds and trials: $(cat "$work/over/sweep.toml")"
grep -q '^"run.checkpoint_every" = 2$' "$work/over/sweep.toml" && grep -q '^"learning.eta_predict" = 0.25$' "$work/over/sweep.toml" ||
  fail "plan with overrides: sweep.toml does not keep the sets: $(cat "$work/over/sweep.toml")"
[ "$(grep -c 'run.checkpoint_every' "$work/over/sweep.toml")" -eq 1 ] || fail "plan with overrides: the file's [set] value was not replaced"
[ "$(sed -n 2p "$work/over/tasks.tsv" | cut -f1-3)" = $'0\tp000\t4' ] || fail "plan with overrides: first task: $(sed -n 2p "$work/over/tasks.tsv")"
"$bin" sweep plan "$work/over/sweep.toml" --out "$work/over-replan" >/dev/null && cmp -s "$work/over/tasks.tsv" "$work/over-replan/tasks.tsv" &&
  cmp -s "$work/over/sweep.toml" "$work/over-replan/sweep.toml" || fail "replan of an overridden sweep.toml"
"$bin" sweep plan "$work/plan.toml" --out "$work/over" --seeds 4-5 --trials 2 --set run.checkpoint_every=2 --set learning.eta_predict=0.25 >/dev/null ||
  fail "plan with the same overrides twice"
out=$("$bin" sweep plan "$work/plan.toml" --out "$work/over" --seeds 4-6 2>&1)
[ $? -eq 2 ] && grep -q "another sweep" <<<"$out" || fail "other overrides into a planned folder: $out"
out=$("$bin" sweep run "$work/over" --task 0 2>/dev/null)
[ "$out" = "task 0 p000 seed 4: done" ] || fail "run of an overridden sweep: $out"
[ "$(tail -n +2 "$work/over/points/p000/seed-4/trials.csv" | wc -l)" -eq 2 ] || fail "run of an overridden sweep: not 2 trials"
grep -q '^eta_predict = 0.25' "$work/over/points/p000/seed-4/config.toml" || fail "run of an overridden sweep: --set not applied"
# refused_flags NAME WORD FLAGS...: planning plan.toml with FLAGS exits 2, names WORD, and leaves no folder.
refused_flags() {
  local name=$1 word=$2
  shift 2
  out=$("$bin" sweep plan "$work/plan.toml" --out "$work/out-$name" "$@" 2>&1)
  rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, not 2 ($out)"
  grep -q -- "$word" <<<"$out" || fail "$name: the message does not name $word: $out"
  [ -e "$work/out-$name" ] && fail "$name: left a folder behind"
  ls "$work" | grep -q "out-$name" && fail "$name: left a temporary folder behind"
}
refused_flags flag_bad_seeds "--seeds 5-2: expected A-B" --seeds 5-2
refused_flags flag_junk_seeds "--seeds one" --seeds one
refused_flags flag_zero_trials "--trials" --trials 0
refused_flags flag_set_seed "use --seeds" --set run.seed=3
refused_flags flag_set_trials "use --trials" --set run.trials=3
refused_flags flag_set_grid_key "learning.signal is a key of the sweep's \[grid\]" --set learning.signal=error-centroid
refused_flags flag_set_no_value "--set nonsense: expected key=value" --set nonsense
refused_flags flag_set_unknown "did you mean 'learning.eta_predict'" --set learning.eta_predic=0.1
refused_flags flag_set_out_of_range "learning.eta_predict: 1e+300 is out of range" --set learning.eta_predict=1e300
refused_flags flag_unknown "sweep plan: unknown flag --seed (did you mean --seeds?)" --seed 3
out=$("$bin" sweep run "$work/plan" --task 12 2>&1)
[ $? -eq 2 ] && grep -q -- "--task 12" <<<"$out" || fail "--task past the end: $out"
out=$(env -u SLURM_ARRAY_TASK_ID "$bin" sweep run "$work/plan" --array-task 2>&1)
[ $? -eq 2 ] && grep -q SLURM_ARRAY_TASK_ID <<<"$out" || fail "--array-task without SLURM_ARRAY_TASK_ID: $out"

# The reference: an unbroken sweep. Then: idempotence, status and one task, one array element.
sweep long 200 1-2
"$bin" sweep plan "$work/long.toml" --out "$work/ref" >/dev/null
"$bin" sweep run "$work/ref" --jobs 2 >/dev/null 2>&1 || fail "unbroken sweep run"
out=$("$bin" sweep run "$work/ref" --jobs 2 2>&1)
grep -q "ran 0 task(s); 8 already done" <<<"$out" || fail "a second sweep run ran something: $out"
[ -z "$(find "$work/ref/points" -newer "$work/ref/tasks.tsv" -name '*.tmp')" ] || fail "temporary files left"
out=$("$bin" sweep status "$work/ref")
grep -q "^done 8$" <<<"$out" && grep -q "^pending 0$" <<<"$out" || fail "status of a finished sweep: $out"
"$bin" sweep plan "$work/long.toml" --out "$work/one" >/dev/null
out=$("$bin" sweep run "$work/one" --task 5 2>/dev/null)
[ "$out" = "task 5 p002 seed 2: done" ] || fail "--task 5: $out"
out=$(SLURM_ARRAY_TASK_ID=1 "$bin" sweep run "$work/one" --array-task --tasks-per-element 3 2>/dev/null | cut -d' ' -f2 | sort -n | tr '\n' ' ')
[ "$out" = "3 4 " ] || fail "array element 1 of 3 tasks each ran tasks $out (5 was done)"
out=$("$bin" sweep status "$work/one")
grep -q "^done 3$" <<<"$out" && grep -q "^pending 5$" <<<"$out" || fail "status of a partial sweep: $out"

# SIGKILL in the middle (several times), then sweep run again: the same bytes as the unbroken sweep.
"$bin" sweep plan "$work/long.toml" --out "$work/killed" >/dev/null
RANDOM=4242
kills=0
# Kills at random instants, short ones first, until the sweep is done (at most 20 tries): a fast machine
# finishes a task between two long sleeps, so the count of kills that landed is what is checked.
for k in $(seq 1 20); do
  "$bin" sweep status "$work/killed" 2>/dev/null | grep -q "^pending 0$" && break
  "$bin" sweep run "$work/killed" --jobs 2 >/dev/null 2>&1 &
  pid=$!
  if [ "$k" -le 6 ]; then sleep "0.$(( RANDOM % 20 + 2 ))"; else sleep "0.$(( RANDOM % 40 + 10 ))"; fi
  kill -9 "$pid" 2>/dev/null && kills=$((kills + 1))
  wait "$pid" 2>/dev/null
done
"$bin" sweep run "$work/killed" --jobs 2 >/dev/null 2>&1 || fail "sweep run after the kills"
[ "$kills" -ge 3 ] || fail "only $kills kills landed mid-sweep"
diff -r "$work/ref/points" "$work/killed/points" >"$work/killed.diff" 2>&1 ||
  fail "killed and rerun sweep differs from the unbroken one: $(head -c 600 "$work/killed.diff")"
[ "$(ls "$work/killed/claims" | grep -cE '^[0-9]+\.[1-9][0-9]*$')" -ge 1 ] || fail "no claim of a killed process was taken over"

# Two concurrent sweep runs: every task run exactly once, by one of them.
"$bin" sweep plan "$work/long.toml" --out "$work/both" >/dev/null
"$bin" sweep run "$work/both" --jobs 1 >"$work/a.out" 2>/dev/null &
a=$!
"$bin" sweep run "$work/both" --jobs 1 >"$work/b.out" 2>/dev/null &
wait $a $!
ran=$(cat "$work/a.out" "$work/b.out" | grep -c ": done$")
uniq=$(cat "$work/a.out" "$work/b.out" | cut -d' ' -f2 | sort -u | wc -l)
[ "$ran" -eq 8 ] && [ "$uniq" -eq 8 ] || fail "two concurrent runs ran $ran task runs of $uniq tasks (want 8 of 8)"
[ -s "$work/a.out" ] && [ -s "$work/b.out" ] || fail "one of the concurrent runs ran nothing (no concurrency tested)"
[ "$(ls "$work/both/claims" | grep -cE '^[0-9]+\.0$')" -eq 8 ] && [ "$(ls "$work/both/claims" | wc -l)" -eq 8 ] || fail "claims taken more than once: $(ls "$work/both/claims")"
diff -r "$work/ref/points" "$work/both/points" >/dev/null || fail "concurrent sweep differs from the unbroken one"

# Aggregate: the tables and the report, and the same bytes twice (the bootstrap is seeded).
said=$("$bin" sweep aggregate "$work/ref" 2>&1) || fail "aggregate"
grep -q "the report: $work/ref/report.html" <<<"$said" || fail "aggregate did not say where the report is: $said"
grep -q "4 points rest on fewer than 5 seeds" <<<"$said" || fail "aggregate did not say its points rest on few seeds: $said"
grep -q ",rests on 2 seeds: rough$" "$work/ref/points.csv" || fail "points.csv has no ci_note for a point of 2 seeds"
[ "$(wc -l < "$work/ref/results.csv")" -eq 9 ] || fail "results.csv rows"
[ "$(wc -l < "$work/ref/points.csv")" -eq 17 ] || fail "points.csv rows (4 points x 4 figures)"
grep -q "<html" "$work/ref/report.html" || fail "report.html"
cp "$work/ref/points.csv" "$work/points.first"
"$bin" sweep aggregate "$work/ref" 2>/dev/null
cmp -s "$work/ref/points.csv" "$work/points.first" || fail "aggregate twice: different points.csv"
out=$("$bin" sweep aggregate "$work/plan" 2>&1)
[ $? -eq 2 ] && [ ! -e "$work/plan/results.csv" ] || fail "aggregate of a sweep with nothing finished: $out"

# Agent sweeps: `agent` names a program the sweep starts per task with --config, --seed, --run-dir and its
# agent.NAME keys. The stand-in agent runs autotelic itself into the run folder; an agent has no checkpoint,
# so a task killed and rerun starts anew and ends with the same bytes.
cat > "$work/agent.sh" <<AGENT
#!/usr/bin/env bash
set -eu
trials=2
while [ \$# -gt 0 ]; do
  case \$1 in
    --config) config=\$2; shift 2 ;;
    --seed) seed=\$2; shift 2 ;;
    --run-dir) dir=\$2; shift 2 ;;
    --trials) trials=\$2; shift 2 ;;
    --fail) echo "stand-in agent: told to fail" >&2; exit 3 ;;
    --no-fail) shift ;;
    --quiet-exit) exit 0 ;;
    *) echo "stand-in agent: unknown argument \$1" >&2; exit 2 ;;
  esac
done
exec "$bin" run "\$config" --seed "\$seed" --trials "\$trials" --out "\$dir" --set run.checkpoint_every=1
AGENT
chmod +x "$work/agent.sh"
agent_sweep() {  # agent_sweep NAME AGENT [EXTRA TOML LINES]
  local name=$1 agent=$2
  shift 2
  printf '%s\n' "agent = \"$agent\"" "base = \"$base\"" 'seeds = "1"' '[grid]' '"agent.trials" = [150, 200]' \
    '"world.wall_radius_m" = [2.0]' "$@" > "$work/$name.toml"
}
agent_sweep agents agent.sh
out=$("$bin" sweep plan "$work/agents.toml" --out "$work/agents")
grep -q "2 points x 1 seeds = 2 tasks of agent agent.sh" <<<"$out" || fail "agent plan: $out"
grep -q "^agent = \"$work/agent.sh\"$" "$work/agents/sweep.toml" || fail "agent plan: sweep.toml: $(cat "$work/agents/sweep.toml")"
"$bin" sweep plan "$work/agents/sweep.toml" --out "$work/agents-replan" >/dev/null &&
  cmp -s "$work/agents/sweep.toml" "$work/agents-replan/sweep.toml" || fail "agent replan of the resolved sweep.toml"
cp -r "$work/agents" "$work/agents-killed"
out=$("$bin" sweep run "$work/agents" --jobs 2 2>&1) || fail "agent sweep run: $out"
[ "$(ls "$work"/agents/points/*/seed-*/summary.json | wc -l)" -eq 2 ] || fail "agent sweep: not 2 finished runs"
[ "$(tail -n +2 "$work/agents/points/p001/seed-1/trials.csv" | wc -l)" -eq 200 ] || fail "agent sweep: agent.trials not passed"
grep -q "^wall_radius_m = 2.0 " "$work/agents/agent/task-0.toml" || fail "agent sweep: the task's config: $(head "$work/agents/agent/task-0.toml")"
grep -q "^seed = 1 " "$work/agents/agent/task-0.toml" || fail "agent sweep: the task's config has no run.seed"
grep -q "agent" "$work/agents/points/p000/seed-1/config.toml" && fail "agent sweep: an agent key reached the run's config"
RANDOM=777
kills=0
for k in $(seq 1 20); do
  "$bin" sweep status "$work/agents-killed" 2>/dev/null | grep -q "^pending 0$" && break
  "$bin" sweep run "$work/agents-killed" --jobs 2 >/dev/null 2>&1 &
  pid=$!
  sleep "0.$(( RANDOM % 50 + 30 ))"
  kill -9 "$pid" 2>/dev/null && kills=$((kills + 1))
  wait "$pid" 2>/dev/null
  sleep 0.2
  pgrep -f "$work/agents-killed/" >/dev/null && fail "an agent outlived its killed sweep: $(pgrep -af "$work/agents-killed/")"
done
"$bin" sweep run "$work/agents-killed" --jobs 2 >/dev/null 2>&1 || fail "agent sweep run after the kills"
[ "$kills" -ge 1 ] || fail "no kill landed mid agent sweep"
diff -r "$work/agents/points" "$work/agents-killed/points" >"$work/agents.diff" 2>&1 ||
  fail "killed and rerun agent sweep differs from the unbroken one: $(head -c 600 "$work/agents.diff")"
# ^C: the agents stop, their tasks are released, and the next run starts them anew.
"$bin" sweep plan "$work/agents.toml" --out "$work/agents-int" >/dev/null
"$bin" sweep run "$work/agents-int" --jobs 2 >/dev/null 2>"$work/int.err" &
pid=$!
# Once an agent runs (its config written): a ^C before the sweep's handlers are in would only kill it.
for _ in $(seq 100); do [ -e "$work/agents-int/agent/task-0.log" ] && break; sleep 0.05; done
sleep 0.1
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || fail "agent sweep stopped by SIGINT: exit $rc: $(cat "$work/int.err")"
grep -q "start anew" "$work/int.err" || fail "agent sweep stopped: the message: $(cat "$work/int.err")"
pgrep -f "$work/agents-int/" >/dev/null && fail "an agent outlived its stopped sweep"
"$bin" sweep run "$work/agents-int" --jobs 2 >/dev/null 2>&1 && diff -r "$work/agents/points" "$work/agents-int/points" >/dev/null ||
  fail "agent sweep stopped and rerun differs from the unbroken one"
# SIGTERM to the sweep and its agents at once (as Slurm's requeue and time limit send it): the tasks are
# released, not failed, and the next run starts them anew.
"$bin" sweep plan "$work/agents.toml" --out "$work/agents-term" >/dev/null
"$bin" sweep run "$work/agents-term" --jobs 2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -e "$work/agents-term/agent/task-1.log" ] && break; sleep 0.05; done
sleep 0.1
pkill -TERM -f "$work/agents-term"
wait "$pid"
out=$("$bin" sweep status "$work/agents-term")
grep -q "^failed 0$" <<<"$out" || fail "SIGTERM to the sweep and its agents failed a task: $out"
"$bin" sweep run "$work/agents-term" --jobs 2 >/dev/null 2>&1 && diff -r "$work/agents/points" "$work/agents-term/points" >/dev/null ||
  fail "agent sweep terminated and rerun differs from the unbroken one"
# A ".py" agent runs under $AUTOTELIC_PYTHON.
cp "$work/agent.sh" "$work/agent_py.py" && chmod -x "$work/agent_py.py"
agent_sweep pyagent agent_py.py
"$bin" sweep plan "$work/pyagent.toml" --out "$work/pyagent" >/dev/null || fail "plan of a .py agent"
AUTOTELIC_PYTHON=bash "$bin" sweep run "$work/pyagent" --task 0 >/dev/null 2>&1 &&
  cmp -s "$work/agents/points/p000/seed-1/trials.csv" "$work/pyagent/points/p000/seed-1/trials.csv" ||
  fail "a .py agent under AUTOTELIC_PYTHON: $(cat "$work/pyagent/agent/task-0.log" 2>&1)"
# An agent that fails: the task is marked failed with its stderr's tail; one that writes no summary.json too.
agent_sweep failing agent.sh '[set]' '"agent.fail" = true'
"$bin" sweep plan "$work/failing.toml" --out "$work/failing" >/dev/null
out=$("$bin" sweep run "$work/failing" --task 0 2>&1)
[ $? -eq 3 ] || fail "a failing agent: exit code: $out"
out=$("$bin" sweep status "$work/failing")
grep -q "^failed 1$" <<<"$out" && grep -q "failed: task 0 (p000 seed 1): exit 3: agent $work/agent.sh exited 3: stand-in agent: told to fail" <<<"$out" ||
  fail "a failing agent: status: $out"
agent_sweep silent agent.sh '[set]' '"agent.quiet-exit" = true'
"$bin" sweep plan "$work/silent.toml" --out "$work/silent" >/dev/null
out=$("$bin" sweep run "$work/silent" --task 0 2>&1)
[ $? -ne 0 ] && grep -q "left no .*summary.json" <<<"$out" || fail "an agent that writes nothing: $out"
agent_sweep nofail agent.sh '[set]' '"agent.fail" = false'
"$bin" sweep plan "$work/nofail.toml" --out "$work/nofail" >/dev/null && "$bin" sweep run "$work/nofail" --task 0 >/dev/null 2>&1 ||
  fail "agent.fail = false as --no-fail: $(cat "$work/nofail/agent/task-0.log" 2>&1)"
touch "$work/not_executable"
refused agent_missing "no_such_agent.py: no such file" "agent = \"no_such_agent.py\"" "$b" 'seeds = "1"'
refused agent_not_executable "not executable" "agent = \"not_executable\"" "$b" 'seeds = "1"'
refused agent_key_without_agent "names no .agent." "$b" 'seeds = "1"' '[set]' '"agent.trials" = 2'
refused agent_list_argument "agent.trials: \[1, 2\]" "agent = \"agent.sh\"" "$b" 'seeds = "1"' '[set]' '"agent.trials" = [1, 2]'
refused agent_not_a_string "agent: expected a string" 'agent = 3' "$b" 'seeds = "1"'

# The worked examples of docs/sweeps.md plan as they are.
if [ -n "$sweeps" ]; then
  n=0
  for f in "$sweeps"/*.toml; do
    "$bin" sweep plan "$f" --out "$work/example-$(basename "$f" .toml)" >/dev/null || fail "$f does not plan"
    n=$((n + 1))
  done
  [ "$n" -ge 4 ] || fail "only $n sweep files in $sweeps"
fi

[ "$failures" -eq 0 ] || { echo "sweep-cli: $failures failure(s)"; exit 1; }
echo "sweep-cli: all checks passed"

# Sourced by scripts/setup.sh and scripts/test.sh: `step NAME` ends the
# step before it, printing its wall time, and starts NAME; `step ""` ends
# the last. Each line starts with $STEP_PREFIX. These lines of a fresh
# machine's run are the set-up and test times in docs/performance.md.
step_name=
step_start=$SECONDS
step() {
  if [ -n "$step_name" ]; then
    printf '%s %s: %s s\n' "$STEP_PREFIX" "$step_name" "$((SECONDS - step_start))"
  fi
  step_name=$1
  step_start=$SECONDS
  if [ -n "$step_name" ]; then
    printf '%s %s\n' "$STEP_PREFIX" "$step_name"
  fi
  return 0
}

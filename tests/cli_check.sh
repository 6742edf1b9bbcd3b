# tests/cli_check.sh — sourced by the command-line tests (test_cli.sh, test_viewer_cli.sh): `bin` is
# the lockstep binary, `out` a fresh folder for the logs; `check` runs one command and counts it.
#   check NAME EXPECTED_EXIT GREP_PATTERN -- ARGS...
rm -rf "$out"; mkdir -p "$out"
fails=0; passes=0
check() {
  local name=$1 want=$2 pattern=$3; shift 4
  local log="$out/$name.log"
  "$bin" "$@" >"$log" 2>&1; local got=$?
  if [ "$got" -ne "$want" ]; then echo "FAIL $name: exit $got, wanted $want"; sed 's/^/  | /' "$log"; fails=$((fails+1)); return; fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" "$log"; then echo "FAIL $name: output lacks /$pattern/"; sed 's/^/  | /' "$log"; fails=$((fails+1)); return; fi
  echo "ok   $name"; passes=$((passes+1))
}

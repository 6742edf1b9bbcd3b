#!/usr/bin/env bash
# tests/malformed/run.sh LOCKSTEP WORKDIR [--update]
# Generates the malformed-input corpus (generate.py) into WORKDIR/corpus, runs the lockstep command
# that reads each input (render for models, lint for case files) and compares its exit code and
# its whole stderr, exactly, with tests/malformed/expected.tsv (paths written as {DIR}).
# --update rewrites expected.tsv from the current behaviour (review the diff before committing).
set -u
bin=$1; work=$2; mode=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
expected=$here/expected.tsv
rm -rf "$work"; mkdir -p "$work"
dir=$work/corpus
python3 "$here/generate.py" "$dir" >/dev/null || { echo "FAIL: generate.py"; exit 1; }
actual=$work/actual.tsv
: >"$actual"
while IFS=$'\t' read -r name cmd file; do
  if [ "$cmd" = lint ]; then
    timeout 60 "$bin" lint "$dir/$file" >/dev/null 2>"$work/err"; code=$?
  else
    timeout 60 "$bin" render "$dir/$file" --backend gl --size 8x8 --out "$work/out-$name" >/dev/null 2>"$work/err"; code=$?
  fi
  msg=$(sed "s|$dir|{DIR}|g" "$work/err" | awk 'BEGIN{ORS="\\n"} {print}')
  printf '%s\t%s\t%s\n' "$name" "$code" "$msg" >>"$actual"
done <"$dir/manifest.tsv"
if [ "$mode" = --update ]; then cp "$actual" "$expected"; echo "wrote $expected ($(wc -l <"$expected") inputs)"; exit 0; fi
fails=0; n=0
while IFS=$'\t' read -r name code msg; do
  n=$((n+1))
  want=$(grep -P "^\Q$name\E\t" "$expected" || true)
  if [ -z "$want" ]; then echo "FAIL $name: not in expected.tsv"; fails=$((fails+1)); continue; fi
  if [ "$want" != "$(printf '%s\t%s\t%s' "$name" "$code" "$msg")" ]; then
    echo "FAIL $name"; echo "  want: $(echo "$want" | cut -f2-)"; echo "  got:  $code	$msg"; fails=$((fails+1))
  else
    case $code in 0|2) ;; *) echo "FAIL $name: exit $code (a crash or abort)"; fails=$((fails+1)) ;; esac
  fi
done <"$actual"
missing=$(cut -f1 "$expected" | grep -vxFf <(cut -f1 "$actual") || true)
[ -n "$missing" ] && { echo "FAIL: in expected.tsv but not generated: $missing"; fails=$((fails+1)); }
echo "$n malformed inputs, $((n-fails)) as expected, $fails failed"
[ "$fails" -eq 0 ]

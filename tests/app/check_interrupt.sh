#!/bin/sh
# Usage: check_interrupt.sh OUT SIGNAL DELAY EXPECT -- COMMAND...
# Starts COMMAND (whose outputs go under the empty folder OUT), sends SIGNAL after DELAY
# seconds, and fails unless it exits 130 within 20 s, prints EXPECT on stderr, and leaves
# nothing under OUT: no output file, complete or partial, and no temporary.
out=$1 sig=$2 delay=$3 expect=$4
shift 5
rm -rf "$out" && mkdir -p "$out" || exit 1
log=$out.log
"$@" >"$log.stdout" 2>"$log.stderr" &
pid=$!
sleep "$delay"
kill -"$sig" "$pid" || { echo "the command ended before the signal"; cat "$log.stdout" "$log.stderr"; exit 1; }
# A watchdog: the command must stop within 20 s of the signal.
( sleep 20; kill -KILL "$pid" ) >/dev/null 2>&1 &
watchdog=$!
wait "$pid"
rc=$?
kill "$watchdog" 2>/dev/null
cat "$log.stdout" "$log.stderr"
[ "$rc" -eq 130 ] || { echo "FAILED: exit status $rc, expected 130"; exit 1; }
grep -q -- "$expect" "$log.stderr" || { echo "FAILED: stderr lacks '$expect'"; exit 1; }
left=$(ls -A "$out")
[ -z "$left" ] || { echo "FAILED: files left behind: $left"; exit 1; }
echo "stopped with 130 and left nothing"

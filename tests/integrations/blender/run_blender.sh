#!/bin/sh
# Runs Blender (the arguments) and, when it fails, prints the crash report Blender wrote
# to $TMPDIR/blender.crash.txt: where it crashed, which its Python output lost with it.
report="${TMPDIR:-/tmp}/blender.crash.txt"
rm -f "$report"
"$@"
rc=$?
if [ "$rc" -ne 0 ] && [ -f "$report" ]; then
  echo "--- Blender crash report ($report) ---"
  cat "$report"
fi
exit "$rc"

#!/usr/bin/env bash
# Commits the boxship snapshots one by one and shows the history with face counts.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mvcs=$(realpath "${1:-build/mvcs}")
dir=${2:-$(mktemp -d /tmp/mvcs-demo.XXXXXX)}
export MVCS_AUTHOR_NAME=${MVCS_AUTHOR_NAME:-"Demo Artist"}
export MVCS_AUTHOR_EMAIL=${MVCS_AUTHOR_EMAIL:-"artist@example.com"}

mkdir -p "$dir" && cd "$dir"
"$mvcs" init
echo "Shipyard notes" > notes.txt
messages=("Block out the hull" "Extrude the wings" "Add the cockpit" "Refine the engines" "Final details")
i=0
for snapshot in "$here"/boxship/*.obj; do
  cp "$snapshot" ship.obj
  "$mvcs" add ship.obj notes.txt
  "$mvcs" commit -q -m "${messages[$i]}"
  i=$((i + 1))
done
"$mvcs" tag -m "First complete ship" v1.0
echo
echo "\$ mvcs log --stat -n 3"
"$mvcs" log --stat -n 3
echo
echo "\$ mvcs log --oneline"
"$mvcs" log --oneline
echo
echo "\$ mvcs diff HEAD~1 HEAD --image diff.png"
"$mvcs" diff HEAD~1 HEAD --image diff.png --size 1200x600 || [ $? -eq 1 ]
echo "(the picture of that diff is in $dir/diff.png)"
echo
# Two artists branch from v1.0: one stretches the right wing (x > 1.5), the other lowers
# the left pod (x < -2). The merge applies both, region by region.
"$mvcs" switch -q -c right-wing
awk '/^v /{ if ($2 > 1.5) { printf "v %.6f %s %s\n", 1.5 + ($2 - 1.5) * 1.6, $3, $4; next } } {print}' \
  "$here/boxship/0306.obj" > ship.obj
"$mvcs" commit -q -a -m "Stretch the right wing"
"$mvcs" switch -q main
awk '/^v /{ if ($2 < -2.0) { printf "v %s %.6f %s\n", $2, $3 - 0.6, $4; next } } {print}' \
  "$here/boxship/0306.obj" > ship.obj
"$mvcs" commit -q -a -m "Lower the left pod"
echo
echo "\$ mvcs merge right-wing --image merge.png"
"$mvcs" merge right-wing --image merge.png --size 1200x900
echo "(the three-way picture: ours orange, theirs sky blue, conflicts yellow, merged result last)"
echo
echo "\$ mvcs log --oneline --graph -n 4"
"$mvcs" log --oneline --graph -n 4
echo
echo "\$ mvcs fsck"
"$mvcs" fsck
echo
echo "Repository left in $dir"

#!/bin/sh
# cpustamp.sh LABEL -- called from in.bench via `shell`; appends
#   "LABEL <user+system CPU seconds of the calling liggghts process>"
# to cpu.txt, so that benchTools.py can give CPU time per phase next to the
# loop wall time (a CPU/wall ratio well below 1 means the core was shared).
pid=$PPID
while [ "${pid:-1}" -gt 1 ] && [ "$(cat /proc/$pid/comm 2>/dev/null)" != liggghts ]; do
    pid=$(awk '{print $4}' /proc/$pid/stat 2>/dev/null)
done
[ "${pid:-1}" -gt 1 ] || exit 0
awk -v l="$1" -v t="$(getconf CLK_TCK)" '{print l, ($14 + $15) / t}' /proc/$pid/stat >> cpu.txt

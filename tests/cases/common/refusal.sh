#------------------------------------------------------------------------------
# burdenFoam case tests: the checks of how a solver ends, sourced by the case
# tests (as tutorials source OpenFOAM's RunFunctions).
#
#   expectRefused <label> <case> <words...> -- <command...>
#       the command, run in <case> (log in <case>/log.<label>), must stop
#       with OpenFOAM's exit status 1 and a FOAM FATAL (IO) ERROR naming
#       every word; never exit 0, never a signal or a stack trace, never
#       still running after $REFUSAL_TIMEOUT s (a hang).
#   expectAccepted <label> <case> <words...> -- <command...>
#       the command must exit 0 and its log name every word.
#   refusalSummary <name>
#       prints "N passed, N failed" and returns non-zero on a failure.
#   replaceOnce <file> <old> <new>
#       replaces the first <old> in <file> by <new>; a test setup error
#       (exit 1) if <old> is not there.
#------------------------------------------------------------------------------

refusalPassed=0
refusalFailed=0
REFUSAL_TIMEOUT=${REFUSAL_TIMEOUT:-120}

_refusalRun() {  # <case> <log> <command...>: the command's exit status
    local case=$1 log=$2
    shift 2
    (cd "$case" && timeout -k 10 "$REFUSAL_TIMEOUT" "$@" > "$log" 2>&1)
}

_refusalFail() {  # <label> <why> <log>
    echo "  FAIL  $1: $2"
    [ -f "$3" ] && grep -E -m6 -A3 "FATAL|Error|error|printStack" "$3" | head -10 | sed 's/^/        /'
    refusalFailed=$((refusalFailed + 1))
}

_refusalWords() {  # <label> <log> <words...>: all named in the log?
    local label=$1 log=$2 word
    shift 2
    for word in "$@"
    do
        if ! grep -qF -- "$word" "$log"
        then
            _refusalFail "$label" "the message lacks '$word'" "$log"
            return 1
        fi
    done
}

# _refusalExpect <refused|accepted> <label> <case> <words...> -- <command...>
_refusalExpect() {
    local kind=$1 label=$2 case=$3
    shift 3
    local words=()
    while [ "$1" != "--" ]; do words+=("$1"); shift; done
    shift
    local log=$case/log.$label status=0
    _refusalRun "$case" "$log" "$@" || status=$?
    if [ "$kind" = accepted ]
    then
        if [ "$status" -ne 0 ]; then _refusalFail "$label" "exit $status" "$log"; return 0; fi
        _refusalWords "$label" "$log" "${words[@]}" || return 0
        echo "  ok    $label: accepted as it should be"
    else
        if [ "$status" -eq 0 ]; then _refusalFail "$label" "accepted (exit 0)" "$log"; return 0; fi
        if [ "$status" -ge 124 ]; then _refusalFail "$label" "exit $status (a hang, a signal or a crash)" "$log"; return 0; fi
        if grep -qE "printStack|Segmentation|terminate called" "$log"; then _refusalFail "$label" "a stack trace" "$log"; return 0; fi
        _refusalWords "$label" "$log" "FATAL" "${words[@]}" || return 0
        echo "  ok    $label: $(grep -h -m1 -A1 "FATAL" "$log" | tail -1 | cut -c1-120)"
    fi
    refusalPassed=$((refusalPassed + 1))
}

expectRefused() { _refusalExpect refused "$@"; }
expectAccepted() { _refusalExpect accepted "$@"; }

refusalSummary() {
    echo "$1: $refusalPassed passed, $refusalFailed failed"
    [ "$refusalFailed" -eq 0 ]
}

replaceOnce() {
    /usr/bin/python3 - "$@" <<'PYEOF'
import sys
path, old, new = sys.argv[1:]
text = open(path).read()
if old not in text:
    sys.exit(f"test setup: '{old}' not in {path}")
open(path, "w").write(text.replace(old, new, 1))
PYEOF
}

#------------------------------------------------------------------------------
# burdenFoam case tests: the preamble every case test sources, as tutorials
# source OpenFOAM's RunFunctions:
#
#   set -euo pipefail
#   name=<the test's name>
#   here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
#   . "$here/../common/caseTest.sh"
#
# It sets up the OpenFOAM and burdenFoam environment (etc/bashrc; the
# project is the clone the test lies in unless BURDENFOAM_DIR says
# otherwise), PY (the system Python, which has numpy and matplotlib) and
# work: a fresh folder for the test's cases, removed when the test passes
# and kept, its path printed, when it fails (CASE_TEST_KEEP=1 keeps it
# always).
#------------------------------------------------------------------------------

. "${BURDENFOAM_DIR:-$(cd "$here/../../.." && pwd)}/etc/bashrc"
PY=/usr/bin/python3

work=$(mktemp -d "${TMPDIR:-/tmp}/$name.XXXXXX")
_caseTestEnd() {
    local status=$?
    chmod -R u+w "$work" 2>/dev/null || true    # (read-only cases of a test)
    if [ "$status" -eq 0 ] && [ -z "${CASE_TEST_KEEP:-}" ]
    then
        rm -rf "$work"
    elif [ "$status" -eq 0 ]
    then
        echo "$name: cases kept in $work"
    else
        echo "$name: FAILED, cases kept in $work"
    fi
}
trap _caseTestEnd EXIT

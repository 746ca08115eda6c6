#!/usr/bin/env bash
# RationalMotion test driver, called by the Makefile (`make test`, `make test-core`, ...).
#
#   .ci/test.sh deps            install what is missing (apt, pip, the cadquery venv)
#   .ci/test.sh deps-fc         only FreeCAD, xvfb and the Debian python packages
#   .ci/test.sh PART...         run parts: core fc-core fc gui ocp (or: all)
#
# Every part prints "<part>: N passed, M failed"; a part fails when its runner fails or
# runs no test (pytest exit code 5, "Ran 0 tests", no test module).  The last line is the
# total "N passed, M failed".
set -u
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT" || exit 2
PY=${PYTHON:-python3}
FCPY=/usr/bin/python3                 # FreeCAD's interpreter on Debian 12
VENV=$ROOT/.venv-cq
LOGS=$ROOT/out/test-logs
XVFB=(xvfb-run -a -s "-screen 0 1280x1024x24")
PART_TIMEOUT=${RM_PART_TIMEOUT:-900}
export QTWEBENGINE_CHROMIUM_FLAGS=${QTWEBENGINE_CHROMIUM_FLAGS:---no-sandbox}
export PYTHONDONTWRITEBYTECODE=1
mkdir -p "$LOGS"

say() { printf '\n=== %s ===\n' "$*"; }

# ---------------------------------------------------------------------------- installs
apt_install() {
    [ $# -gt 0 ] || return 0
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    say "apt-get install $*"
    $sudo apt-get update -qq || return 1
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$@"
}

deps_fc() {
    local need=()
    command -v freecadcmd >/dev/null 2>&1 || need+=(freecad-python3)
    command -v xvfb-run >/dev/null 2>&1 || need+=(xvfb xauth)
    command -v xauth >/dev/null 2>&1 || need+=(xauth)
    $FCPY -c 'import numpy' 2>/dev/null || need+=(python3-numpy)
    $FCPY -c 'import sympy' 2>/dev/null || need+=(python3-sympy)
    $FCPY -c 'import pytest' 2>/dev/null || need+=(python3-pytest)
    $FCPY -c 'import hypothesis' 2>/dev/null || need+=(python3-hypothesis)
    apt_install $(printf '%s\n' "${need[@]}" | sort -u)
}

deps_py() {
    $PY -c 'import numpy, sympy, pytest, hypothesis' 2>/dev/null && return 0
    if [ "$($PY -c 'import sys; print(sys.prefix)')" = /usr ]; then
        # Debian's own python3 refuses pip (PEP 668): use its packages
        apt_install python3-numpy python3-sympy python3-pytest python3-hypothesis
    else
        say "pip install numpy sympy pytest hypothesis ($PY)"
        $PY -m pip install -q numpy sympy pytest hypothesis
    fi
}

deps_cq() {
    if [ -x "$VENV/bin/python" ] &&
       "$VENV/bin/python" -c 'import cadquery, OCP, numpy, sympy, pytest' 2>/dev/null; then
        return 0
    fi
    say "cadquery venv $VENV (about 1.8 GB, a minute or two)"
    if ! $PY -m venv "$VENV" 2>/dev/null; then
        [ "$($PY -c 'import sys; print(sys.prefix)')" = /usr ] && apt_install python3-venv
        rm -rf "$VENV"
        $PY -m venv "$VENV" || return 1
    fi
    "$VENV/bin/python" -m pip install -q --upgrade pip >/dev/null 2>&1
    "$VENV/bin/python" -m pip install -q cadquery numpy sympy pytest hypothesis
}

# ---------------------------------------------------------------------------- parts
TOTAL_PASS=0
TOTAL_FAIL=0
FAILED_PARTS=()
SUMMARY=()

record() {  # record PART PASSED FAILED OK(0/1) NOTE
    local part=$1 p=$2 f=$3 ok=$4 note=${5:-}
    TOTAL_PASS=$((TOTAL_PASS + p))
    TOTAL_FAIL=$((TOTAL_FAIL + f))
    if [ "$ok" -ne 0 ] || [ "$p" -eq 0 ]; then
        FAILED_PARTS+=("$part")
        [ "$p" -eq 0 ] && [ -z "$note" ] && note="ran no test"
        SUMMARY+=("FAIL  $part: $p passed, $f failed${note:+  ($note)}")
    else
        SUMMARY+=("ok    $part: $p passed, $f failed${note:+  ($note)}")
    fi
    echo "$part: $p passed, $f failed${note:+  ($note)}"
}

# pytest's closing line: "3 failed, 10 passed, 2 skipped in 1.2s"
pytest_counts() {
    local line
    line=$(grep -E '^=*\s*[0-9]+ (passed|failed|error|errors|skipped|deselected)' "$1" | tail -n 1)
    P=$(grep -oE '[0-9]+ passed' <<<"$line" | grep -oE '[0-9]+' || true)
    F1=$(grep -oE '[0-9]+ failed' <<<"$line" | grep -oE '[0-9]+' || true)
    F2=$(grep -oE '[0-9]+ errors?' <<<"$line" | grep -oE '[0-9]+' || true)
    P=${P:-0}
    F=$(( ${F1:-0} + ${F2:-0} ))
}

# unittest's closing lines: "Ran 5 tests in 1.0s" / "OK" / "FAILED (failures=1, errors=2)"
unittest_counts() {
    local ran fl er sk
    ran=$(grep -oE '^Ran [0-9]+ tests?' "$1" | tail -n 1 | grep -oE '[0-9]+' || true)
    fl=$(grep -E '^(FAILED|OK)' "$1" | tail -n 1 | grep -oE 'failures=[0-9]+' | grep -oE '[0-9]+' || true)
    er=$(grep -E '^(FAILED|OK)' "$1" | tail -n 1 | grep -oE 'errors=[0-9]+' | grep -oE '[0-9]+' || true)
    sk=$(grep -E '^(FAILED|OK)' "$1" | tail -n 1 | grep -oE 'skipped=[0-9]+' | grep -oE '[0-9]+' || true)
    F=$(( ${fl:-0} + ${er:-0} ))
    P=$(( ${ran:-0} - F - ${sk:-0} ))
    [ "$P" -ge 0 ] || P=0
}

run_logged() {  # run_logged LOG CMD...  -> RC
    local log=$1; shift
    timeout "$PART_TIMEOUT" "$@" </dev/null 2>&1 | tee "$log"
    RC=${PIPESTATUS[0]}
    [ "$RC" -eq 124 ] && echo "TIMEOUT after ${PART_TIMEOUT}s: $*" | tee -a "$log"
}

part_core() {
    say "core: $PY -m pytest tests"
    run_logged "$LOGS/core.log" "$PY" -m pytest -q -p no:cacheprovider tests
    pytest_counts "$LOGS/core.log"
    local note=""; [ "$RC" -eq 5 ] && note="pytest exit 5: no test collected"
    record core "$P" "$F" "$RC" "$note"
}

# one freecadcmd/freecad process per unittest module; sums the counts
run_fc_modules() {  # run_fc_modules PART DIR MODULE...   (uses FCRUN)
    local part=$1 dir=$2; shift 2
    local p=0 f=0 bad=0 notes=()
    if [ $# -eq 0 ]; then
        record "$part" 0 0 1 "no test module in ${dir#$ROOT/}"
        return
    fi
    for mod in "$@"; do
        say "$part: $mod"
        run_logged "$LOGS/$part-$mod.log" "${FCRUN[@]}" -P "$dir" -t "$mod" -M "$ROOT"
        unittest_counts "$LOGS/$part-$mod.log"
        if [ "$part" = fc-core ] && [ "$RC" -eq 0 ]; then
            # count the pytest tests that ran inside FreeCAD, not the one wrapping test
            local inner
            inner=$(grep -oE "core suite in FreeCAD's Python [^:]*: [0-9]+ passed" \
                    "$LOGS/$part-$mod.log" | tail -n 1 | grep -oE '[0-9]+ passed' | grep -oE '[0-9]+')
            [ -n "$inner" ] && P=$inner
        fi
        if [ "$RC" -ne 0 ] || [ "$P" -eq 0 ] || ! grep -qE '^OK' "$LOGS/$part-$mod.log"; then
            bad=1
            notes+=("$mod: exit $RC, $P passed, $F failed")
            [ "$F" -eq 0 ] && F=1          # a crash or timeout is a failure
        fi
        p=$((p + P)); f=$((f + F))
    done
    record "$part" "$p" "$f" "$bad" "$(IFS=';'; echo "${notes[*]:-}")"
}

modules_in() {  # modules_in DIR PATTERN
    (cd "$1" 2>/dev/null && ls $2 2>/dev/null | sed 's/\.py$//')
}

part_fc_core() {
    FCRUN=(freecadcmd)
    run_fc_modules fc-core "$ROOT/tests/freecad" test_fc_core
}

part_fc() {
    FCRUN=(freecadcmd)
    run_fc_modules freecad "$ROOT/tests/freecad" \
        $(modules_in "$ROOT/tests/freecad" 'test_fc_*.py' | grep -vx test_fc_core)
}

part_gui() {
    FCRUN=("${XVFB[@]}" freecad)
    run_fc_modules gui "$ROOT/tests/gui" $(modules_in "$ROOT/tests/gui" 'test_gui_*.py')
}

part_ocp() {
    say "ocp: $VENV/bin/python -m pytest tests/ocp"
    run_logged "$LOGS/ocp.log" "$VENV/bin/python" -m pytest -q -p no:cacheprovider tests/ocp
    pytest_counts "$LOGS/ocp.log"
    local note=""; [ "$RC" -eq 5 ] && note="pytest exit 5: no test collected"
    record ocp "$P" "$F" "$RC" "$note"
}

# ---------------------------------------------------------------------------- main
status=0
for arg in "$@"; do
    case $arg in
        deps) deps_fc && deps_py && deps_cq || { echo "installing failed"; exit 1; } ;;
        deps-fc) deps_fc || exit 1 ;;
        deps-py) deps_py || exit 1 ;;
        deps-cq) deps_cq || exit 1 ;;
        core) part_core ;;
        fc-core) part_fc_core ;;
        fc) part_fc ;;
        gui) part_gui ;;
        ocp) part_ocp ;;
        all) part_core; part_fc_core; part_fc; part_gui; part_ocp ;;
        *) echo "unknown part: $arg (deps, deps-fc, deps-py, deps-cq, core, fc-core, fc, gui, ocp, all)"
           exit 2 ;;
    esac
done

if [ ${#SUMMARY[@]} -gt 0 ]; then
    say "summary (logs in ${LOGS#$ROOT/})"
    printf '%s\n' "${SUMMARY[@]}"
    if [ ${#FAILED_PARTS[@]} -gt 0 ]; then
        echo "FAILED parts: ${FAILED_PARTS[*]}"
        status=1
    fi
    echo "$TOTAL_PASS passed, $TOTAL_FAIL failed"
fi
exit $status

#!/usr/bin/env bash
# RationalMotion test driver, called by the Makefile (`make test`, `make test-core`, ...).
#
#   .ci/test.sh deps            install what is missing (apt, pip, the cadquery venv, the
#                               FreeCAD 1.0 chroot)
#   .ci/test.sh deps-fc         only FreeCAD, xvfb and the Debian python packages
#   .ci/test.sh deps-fc1        only the FreeCAD 1.0 chroot (.ci/fc1.sh build)
#   .ci/test.sh PART...         run parts: core fc-core fc gui fc1-core fc1 fc1-gui ocp
#                               (or: all)
#
# fc-core, fc, gui run on this host's FreeCAD (0.20 on Debian 12); fc1-core, fc1, fc1-gui run
# the same suites on FreeCAD 1.0 in a Debian 13 chroot (.ci/fc1.sh: built on first use,
# cached outside the repository, mounts undone after every run).
#
# Every part prints "<part>: N passed, M failed, K skipped"; a part fails when its runner
# fails or runs no test (pytest exit code 5, "Ran 0 tests", no test module).  A suite run on
# both FreeCAD versions must run the same number of tests there; every skipped test is listed
# with its reason.  The summary has one line per part (with the FreeCAD version) and the
# total "N passed, M failed, K skipped".
set -u
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT" || exit 2
PY=${PYTHON:-python3}
FCPY=/usr/bin/python3                 # FreeCAD's interpreter on Debian 12
FC1=(bash "$ROOT/.ci/fc1.sh" run)     # prefix: run a command in the FreeCAD 1.0 chroot
[ "$(id -u)" -eq 0 ] || FC1=(sudo "${FC1[@]}")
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

deps_fc1() {
    [ "$(id -u)" -eq 0 ] && bash "$ROOT/.ci/fc1.sh" build || sudo bash "$ROOT/.ci/fc1.sh" build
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
TOTAL_SKIP=0
FAILED_PARTS=()
SUMMARY=()
SKIPS=()                  # "part: the skipped test and its reason"
declare -A RAN            # part -> tests run (passed + failed + skipped)
declare -A VERSION        # part -> "FreeCAD 0.20.2" / "Python 3.11.9" ...
S=0

record() {  # record PART PASSED FAILED OK(0/1) NOTE   (skipped: $S)
    local part=$1 p=$2 f=$3 ok=$4 note=${5:-} s=${S:-0} line
    TOTAL_PASS=$((TOTAL_PASS + p))
    TOTAL_FAIL=$((TOTAL_FAIL + f))
    TOTAL_SKIP=$((TOTAL_SKIP + s))
    RAN[$part]=$((p + f + s))
    [ "$p" -eq 0 ] && [ -z "$note" ] && note="ran no test"
    line=$(printf '%-9s %-15s %4d passed, %d failed, %d skipped' "$part" "${VERSION[$part]:-}" "$p" "$f" "$s")
    if [ "$ok" -ne 0 ] || [ "$p" -eq 0 ]; then
        FAILED_PARTS+=("$part")
        SUMMARY+=("FAIL  $line${note:+  ($note)}")
    else
        SUMMARY+=("ok    $line${note:+  ($note)}")
    fi
    printf '\n%s\n' "$part: $p passed, $f failed, $s skipped${note:+  ($note)}"
    S=0
}

# skipped tests with their reasons, from unittest (-v: "... skipped 'why'") and pytest (-rs)
collect_skips() {  # collect_skips PART LOG
    local l
    while IFS= read -r l; do
        [ -n "$l" ] && SKIPS+=("$1: $l")
    done < <(grep -oE "(test[A-Za-z0-9_]* \([A-Za-z0-9_.]+\) \.\.\. )?skipped '[^']*'|^SKIPPED .*" "$2" |
             sed 's/^SKIPPED //')
}

# the FreeCAD version of a runner prefix (nothing: this host; "${FC1[@]}": the chroot)
fc_version() {
    "$@" freecadcmd -c "import FreeCAD; print('FreeCAD ' + '.'.join(FreeCAD.Version()[:3]))" \
        </dev/null 2>/dev/null | grep -oE '^FreeCAD [0-9.]+' | tail -n 1
}

# pytest's closing line: "3 failed, 10 passed, 2 skipped in 1.2s"
pytest_counts() {
    local line
    line=$(grep -E '^=*\s*[0-9]+ (passed|failed|error|errors|skipped|deselected)' "$1" | tail -n 1)
    P=$(grep -oE '[0-9]+ passed' <<<"$line" | grep -oE '[0-9]+' || true)
    F1=$(grep -oE '[0-9]+ failed' <<<"$line" | grep -oE '[0-9]+' || true)
    F2=$(grep -oE '[0-9]+ errors?' <<<"$line" | grep -oE '[0-9]+' || true)
    S=$(grep -oE '[0-9]+ skipped' <<<"$line" | grep -oE '[0-9]+' || true)
    P=${P:-0}
    S=${S:-0}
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
    S=${sk:-0}
    P=$(( ${ran:-0} - F - S ))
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
    VERSION[core]="Python $($PY -c 'import platform; print(platform.python_version())')"
    run_logged "$LOGS/core.log" "$PY" -m pytest -q -rs -p no:cacheprovider tests
    pytest_counts "$LOGS/core.log"
    collect_skips core "$LOGS/core.log"
    local note=""; [ "$RC" -eq 5 ] && note="pytest exit 5: no test collected"
    record core "$P" "$F" "$RC" "$note"
}

# one freecadcmd/freecad process per unittest module; sums the counts
run_fc_modules() {  # run_fc_modules PART DIR MODULE...   (uses FCRUN, FCPRE)
    local part=$1 dir=$2; shift 2
    local p=0 f=0 s=0 bad=0 notes=()
    VERSION[$part]=$(fc_version "${FCPRE[@]}")
    if [ -z "${VERSION[$part]}" ]; then
        record "$part" 0 0 1 "FreeCAD does not start${FCPRE:+ in the chroot (.ci/fc1.sh status)}"
        return
    fi
    if [ $# -eq 0 ]; then
        record "$part" 0 0 1 "no test module in ${dir#$ROOT/}"
        return
    fi
    for mod in "$@"; do
        say "$part: $mod"
        run_logged "$LOGS/$part-$mod.log" "${FCPRE[@]}" "${FCRUN[@]}" -P "$dir" -t "$mod" -M "$ROOT"
        unittest_counts "$LOGS/$part-$mod.log"
        collect_skips "$part" "$LOGS/$part-$mod.log"
        if [ "$mod" = test_fc_core ]; then
            # count the pytest tests that ran inside FreeCAD, not the one wrapping test
            local inner
            inner=$(grep -oE "core suite in FreeCAD's Python [^:]*: [0-9]+ passed, [0-9]+ failed, [0-9]+ skipped" \
                    "$LOGS/$part-$mod.log" | tail -n 1 | sed 's/.*: //')
            if [ -n "$inner" ]; then
                P=$(grep -oE '^[0-9]+' <<<"$inner")
                F=$(grep -oE '[0-9]+ failed' <<<"$inner" | grep -oE '[0-9]+')
                S=$(grep -oE '[0-9]+ skipped' <<<"$inner" | grep -oE '[0-9]+')
            fi
        fi
        if [ "$RC" -ne 0 ] || [ "$P" -eq 0 ] || ! grep -qE '^OK' "$LOGS/$part-$mod.log"; then
            bad=1
            notes+=("$mod: exit $RC, $P passed, $F failed")
            [ "$F" -eq 0 ] && F=1          # a crash or timeout is a failure
        fi
        p=$((p + P)); f=$((f + F)); s=$((s + S))
    done
    S=$s
    record "$part" "$p" "$f" "$bad" "$(IFS=';'; echo "${notes[*]:-}")"
}

modules_in() {  # modules_in DIR PATTERN
    (cd "$1" 2>/dev/null && ls $2 2>/dev/null | sed 's/\.py$//')
}

# PART-NAME RUNNER-PREFIX...: the host's FreeCAD (no prefix) or FreeCAD 1.0 in the chroot
part_fc_core() {
    local name=$1; shift; FCPRE=("$@")
    FCRUN=(env RM_CORE_PYTEST_ARGS=-rs freecadcmd)
    run_fc_modules "$name" "$ROOT/tests/freecad" test_fc_core
}

part_fc() {
    local name=$1; shift; FCPRE=("$@")
    FCRUN=(freecadcmd)
    run_fc_modules "$name" "$ROOT/tests/freecad" \
        $(modules_in "$ROOT/tests/freecad" 'test_fc_*.py' | grep -vx test_fc_core)
}

part_gui() {
    local name=$1; shift; FCPRE=("$@")
    FCRUN=("${XVFB[@]}" freecad)
    run_fc_modules "$name" "$ROOT/tests/gui" $(modules_in "$ROOT/tests/gui" 'test_gui_*.py')
}

# a suite that ran on both FreeCAD versions must have run the same number of tests
compare_versions() {  # compare_versions PART-0.20 PART-1.0
    local a=$1 b=$2
    [ -n "${RAN[$a]:-}" ] && [ -n "${RAN[$b]:-}" ] || return 0
    if [ "${RAN[$a]}" -ne "${RAN[$b]}" ]; then
        FAILED_PARTS+=("$a/$b")
        SUMMARY+=("FAIL  $a ran ${RAN[$a]} tests on ${VERSION[$a]}, $b ran ${RAN[$b]} on ${VERSION[$b]}")
    else
        SUMMARY+=("ok    $a = $b: ${RAN[$a]} tests on both ${VERSION[$a]} and ${VERSION[$b]}")
    fi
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
        deps) deps_fc && deps_py && deps_cq && deps_fc1 || { echo "installing failed"; exit 1; } ;;
        deps-fc) deps_fc || exit 1 ;;
        deps-fc1) deps_fc1 || exit 1 ;;
        deps-py) deps_py || exit 1 ;;
        deps-cq) deps_cq || exit 1 ;;
        core) part_core ;;
        fc-core) part_fc_core fc-core ;;
        fc) part_fc freecad ;;
        gui) part_gui gui ;;
        fc1-core) part_fc_core fc1-core "${FC1[@]}" ;;
        fc1) part_fc fc1 "${FC1[@]}" ;;
        fc1-gui) part_gui fc1-gui "${FC1[@]}" ;;
        ocp) part_ocp ;;
        all) part_core; part_fc_core fc-core; part_fc freecad; part_gui gui
             part_fc_core fc1-core "${FC1[@]}"; part_fc fc1 "${FC1[@]}"
             part_gui fc1-gui "${FC1[@]}"; part_ocp ;;
        *) echo "unknown part: $arg (deps, deps-fc, deps-fc1, deps-py, deps-cq, core, fc-core, fc, gui,"
           echo "  fc1-core, fc1, fc1-gui, ocp, all)"
           exit 2 ;;
    esac
done

compare_versions fc-core fc1-core
compare_versions freecad fc1
compare_versions gui fc1-gui

if [ ${#SUMMARY[@]} -gt 0 ]; then
    say "summary (logs in ${LOGS#$ROOT/})"
    printf '%s\n' "${SUMMARY[@]}"
    if [ ${#SKIPS[@]} -gt 0 ]; then
        echo "skipped:"
        printf '  %s\n' "${SKIPS[@]}"
    fi
    if [ ${#FAILED_PARTS[@]} -gt 0 ]; then
        echo "FAILED parts: ${FAILED_PARTS[*]}"
        status=1
    fi
    echo "$TOTAL_PASS passed, $TOTAL_FAIL failed, $TOTAL_SKIP skipped"
fi
exit $status

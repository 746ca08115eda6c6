#!/usr/bin/env bash
# FreeCAD 1.0 (Debian 13 "trixie") in a chroot, for the fc1-* parts of .ci/test.sh.
#
#   .ci/fc1.sh build            build the chroot unless a complete one is cached
#   .ci/fc1.sh run CMD [ARG..]  run CMD inside it, in the repository (bind-mounted at the
#                               same path), with proc, dev, devpts mounted for the run only
#   .ci/fc1.sh shell            an interactive shell inside it
#   .ci/fc1.sh status           where the cache is and whether it is complete
#
# The chroot lives OUTSIDE the repository: $RM_FC1_CHROOT (default
# /var/cache/rationalmotion/trixie-fc1).  It is built once with debootstrap --variant=minbase
# from the Debian mirror that apt on this host already uses (read from /etc/apt at run time;
# $RM_DEBIAN_MIRROR overrides it) and reused afterwards.  The build goes to DIR.partial and is
# renamed to DIR only after every package is installed and the marker file is written, so a
# build that was interrupted is thrown away and rebuilt, never used.
#
# Every mount is made in a private mount namespace (unshare) when available, and undone by an
# EXIT trap in any case, so nothing stays mounted after a run, also when the run fails.
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
SELF=$ROOT/.ci/fc1.sh
DIR=${RM_FC1_CHROOT:-/var/cache/rationalmotion/trixie-fc1}
SUITE=trixie
PACKAGES="freecad-python3 xvfb xauth python3-sympy python3-pytest python3-hypothesis python3-numpy"
MARKER=.rationalmotion-complete          # holds the package list; written last
LANG_C=C.UTF-8

die() { echo "fc1: $*" >&2; exit 1; }
need_root() { [ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, mount, chroot): run as root or via sudo"; }

# The first URI of a Debian archive ("…/debian", not "…/debian-security") in the host's apt
# sources, deb822 (*.sources) or one-line (*.list) format.
host_mirror() {
    local files=() f uri
    [ -n "${RM_DEBIAN_MIRROR:-}" ] && { echo "$RM_DEBIAN_MIRROR"; return 0; }
    [ -f /etc/apt/sources.list ] && files+=(/etc/apt/sources.list)
    for f in /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
        [ -f "$f" ] && files+=("$f")
    done
    for f in "${files[@]}"; do
        case $f in
            *.sources) uri=$(awk 'tolower($1)=="uris:" {for (i=2;i<=NF;i++) print $i}' "$f") ;;
            *) uri=$(awk '$1=="deb" {for (i=2;i<=NF;i++) if ($i !~ /^\[/ && $i !~ /\]$/ && $i !~ /=/) {print $i; break}}' "$f") ;;
        esac
        uri=$(grep -E '^(https?|file)://.*/debian/?$' <<<"$uri" | head -n 1)
        [ -n "$uri" ] && { echo "${uri%/}"; return 0; }
    done
    return 1
}
host_security_mirror() {  # the host's debian-security URI, if it has one
    cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources 2>/dev/null |
        grep -oE '(https?|file)://[^ ]*/debian-security/?' | head -n 1 | sed 's:/$::'
}

# ------------------------------------------------------------------------------- mounts
MOUNTED=()
undo_mounts() {
    local i
    for ((i = ${#MOUNTED[@]} - 1; i >= 0; i--)); do
        umount "${MOUNTED[$i]}" 2>/dev/null || umount -l "${MOUNTED[$i]}" 2>/dev/null ||
            echo "fc1: could not unmount ${MOUNTED[$i]}" >&2
    done
    MOUNTED=()
}
do_mount() {  # do_mount TARGET MOUNT-ARGS...
    local target=$1; shift
    mkdir -p "$target"
    mount "$@" "$target" || return 1
    MOUNTED+=("$target")
}
mount_system() {  # mount_system CHROOT
    local c=$1
    do_mount "$c/proc" -t proc proc &&
    do_mount "$c/dev" --bind /dev &&
    do_mount "$c/dev/pts" -t devpts -o newinstance,ptmxmode=0666 devpts &&
    do_mount "$c/dev/shm" -t tmpfs -o mode=1777 tmpfs
}
mounted_under() {  # prints mount points at or below $1 (from this namespace's view)
    awk -v d="$1" '$2 == d || index($2, d "/") == 1 {print $2}' /proc/self/mounts
}

# ------------------------------------------------------------------------------- build
is_complete() { [ -f "$DIR/$MARKER" ] && [ "$(cat "$DIR/$MARKER")" = "$PACKAGES" ]; }

build() {
    need_root
    is_complete && return 0
    mkdir -p "$(dirname "$DIR")"
    exec 9>"$DIR.lock"
    flock -w 3600 9 || die "another build holds $DIR.lock"
    is_complete && return 0                      # built by the run that held the lock
    if [ -n "${RM_FC1_IN_NS:-}" ] || ! command -v unshare >/dev/null 2>&1; then
        build_locked
    else
        RM_FC1_IN_NS=1 unshare --mount --propagation private bash "$SELF" _build
    fi
    local rc=$?
    exec 9>&-
    return $rc
}

build_locked() {
    local mirror security tmp=$DIR.partial t0=$SECONDS
    mirror=$(host_mirror) || die "no Debian mirror found in /etc/apt (set RM_DEBIAN_MIRROR)"
    security=$(host_security_mirror || true)
    if ! command -v debootstrap >/dev/null 2>&1; then
        echo "fc1: apt-get install debootstrap"
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap ||
            die "cannot install debootstrap"
    fi
    for d in "$DIR" "$tmp"; do                   # an old or half-built tree: throw it away
        [ -e "$d" ] || continue
        [ -z "$(mounted_under "$d")" ] || die "$d has mounts ($(mounted_under "$d" | tr '\n' ' ')); unmount them first"
        echo "fc1: removing the incomplete or outdated $d"
        rm -rf --one-file-system "$d" || die "cannot remove $d"
    done
    echo "fc1: debootstrap --variant=minbase $SUITE $tmp $mirror"
    debootstrap --variant=minbase "$SUITE" "$tmp" "$mirror" >"$DIR.debootstrap.log" 2>&1 ||
        { tail -n 30 "$DIR.debootstrap.log"; die "debootstrap failed (log: $DIR.debootstrap.log)"; }
    {
        echo "deb $mirror $SUITE main"
        echo "deb $mirror $SUITE-updates main"
        [ -n "$security" ] && echo "deb $security $SUITE-security main"
    } >"$tmp/etc/apt/sources.list"
    cp -L /etc/resolv.conf "$tmp/etc/resolv.conf" 2>/dev/null || true
    trap undo_mounts EXIT
    mount_system "$tmp" || die "mounting proc/dev/devpts in $tmp failed"
    echo "fc1: apt-get install $PACKAGES (in the chroot)"
    chroot "$tmp" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=$LANG_C \
        DEBIAN_FRONTEND=noninteractive bash -c \
        "apt-get update -qq && apt-get install -y -qq --no-install-recommends $PACKAGES && apt-get clean" \
        >"$DIR.apt.log" 2>&1 ||
        { tail -n 30 "$DIR.apt.log"; die "apt-get in the chroot failed (log: $DIR.apt.log)"; }
    chroot "$tmp" freecadcmd --version </dev/null 2>&1 | grep -q 'FreeCAD 1\.' ||
        die "freecadcmd in the chroot is not FreeCAD 1.x"
    undo_mounts
    trap - EXIT
    echo "$PACKAGES" >"$tmp/$MARKER"
    mv "$tmp" "$DIR" || die "cannot rename $tmp to $DIR"
    echo "fc1: chroot ready in $((SECONDS - t0)) s: $DIR ($(du -sh --one-file-system "$DIR" | cut -f1))"
}

# ------------------------------------------------------------------------------- run
run_inside() {  # in a private mount namespace (or not, then the trap cleans up)
    trap undo_mounts EXIT
    trap 'exit 130' INT TERM
    mount_system "$DIR" || die "mounting proc/dev/devpts in $DIR failed"
    do_mount "$DIR$ROOT" --bind "$ROOT" || die "bind-mounting $ROOT failed"
    local keep=() v
    for v in CI QTWEBENGINE_CHROMIUM_FLAGS PYTHONDONTWRITEBYTECODE DISPLAY $(compgen -e | grep -E '^RM_'); do
        [ -n "${!v+x}" ] && keep+=("$v=${!v}")
    done
    chroot "$DIR" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=$LANG_C \
        "${keep[@]}" bash -c 'cd "$0" && exec "$@"' "$ROOT" "$@"
}

run() {
    need_root
    [ $# -gt 0 ] || set -- bash
    build || exit 1
    if [ -n "${RM_FC1_IN_NS:-}" ] || ! command -v unshare >/dev/null 2>&1; then
        run_inside "$@"
    else
        RM_FC1_IN_NS=1 exec unshare --mount --propagation private bash "$SELF" _run "$@"
    fi
}

cmd=${1:-status}; shift || true
case $cmd in
    build) build ;;
    run) run "$@" ;;
    shell) run bash ;;
    status)
        echo "chroot: $DIR"
        if is_complete; then
            echo "complete: $(run freecadcmd -c "import FreeCAD; print('FreeCAD ' + '.'.join(FreeCAD.Version()[:3]))" </dev/null 2>/dev/null | grep -E '^FreeCAD [0-9]' | tail -n 1)"
        else echo "not built (or incomplete)"; exit 1; fi ;;
    mirror) host_mirror ;;
    _build) build_locked ;;
    _run) run_inside "$@" ;;
    *) die "unknown command $cmd (build, run, shell, status, mirror)" ;;
esac

#!/bin/sh
# make golden-update [NAME=golden_ao]: re-render the golden references, or
# only the one named (golden_ao, golden_ao_bent, golden_lights, golden_gi,
# golden_aocache),
# and print for each how far it moved from the old reference (RMS and
# largest difference over RGBA, for the commit message). Run it only on
# purpose, after checking the new images, and say why in the commit.
# GOLDEN_DIR (default tests/golden) is where the references live.
ROOT=$(pwd)
DIR=${GOLDEN_DIR:-$ROOT/tests/golden}
IMGTOOL="$ROOT/$BUILD/testtools/imgtool"
ALL="golden_ao golden_ao_bent golden_lights golden_gi golden_aocache"
names=${NAME:-$ALL}
for n in $names; do
    case " $ALL " in *" $n "*) ;; *)
        echo "golden-update: unknown NAME '$n' (one of: $ALL)" >&2; exit 2 ;;
    esac
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
render() {  # SCENE [ARGS...]
    s=$1; shift
    (cd "$tmp" && "$ROOT/$BIN/rendrib" "$@" "$ROOT/tests/scenes/$s.rib") ||
        { echo "golden-update: rendering tests/scenes/$s.rib failed" >&2; exit 1; }
}
case " $names " in *" golden_ao "*|*" golden_ao_bent "*) render golden_ao ;; esac
case " $names " in *" golden_lights "*) render golden_lights ;; esac
case " $names " in *" golden_gi "*)
    (cd "$tmp" && "$ROOT/$BIN/slc" "$ROOT/examples/gi/mirror.sl" "$ROOT/examples/gi/bounce.sl") || exit 1
    render golden_gi --searchpath "$tmp" ;;
esac
case " $names " in *" golden_aocache "*)
    (cd "$tmp" && "$ROOT/$BIN/slc" "$ROOT/tests/scenes/aocache.sl") || exit 1
    render golden_aocache --searchpath "$tmp" ;;
esac
for n in $names; do
    if [ -f "$DIR/$n.exr" ]; then
        change=$("$IMGTOOL" diff "$tmp/$n.exr" "$DIR/$n.exr" --rms 1e30 --max 1e30 |
                 sed -n 's/^rms \([^ ]*\) .*, max \([^ ]*\) at pixel \([^ ]*\) .*/rms \1, max \2 at pixel \3/p')
    else
        change="new"
    fi
    cp "$tmp/$n.exr" "$DIR/$n.exr" || exit 1
    echo "updated $n.exr: $change"
done

#!/bin/bash
# Compatibility run over a corpus of shaders and scenes written elsewhere:
# compiles every .sl under the corpus with slc, renders every .rib scene with
# rendrib, and prints one line,
#   compat: shaders K/N compiled, scenes R/S rendered with all their own
#   shaders; R/P of the scenes whose files are all present
# with the failures of each file (first error line), crashes and timeouts in
# OUT/compat.log, and the RMS difference of each rendered image from the one
# shipped with its scene in OUT/rmse.txt (tools/compat_rmse.sh).
#
#   tools/compat.sh [-j jobs] [-t seconds] [-o outdir] [-R] [-f regex] CORPUS
#
# -R renders again with the shaders an earlier run left in outdir; -f renders
# only the scenes whose paths match the extended regex, keeping the results
# of the others in outdir; -S renders nothing and sums up the results in
# outdir again (of runs over parts, merged).
# Shaders: each .sl is compiled in a folder of its own with its own folder and
# every corpus folder holding shader headers (.h with no C sources beside
# them; those of the same collection first) as include paths.  Left out and
# counted apart: RSL 2.0 class shaders, files whose #include names a header
# the corpus lacks, and files that define no shader (function libraries).
# Scenes: a .rib (or .rib.gz) with WorldBegin; an archive without it is not a
# scene.  Each renders in a folder of links to its own folder's entries and
# copies of its images and maps (so nothing shipped beside it is written
# over; a corpus file written anyway is listed), the folders its Display
# names made, with compiled shaders searched in the .sl files of its folder,
# then of the folders above it, then the standard shaders, then its
# collection, then the whole corpus: a renderer resolves a standard name
# to its own copy, so neither another renderer's plastic or arealight nor a
# copy elsewhere in the collection (the RenderMan Companion's pointlight,
# which sits at the camera where the standard one sits at the light's
# origin) is the one the scene had.  The
# scenes of its folder that write a file it names and the folder lacks (a
# shadow or environment pass) render first, in the same folder.  A scene
# renders with all its own shaders when rendrib exits 0, writes an image (a
# file of an image type, or one its Display lines name), and warns about no
# shader it cannot find or load.
# Counted apart, as scenes that render nowhere as stored: those naming a
# shader no .sl of the corpus defines (nor a standard one), a file no folder
# of the corpus holds, or an absolute path of the author's machine; and
# templates for other tools (a '$' placeholder or a bare macro name where
# RIB has values).  Both count among all scenes (S), not among those whose
# files are all present (P).
# An exit by signal is a crash; a run that uses more processor time than the
# timeout (-t, seconds; as many times that as the scene has tens of frames,
# up to ten) is a hang, and so is one still running after ten times that on
# the clock (listed with the processor time it used).  Runs are niced
# (NICE, 10 unless set).  A rendered scene that skipped requests rendrib does
# not know (and so perhaps objects) is listed with them.  A scene shipped with
# an image of the same base name is listed as a pair (with the one its
# Display writes, where a .tif and a .tiff both ship).
set -u

if [ -z "${COMPAT_STEP:-}" ]; then
    JOBS=2
    TIMEOUT=60
    OUT=
    REUSE=
    FILTER=
    SUMMARY=
    while getopts "j:t:o:Rf:S" opt; do
        case $opt in
        j) JOBS=$OPTARG ;;
        t) TIMEOUT=$OPTARG ;;
        o) OUT=$OPTARG ;;
        R) REUSE=1 ;;
        f) FILTER=$OPTARG ;;
        S) SUMMARY=1 REUSE=1 ;;
        *) echo "usage: compat.sh [-j jobs] [-t seconds] [-o outdir] [-R] [-f regex] [-S] CORPUS" >&2; exit 2 ;;
        esac
    done
    shift $((OPTIND - 1))
    if [ $# -ne 1 ] || [ ! -d "$1" ]; then
        echo "usage: compat.sh [-j jobs] [-t seconds] [-o outdir] [-R] [-f regex] [-S] CORPUS (a folder)" >&2
        exit 2
    fi
    HERE=$(cd "$(dirname "$0")/.." && pwd)
    CORPUS=$(cd "$1" && pwd)
    OUT=${OUT:-$HERE/build/compat}
    mkdir -p "$OUT" && OUT=$(cd "$OUT" && pwd)
    SLC=${SLC:-$HERE/bin/slc}
    RENDRIB=${RENDRIB:-$HERE/bin/rendrib}
    STDSHADERS=${STDSHADERS:-$HERE/build/shaders}
    NICE=${NICE:-10}
    export CORPUS OUT SLC RENDRIB STDSHADERS TIMEOUT NICE
fi

# A file's key: its path under the corpus with '/' made '%'.
key() { local p=${1#"$CORPUS"/}; echo "${p//\//%}"; }
# The collection of a file: its first folder under the corpus.
coll() { local p=${1#"$CORPUS"/}; case $p in */*) echo "${p%%/*}" ;; *) echo . ;; esac; }
# The first line of a log that says what went wrong.
first_error() {
    grep -m1 -E '(^|: )(fatal )?error[: ]|Assertion|Segmentation|Sanitizer' "$1" ||
        grep -m1 -E 'warning: .*shader' "$1" || tail -n 1 "$1"
}

compile_one() {
    local sl=$1 k dir c res inc
    k=$(key "$sl"); dir=$(dirname "$sl"); c=$(coll "$sl")
    res="$OUT/res/sl/$k"
    if grep -qE '^[[:space:]]*class[[:space:]]+[A-Za-z_]|public[[:space:]]+void[[:space:]]+(surface|displacement|light|volume|imager)[[:space:]]*\(' "$sl"; then
        printf 'skip-rsl2\t%s\tRSL 2.0 class shader\n' "$sl" >"$res"; return
    fi
    inc=(-I "$dir")
    while IFS= read -r d; do inc+=(-I "$d"); done < <(grep -F "$CORPUS/$c/" "$OUT/incdirs"; grep -vF "$CORPUS/$c/" "$OUT/incdirs")
    local w="$OUT/slo/by/$k"
    rm -rf "$w" && mkdir -p "$w"
    (ulimit -t 60; cd "$w" && timeout -k 5 600 nice -n "$NICE" "$SLC" "${inc[@]}" "$sl") >"$w/log" 2>&1
    local rc=$? why
    why=$(first_error "$w/log")
    if [ $rc -eq 0 ]; then
        printf 'ok\t%s\t\n' "$sl" >"$res"
    elif [ $rc -eq 124 ] || [ $rc -eq 137 ] || [ $rc -eq 152 ]; then
        printf 'timeout\t%s\tno result after 60 s of processor time\n' "$sl" >"$res"
    elif [ $rc -gt 128 ]; then
        printf 'crash\t%s\tsignal %d: %s\n' "$sl" $((rc - 128)) "$why" >"$res"
    elif grep -q "cannot find include file" "$w/log"; then
        printf 'skip-header\t%s\t%s\n' "$sl" "$why" >"$res"
    elif grep -q "no shader is defined in this file" "$w/log"; then
        printf 'skip-noshader\t%s\t%s\n' "$sl" "$why" >"$res"
    else
        printf 'fail\t%s\t%s\n' "$sl" "$why" >"$res"
    fi
}

# rendrib's warnings for a shader a scene names and does not get (or gets
# another shader of its name while its own source beside it is not compiled).
NOSHADER="shader '[^']*' (not found|is unavailable|is not compiled)|cannot load shader|' is an? [a-z]+ shader, not|beside the scene is not compiled"

# The names of the images a RIB's Display lines write.
display_names() { grep -a -oE '^[[:space:]]*Display[[:space:]]+"[^"]*"' | sed -E 's/.*"([^"]*)"/\1/'; }
# The file names on a RIB's Make* lines (the maps made and their sources).
make_names() { grep -a -E '^[[:space:]]*Make[A-Za-z]+[[:space:]]' | grep -oE '"[^"]*"' | tr -d '"'; }
# A name without its leading "+" (another Display of the frame) and "./".
plain_name() { local n=${1#+}; while [ "${n#./}" != "$n" ]; do n=${n#./}; done; echo "$n"; }

# Files a render may write over: images, maps and textures (by extension).
is_map() {
    case ${1,,} in
    *.tif|*.tiff|*.tx|*.tex|*.tdl|*.env|*.sm|*.shd|*.shad|*.z|*.zfile|*.map|*.exr|*.png|*.jpg|\
    *.jpeg|*.ppm|*.ptc|*.bkm|*.pic|*.sgi|*.bmp|*.tga|*.hdr) return 0 ;;
    esac
    return 1
}
# stage DIR W: W gets a link to each entry of DIR, but a copy of each file
# of an image or map type, so a render never writes through a link into
# the corpus.
stage() {
    local e b
    for e in "$1"/* "$1"/.[!.]*; do
        [ -e "$e" ] || continue
        b=${e##*/}
        if [ -f "$e" ] && is_map "$b"; then cp "$e" "$2/$b"; else ln -s "$e" "$2/$b"; fi
    done
}
# real_dirs W DIR REL: the folders of the relative path REL become real
# folders of W (staged from DIR's), made when the corpus lacks them (git
# keeps no empty folder, and renders were written into such); 1 when REL
# leaves W.
real_dirs() {
    local w=$1 src=$2 part parts
    IFS=/ read -r -a parts <<<"$3"
    for part in "${parts[@]}"; do
        case $part in ''|.) continue ;; ..) return 1 ;; esac
        src="$src/$part" w="$w/$part"
        if [ -L "$w" ] && [ -d "$w" ]; then
            rm -f "$w" && mkdir "$w" && stage "$src" "$w"
        elif [ ! -e "$w" ]; then
            mkdir "$w"
        fi
    done
}
# The first line of a RIB that makes it a template for some other tool,
# not RIB: a '$' outside strings and comments (shrimp's "$(imager_shader)")
# or a request given bare upper-case words (cpp macros: "ShadingRate SR");
# status 1 when there is none. Binary RIB is not looked into.
template_line() {
    LC_ALL=C awk '
        /[\200-\377]/ { exit 1 }
        { l = $0; gsub(/"[^"]*"/, "", l); sub(/#.*/, "", l)
          if (l ~ /\$/ || l ~ /^[ \t]*[A-Z][A-Za-z]+([ \t]+[A-Z][A-Z0-9_]+)+[ \t\r]*$/) {
              print $0; found = 1; exit 0 } }
        END { exit !found }'
}

# outputs W DIR TEXT RIB: in W, staged from DIR, the links of the files
# RIB's Display lines write are removed and those its Make* lines name
# become copies.
outputs() {
    local w=$1 dir=$2 text=$3 rib=$4 n
    while IFS= read -r n; do
        n=$(plain_name "$n")
        case $n in ''|/*|[A-Za-z]:*) continue ;; */*) real_dirs "$w" "$dir" "${n%/*}" || continue ;; esac
        if [ -L "$w/$n" ]; then rm -f "$w/$n"; fi
    done < <($text "$rib" 2>/dev/null | display_names)
    while IFS= read -r n; do
        case $n in ''|/*|[A-Za-z]:*|*/*) continue ;; esac
        if [ -L "$w/$n" ] && [ -f "$w/$n" ]; then cp --remove-destination "$dir/$n" "$w/$n"; fi
    done < <($text "$rib" 2>/dev/null | make_names)
}

# The scenes of a RIB's folder that write a file the RIB names and its
# folder lacks (the shadow or environment passes a beauty pass reads).
passes() {
    local rib=$1 text=$2 dir=${1%/*} other ot n
    for other in "$dir"/*.rib "$dir"/*.rib.gz; do
        [ -f "$other" ] && [ "$other" != "$rib" ] || continue
        if [ "$(head -c 2 "$other" | od -An -tx1 | tr -d ' ')" = 1f8b ]; then ot="gzip -dc"; else ot=cat; fi
        while IFS= read -r n; do
            n=$(plain_name "$n")
            case $n in ''|*/*) continue ;; esac
            if [ ! -e "$dir/$n" ] && $text "$rib" 2>/dev/null | grep -aqF "\"$n\""; then
                echo "$other"; break
            fi
        done < <($ot "$other" 2>/dev/null | display_names)
    done
}

# run W RIB LOG LIMIT: rendrib on RIB in W, under LIMIT seconds of processor
# time and ten times that on the clock; its status.
run() {
    local w=$1 rib=$2 log=$3 limit=$4 cpu=()
    [ -x /usr/bin/time ] && cpu=(/usr/bin/time -f '%U %S' -o "$w/.cpu")
    (ulimit -t "$limit"; cd "$w" &&
        "${cpu[@]}" timeout -k 5 $((limit * 10)) nice -n "$NICE" "$RENDRIB" -t 1 --searchpath "$SP" "$rib") >"$log" 2>&1
}
# The processor time a RIB may take: the timeout for each ten frames it
# holds (an animation is many renders), at least once and at most ten times.
limit_of() {
    local frames
    frames=$($1 "$2" 2>/dev/null | grep -acE '^[[:space:]]*FrameBegin')
    frames=$(( (frames + 9) / 10 ))
    [ "$frames" -ge 1 ] || frames=1
    [ "$frames" -le 10 ] || frames=10
    echo $((TIMEOUT * frames))
}

# Why a scene cannot render anywhere, on one line, from its log and text:
# a shader it names that no .sl of the corpus defines (nor a standard
# shader: those are found), a file it names that no folder of its
# collection holds, or an absolute path of the author's machine; status 1
# when none.
absent_why() {
    local log=$1 text=$2 rib=$3 name f b
    while IFS= read -r name; do
        [ -n "$name" ] || continue
        if ! grep -qixF "$name" "$OUT/shadernames"; then
            echo "shader '$name': no .sl in the corpus defines it"; return 0
        fi
    done < <(grep -oE "shader '[^']*' not found" "$log" | cut -d"'" -f2
             $text "$rib" 2>/dev/null | grep -aoE '^[[:space:]]*(Bxdf|Pattern)[[:space:]]+"[^"]*"' |
                 sed -E 's/.*"([^"]*)"/\1/')
    while IFS= read -r f; do
        [ -n "$f" ] || continue
        case $f in
        /*|[A-Za-z]:*) [ -e "$f" ] || { echo "'$f': an absolute path on the author's machine"; return 0; } ;;
        *) b=${f%%!*}; b=${b##*/}
           grep -qixF "$(coll "$rib")/$b" "$OUT/filenames" || { echo "'$f' is not in its collection"; return 0; } ;;
        esac
    done < <(grep -E ': error: ' "$log" | sed -nE -e "s/.*cannot read '([^']*)': No such file.*/\1/p" \
                 -e 's/.*"([^"]*)" does not exist.*/\1/p' -e 's/.*Could not open file: ([^:]*): No such file.*/\1/p' \
                 -e 's/.*cannot write image: Could not open "([^"]*)".*/\1/p')
    return 1
}

render_one() {
    local rib=$1 k dir c res text
    k=$(key "$rib"); dir=$(dirname "$rib"); c=$(coll "$rib")
    res="$OUT/res/rib/$k"
    rm -f "$OUT/res/pair/$k" "$OUT/res/skip/$k" "$OUT/res/wrote/$k"
    if [ "$(head -c 2 "$rib" | od -An -tx1 | tr -d ' ')" = 1f8b ]; then text="gzip -dc"; else text=cat; fi
    if ! $text "$rib" 2>/dev/null | grep -aqE 'WorldBegin'; then
        printf 'archive\t%s\tno WorldBegin\n' "$rib" >"$res"; return
    fi
    local w="$OUT/scenes/$k"
    rm -rf "$w" && mkdir -p "$w"
    if $text "$rib" 2>/dev/null | template_line >"$w/.template"; then
        printf 'template\t%s\tnot RIB but a template: %s\n' "$rib" "$(head -n 1 "$w/.template" | cut -c1-100)" >"$res"
        return
    fi
    stage "$dir" "$w"
    touch "$w/.begin"
    # the shaders of its folder, then of each folder above it in its collection
    SP=
    local up=$dir
    while [ "${up#"$CORPUS/"}" != "$up" ]; do
        [ -d "$OUT/pool/dir/$(key "$up")" ] && SP="$SP$OUT/pool/dir/$(key "$up"):"
        up=${up%/*}
    done
    SP="$SP$STDSHADERS:$OUT/pool/coll/$c:$OUT/pool/all"
    local p pt
    while IFS= read -r p; do
        if [ "$(head -c 2 "$p" | od -An -tx1 | tr -d ' ')" = 1f8b ]; then pt="gzip -dc"; else pt=cat; fi
        outputs "$w" "$dir" "$pt" "$p"
        run "$w" "${p##*/}" "$w/.pass.log" "$(limit_of "$pt" "$p")"
        echo "${p##*/}" >>"$w/.passes"
    done < <(passes "$rib" "$text")
    outputs "$w" "$dir" "$text" "$rib"
    touch "$w/.start"
    local limit
    limit=$(limit_of "$text" "$rib")
    run "$w" "$(basename "$rib")" "$w/.log" "$limit"
    local rc=$? why img used=
    [ -s "$w/.cpu" ] && used=$(tail -n 1 "$w/.cpu" | awk '{printf ", %.0f s of processor time", $1 + $2}')
    why=$(first_error "$w/.log")
    img=$(find "$w" -maxdepth 2 -newer "$w/.start" -type f \( -iname '*.tif' -o -iname '*.tiff' -o -iname '*.exr' -o -iname '*.png' -o -iname '*.jpg' -o -iname '*.ppm' \) | head -n 1)
    # or a file a Display names, whatever it ends in (shadow maps "*.shd",
    # "dof.0154", a TIFF named "*.xpm" by an unknown driver)
    if [ -z "$img" ]; then
        while IFS= read -r name; do
            name=$(plain_name "$name")
            if [ -f "$w/$name" ] && [ "$w/$name" -nt "$w/.start" ]; then img="$w/$name"; break; fi
        done < <($text "$rib" 2>/dev/null | display_names)
    fi
    local absent=
    if [ $rc -le 128 ]; then absent=$(absent_why "$w/.log" "$text" "$rib"); fi
    if [ $rc -eq 152 ] || [ $rc -eq 137 ]; then
        printf 'timeout\t%s\tno result after %s s of processor time\n' "$rib" "$limit" >"$res"
    elif [ $rc -eq 124 ]; then
        printf 'timeout\t%s\tno result after %s s%s\n' "$rib" $((limit * 10)) "$used" >"$res"
    elif [ $rc -gt 128 ]; then
        printf 'crash\t%s\tsignal %d: %s\n' "$rib" $((rc - 128)) "$why" >"$res"
    elif [ -n "$absent" ]; then
        printf 'absent\t%s\t%s\n' "$rib" "$absent" >"$res"
    elif [ $rc -ne 0 ]; then
        printf 'fail\t%s\t%s\n' "$rib" "$why" >"$res"
    elif grep -qE "$NOSHADER" "$w/.log"; then
        printf 'noshader\t%s\t%s\n' "$rib" "$(grep -m1 -E "$NOSHADER" "$w/.log")" >"$res"
    elif [ -z "$img" ]; then
        printf 'noimage\t%s\t%s\n' "$rib" "$(grep -m1 -E 'Display|display' "$w/.log" || echo "no image written")" >"$res"
    else
        printf 'ok\t%s\t%s\n' "$rib" "$img" >"$res"
        local skipped
        skipped=$(grep -oE "unknown request '[A-Za-z]+' \(skipped\)" "$w/.log" | cut -d"'" -f2 | sort -u | tr '\n' ' ')
        [ -n "$skipped" ] && printf '%s\t%s\n' "$rib" "${skipped% }" >"$OUT/res/skip/$k"
    fi
    # of the images of its base name, the one its Display writes (a .tif
    # and a .tiff may both ship, from different renderers), else the first
    local base=${rib%.gz} x shipped=; base=${base%.rib}
    while IFS= read -r name; do
        name=$(plain_name "$name")
        case $name in */*) continue ;; esac
        for x in tif tiff jpg jpeg png; do
            [ "$name" = "${base##*/}.$x" ] && [ -f "$base.$x" ] && { shipped=$base.$x; break 2; }
        done
    done < <($text "$rib" 2>/dev/null | display_names)
    for x in tif tiff jpg jpeg png; do
        [ -z "$shipped" ] && [ -f "$base.$x" ] && shipped=$base.$x
    done
    [ -n "$shipped" ] && printf '%s\t%s\n' "$rib" "$shipped" >"$OUT/res/pair/$k"
    # the corpus stays as it is: a file of it written during the run is listed
    find "$dir" -maxdepth 3 -newer "$w/.begin" -type f 2>/dev/null | sed "s|^|$rib\t|" >"$OUT/res/wrote/$k"
    [ -s "$OUT/res/wrote/$k" ] || rm -f "$OUT/res/wrote/$k"
}

case ${COMPAT_STEP:-} in
sl) for f in "$@"; do compile_one "$f"; done; exit 0 ;;
rib) for f in "$@"; do render_one "$f"; done; exit 0 ;;
esac

if [ -z "$REUSE" ]; then
    rm -rf "$OUT/res" "$OUT/pool" "$OUT/slo" "$OUT/scenes"
    mkdir -p "$OUT/res/sl" "$OUT/pool/all"
    # Folders of shader headers: .h files and no C or C++ sources beside them.
    find "$CORPUS" -name '*.h' -printf '%h\n' | sort -u | while IFS= read -r d; do
        ls "$d"/*.c "$d"/*.cpp "$d"/*.cc "$d"/*.cxx >/dev/null 2>&1 || echo "$d"
    done >"$OUT/incdirs"

    find "$CORPUS" -type f -name '*.sl' -print0 | sort -z |
        COMPAT_STEP=sl xargs -0 -r -n 4 -P "$JOBS" bash "$0"
    # Pools of compiled shaders: per source folder, per collection, all; the
    # first file (in path order) to define a name wins.
    for r in "$OUT"/res/sl/*; do
        [ -e "$r" ] || continue
        IFS=$'\t' read -r st sl _ <"$r"
        [ "$st" = ok ] || continue
        k=$(key "$sl"); d=$(key "$(dirname "$sl")"); c=$(coll "$sl")
        mkdir -p "$OUT/pool/dir/$d" "$OUT/pool/coll/$c"
        for slo in "$OUT/slo/by/$k"/*.slo; do
            [ -e "$slo" ] || continue
            cp -n "$slo" "$OUT/pool/dir/$d/"; cp -n "$slo" "$OUT/pool/coll/$c/"; cp -n "$slo" "$OUT/pool/all/"
        done
    done
elif [ ! -d "$OUT/res/sl" ]; then
    echo "compat.sh: -R needs the shaders of an earlier run in $OUT" >&2; exit 2
fi
if [ -z "$SUMMARY" ]; then
    if [ -z "$FILTER" ]; then
        rm -rf "$OUT/res/rib" "$OUT/res/pair" "$OUT/res/skip" "$OUT/res/wrote" "$OUT/scenes"
    fi
    mkdir -p "$OUT/res/rib" "$OUT/res/pair" "$OUT/res/skip" "$OUT/res/wrote"
    # What the corpus holds, to tell a file it lacks from one rendrib missed:
    # every file name (as COLLECTION/NAME), and every shader name (.sl file
    # names and the names their shaders declare).
    find "$CORPUS" -mindepth 2 -type f -printf '%P\n' | sed -E 's|/.*/|/|' | sort -u >"$OUT/filenames"
    find "$CORPUS" -maxdepth 1 -type f -printf './%f\n' >>"$OUT/filenames"
    find "$CORPUS" -type f -name '*.sl' -print0 | sort -z | xargs -0 -r cat 2>/dev/null | tr -s '\n\r\t' '   ' |
        grep -aoE '(surface|displacement|light|volume|imager|transformation)[[:space:]]+[A-Za-z_][A-Za-z0-9_]*[[:space:]]*\(' |
        awk '{ sub(/\(.*/, "", $2); print $2 }' >"$OUT/shadernames.tmp"
    find "$CORPUS" -type f -name '*.sl' -printf '%f\n' | sed 's/\.sl$//' >>"$OUT/shadernames.tmp"
    sort -u "$OUT/shadernames.tmp" >"$OUT/shadernames" && rm -f "$OUT/shadernames.tmp"

    find "$CORPUS" -type f \( -iname '*.rib' -o -iname '*.rib.gz' \) -print0 | sort -z |
        { if [ -n "$FILTER" ]; then grep -zE -- "$FILTER"; else cat; fi; } |
        COMPAT_STEP=rib xargs -0 -r -n 1 -P "$JOBS" bash "$0"
fi

LOG="$OUT/compat.log"
count() { cat "$OUT/res/$1"/* 2>/dev/null | cut -f1 | grep -cx "$2"; }
{
    echo "# compat run over $CORPUS ($(date -u +%Y-%m-%dT%H:%MZ))"
    echo "# status <tab> file <tab> first error line (or the image written)"
    for s in crash timeout; do
        echo "== shaders: $s"; cat "$OUT"/res/sl/* 2>/dev/null | awk -F'\t' -v s=$s '$1 == s'
        echo "== scenes: $s"; cat "$OUT"/res/rib/* 2>/dev/null | awk -F'\t' -v s=$s '$1 == s'
    done
    for s in fail skip-rsl2 skip-header skip-noshader; do
        echo "== shaders: $s"; cat "$OUT"/res/sl/* 2>/dev/null | awk -F'\t' -v s=$s '$1 == s'
    done
    for s in fail noshader noimage; do
        echo "== scenes: $s"; cat "$OUT"/res/rib/* 2>/dev/null | awk -F'\t' -v s=$s '$1 == s'
    done
    echo "== scenes: absent (a file they name is not in the corpus: they render nowhere as they are)"
    cat "$OUT"/res/rib/* 2>/dev/null | awk -F'\t' '$1 == "absent"'
    echo "== scenes: template (not RIB but input for another tool)"
    cat "$OUT"/res/rib/* 2>/dev/null | awk -F'\t' '$1 == "template"'
    for s in archive ok; do
        echo "== scenes: $s"; cat "$OUT"/res/rib/* 2>/dev/null | awk -F'\t' -v s=$s '$1 == s'
    done
    echo "== scenes rendered that skipped requests rendrib does not know: scene <tab> requests"
    cat "$OUT"/res/skip/* 2>/dev/null
    echo "== scenes shipped with an image: scene <tab> image"
    cat "$OUT"/res/pair/* 2>/dev/null
    echo "== corpus files written during a scene's run (the corpus must stay untouched): scene <tab> file"
    cat "$OUT"/res/wrote/* 2>/dev/null
} >"$LOG"
nsl_ok=$(count sl ok)
nsl=$(cat "$OUT"/res/sl/* 2>/dev/null | cut -f1 | grep -cvE '^skip-')
nrib_ok=$(count rib ok)
nrib=$(cat "$OUT"/res/rib/* 2>/dev/null | cut -f1 | grep -cvx archive)
nabsent=$(count rib absent) ntemplate=$(count rib template)
echo "left out: $(count sl skip-rsl2) RSL 2.0 class shaders, $(count sl skip-header) with absent headers," \
     "$(count sl skip-noshader) without a shader; $(count rib archive) RIB archives (no WorldBegin)"
echo "scenes that render nowhere as stored: $nabsent naming a file the corpus lacks, $ntemplate templates (not RIB)"
echo "rendered but skipping unknown requests (objects may be missing): $(ls "$OUT/res/skip" | wc -l)"
[ -n "$(ls "$OUT/res/wrote")" ] && echo "corpus files written during runs: $(cat "$OUT"/res/wrote/* | cut -f2 | sort -u | wc -l) (listed in $LOG)"
if command -v "${OIIOTOOL:-oiiotool}" >/dev/null; then
    bash "$(dirname "$0")/compat_rmse.sh" "$OUT"
else
    echo "rmse: not measured (no oiiotool)"
fi
echo "crashes: $(( $(count sl crash) + $(count rib crash) )), timeouts: $(( $(count sl timeout) + $(count rib timeout) ))" \
     "(listed in $LOG)"
echo "compat: shaders $nsl_ok/$nsl compiled, scenes $nrib_ok/$nrib rendered with all their own shaders;" \
     "$nrib_ok/$((nrib - nabsent - ntemplate)) of the scenes whose files are all present"

#!/bin/sh
# farm.sh: render a RIB file's frames on a Slurm cluster, each frame cut
# into tiles: one sbatch job array of a task per frame and tile (rendrib
# --frames F --tile I/N), then per frame a merge job that waits for its
# tiles (afterany) and joins them (rendrib --merge-tiles) into the images
# one process would have written, bit for bit. A merge job whose tiles did
# not all render says which failed, writes nothing and fails.
#
#   farm.sh [--tiles N] [--frames A-B] [--threads T] [--dir DIR]
#           [--rendrib PATH] [--keep-tiles] [--submit [--wait]]
#           [--sbatch "ARGS"] scene.rib
#
# The job scripts go into DIR (default farm.NAME for scene NAME.rib), the
# logs into DIR/logs, each task's state into DIR/status. The images land
# where the RIB's Display names put them, from the folder farm.sh runs in
# (the jobs start there; it must be visible to every node). Without
# --submit the scripts are written and the sbatch commands printed; with
# it they are submitted and the job ids printed; --wait then waits for the
# merges and exits 1 unless every frame was written. --threads sets the
# threads (and the CPUs Slurm gives) of each task, 1 by default; --sbatch
# passes more options to every sbatch (a partition, an account, ...); the
# tiles are removed once merged unless --keep-tiles.
set -u
tiles=1 frames= threads=1 dir= rendrib= keep=0 submit=0 wait=0 extra= scene=
die() { echo "farm.sh: error: $*" >&2; exit 1; }
need() { [ $# -ge 2 ] || die "'$1' needs a value"; }
while [ $# -gt 0 ]; do
    case $1 in
    --tiles) need "$@"; tiles=$2; shift ;;
    --frames) need "$@"; frames=$2; shift ;;
    --threads) need "$@"; threads=$2; shift ;;
    --dir) need "$@"; dir=$2; shift ;;
    --rendrib) need "$@"; rendrib=$2; shift ;;
    --sbatch) need "$@"; extra=$2; shift ;;
    --keep-tiles) keep=1 ;;
    --submit) submit=1 ;;
    --wait) wait=1 ;;
    -h|--help) sed -n '2,/^set -u/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) die "unknown option '$1'" ;;
    *) [ -z "$scene" ] || die "one RIB file only ('$scene' and '$1')"; scene=$1 ;;
    esac
    shift
done
[ -n "$scene" ] || die "no RIB file (farm.sh --help)"
[ -f "$scene" ] || die "'$scene': no such file"
case $tiles in ''|*[!0-9]*|0) die "--tiles $tiles: give a whole number from 1" ;; esac
case $threads in ''|*[!0-9]*|0) die "--threads $threads: give a whole number from 1" ;; esac
[ $wait = 0 ] || [ $submit = 1 ] || die "--wait needs --submit"
here=$(pwd)
abs() { case $1 in /*) echo "$1" ;; *) echo "$here/$1" ;; esac; }
scene=$(abs "$scene")
if [ -z "$rendrib" ]; then
    rendrib=$(dirname "$0")/../bin/rendrib
    [ -x "$rendrib" ] || rendrib=$(command -v rendrib) || die "no rendrib: give --rendrib PATH"
fi
rendrib=$(abs "$rendrib")
name=$(basename "$scene" .rib)
dir=$(abs "${dir:-farm.$name}")
mkdir -p "$dir/logs" "$dir/status" || die "cannot make '$dir'"

# the frames and their images, as rendrib lists them
sel=${frames:+--frames $frames}
# shellcheck disable=SC2086
"$rendrib" --outputs $sel "$scene" >"$dir/outputs" 2>"$dir/outputs.err" || {
    cat "$dir/outputs.err" >&2; die "rendrib cannot list the images of '$scene'"; }
flist=$(cut -f1 "$dir/outputs" | awk '!seen[$0]++' | tr '\n' ' ')
[ -n "$flist" ] || die "'$scene' renders no image${frames:+ in frames $frames}"
case " $flist" in
*" - "*) [ "$flist" = "- " ] || die "'$scene' has worlds outside FrameBegin among its frames"
         flist=whole ;;
esac
flist=${flist% }
nframes=$(echo $flist | wc -w)
ntasks=$((nframes * tiles))

# the tile task: task k renders tile k % N + 1 of frame number k / N
cat >"$dir/tiles.sbatch" <<EOF
#!/bin/sh
#SBATCH --job-name=$name-tiles
#SBATCH --array=0-$((ntasks - 1))
#SBATCH --cpus-per-task=$threads
#SBATCH --chdir=$here
#SBATCH --output=$dir/logs/tile-%a.log
set -u
k=\$SLURM_ARRAY_TASK_ID
frame=\$(echo $flist | cut -d' ' -f\$((k / $tiles + 1)))
tile=\$((k % $tiles + 1))
sel="--frames \$frame"
[ "\$frame" = whole ] && sel=
part=
[ $tiles = 1 ] || part="--tile \$tile/$tiles"
state=$dir/status/\$frame.\$tile
rm -f "\$state"
echo "task \$k (job \${SLURM_ARRAY_JOB_ID}_\$k on \$(hostname)): frame \$frame, tile \$tile of $tiles"
# shellcheck disable=SC2086
"$rendrib" -t $threads \$sel \$part "$scene"
rc=\$?
if [ \$rc = 0 ]; then echo ok >"\$state"; else echo "failed (exit \$rc)" >"\$state"; fi
exit \$rc
EOF

# the merge of one frame (number $1, the $2-th of the list, from 0)
cat >"$dir/merge.sbatch" <<EOF
#!/bin/sh
#SBATCH --job-name=$name-merge
#SBATCH --cpus-per-task=1
#SBATCH --chdir=$here
#SBATCH --output=$dir/logs/merge-%j.log
set -u
frame=\$1 first=\$((\$2 * $tiles))
state=$dir/status/\$frame.merged
rm -f "\$state"
bad=
i=1
while [ \$i -le $tiles ]; do
    s=\$(cat "$dir/status/\$frame.\$i" 2>/dev/null || echo "did not finish")
    [ "\$s" = ok ] || bad="\$bad tile \$i \$s (log: $dir/logs/tile-\$((first + i - 1)).log);"
    i=\$((i + 1))
done
if [ -n "\$bad" ]; then
    echo "farm: frame \$frame: not merged, nothing written:\$bad" >&2
    echo "failed:\$bad" >"\$state"
    exit 1
fi
images=\$(awk -F '\t' -v f="\$frame" '(\$1 == f || (f == "whole" && \$1 == "-")) { print \$2 }' "$dir/outputs")
if [ $tiles -gt 1 ]; then
    # shellcheck disable=SC2086
    "$rendrib" --merge-tiles $tiles $( [ $keep = 1 ] || echo --remove) \$images || {
        echo "failed: rendrib --merge-tiles exited \$?" >"\$state"; exit 1; }
fi
for img in \$images; do echo "frame \$frame: \$img"; done
echo ok >"\$state"
EOF

where() {  # the images of frame $1
    awk -F '\t' -v f="$1" '($1 == f || (f == "whole" && $1 == "-")) { print $2 }' "$dir/outputs" |
        while read -r img; do case $img in /*) echo "    $img" ;; *) echo "    $here/$img" ;; esac; done
}
echo "farm.sh: $scene: $nframes frame$( [ $nframes = 1 ] || echo s) ($flist) x $tiles tile$( [ $tiles = 1 ] || echo s): $ntasks task$( [ $ntasks = 1 ] || echo s)"
echo "  job scripts: $dir/tiles.sbatch, $dir/merge.sbatch; logs: $dir/logs"
if [ $submit = 0 ]; then
    echo "  submit with:"
    echo "    A=\$(sbatch --parsable $extra $dir/tiles.sbatch | cut -d';' -f1)"
    fi=0
    for f in $flist; do
        deps=
        i=0
        while [ $i -lt $tiles ]; do deps="$deps:\${A}_$((fi * tiles + i))"; i=$((i + 1)); done
        echo "    sbatch --dependency=afterany$deps $extra $dir/merge.sbatch $f $fi"
        fi=$((fi + 1))
    done
    for f in $flist; do echo "  frame $f:"; where "$f"; done
    exit 0
fi
command -v sbatch >/dev/null 2>&1 || die "no sbatch: Slurm's client commands are not installed"
# shellcheck disable=SC2086
array=$(sbatch --parsable $extra "$dir/tiles.sbatch") || die "sbatch refused the tile array"
array=${array%%;*}
echo "  tiles: job array $array (tasks 0-$((ntasks - 1)))"
merges=
fi=0
for f in $flist; do
    deps=
    i=0
    while [ $i -lt $tiles ]; do deps="$deps:${array}_$((fi * tiles + i))"; i=$((i + 1)); done
    # shellcheck disable=SC2086
    id=$(sbatch --parsable --dependency=afterany$deps $extra "$dir/merge.sbatch" "$f" $fi) ||
        die "sbatch refused the merge of frame $f"
    id=${id%%;*}
    merges="$merges $id"
    echo "  frame $f: merge job $id (after tasks $((fi * tiles))-$((fi * tiles + tiles - 1))) ->"
    where "$f"
    fi=$((fi + 1))
done
echo "$array$merges" >"$dir/jobs"
[ $wait = 1 ] || exit 0
ids=$(echo "$array$merges" | tr ' ' ',')
while [ -n "$(squeue -h -j "$ids" -o %i 2>/dev/null)" ]; do sleep 1; done
status=0
for f in $flist; do
    s=$(cat "$dir/status/$f.merged" 2>/dev/null || echo "failed: the merge job did not run")
    echo "  frame $f: $s"
    [ "$s" = ok ] || status=1
done
exit $status

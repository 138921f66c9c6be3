# Frames and tiles on a real scheduler: a one-node Slurm cluster started
# here (tools/slurm-local.sh: munged, slurmctld and slurmd with a generated
# configuration, in the scratch folder), tools/farm.sh submits a three-frame
# sequence cut into four tiles each (a job array and a merge job per frame)
# and waits; every merged frame must equal, byte for byte, the frame
# rendered in one process. A scene whose right-hand tiles fail (a shader
# stopped as a runaway loop there) leaves its merge job failed, naming the
# tiles, and no image; a frame range the file does not have is refused
# before anything is submitted. The cluster is stopped at the end, whatever
# happens, and its daemons keep none of the caller's descriptors. Where Slurm cannot run (not installed, not root), every check is
# reported skipped with the reason.
. tests/scripts/lib.inc
expect_checks 10
checks="slurm_cluster_started slurm_frame_1_bit_equal slurm_frame_2_bit_equal
slurm_frame_3_bit_equal slurm_jobs_printed slurm_tiles_removed slurm_failing_tile_reported
slurm_frames_outside slurm_cluster_stopped slurm_daemons_hold_nothing"
C="$TMP/cluster"
trap 'sh tools/slurm-local.sh stop "$C" >/dev/null 2>&1; rm -rf "$TMP"' EXIT
trap 'exit 1' INT TERM
chmod 755 "$TMP"
sh tools/slurm-local.sh start "$C" >"$TMP/start" 2>&1 3>"$TMP/held"
rc=$?
if [ $rc = 2 ]; then
    why=$(sed 's/^slurm-local.sh: //' "$TMP/start")
    for c in $checks; do skip "$c" "$why"; done
    exit 0
fi
if [ $rc != 0 ]; then
    fail slurm_cluster_started "$(cat "$TMP/start")"
    for c in $checks; do [ $c = slurm_cluster_started ] || fail "$c" "no cluster"; done
    exit 0
fi
pass slurm_cluster_started
# a descriptor of the caller (here a file; in a test run, a lock or a pipe)
# is not kept open by the daemons it started
held=
for f in "$C"/run/*.pid; do
    p=$(cat "$f" 2>/dev/null) && ls -l "/proc/$p/fd" 2>/dev/null | grep -q "$TMP/held" && held="$held $(basename "$f" .pid)"
done
[ -z "$held" ] && pass slurm_daemons_hold_nothing || fail slurm_daemons_hold_nothing "still open in:$held"
export SLURM_CONF="$C/slurm.conf"
FARM="$ROOT/tools/farm.sh"

# the sequence: ray-traced occlusion on a moving sphere, three small frames
mkdir "$TMP/one" "$TMP/farm"
{
    printf 'Format 48 36 1\nPixelSamples 2 2\nOption "limits" "bucketsize" [16 16]\n'
    printf 'Display "seq.%%04d.exr" "openexr" "rgba"\nProjection "perspective" "fov" [40]\n'
    for f in 1 2 3; do
        printf 'FrameBegin %d\nTranslate 0.%d 0 5\nWorldBegin\n' $f $((f * 3))
        printf 'Surface "occlusion" "float samples" [8]\n'
        printf 'Polygon "P" [-9 -1 -9  -9 -1 9  9 -1 9  9 -1 -9]\nSphere 1 -1 1 360\n'
        printf 'WorldEnd\nFrameEnd\n'
    done
} >"$TMP/seq.rib"
(cd "$TMP/one" && "$RENDRIB" "$TMP/seq.rib" 2>"$TMP/err") || echo "one-process render failed: $(cat "$TMP/err")"
(cd "$TMP/farm" && sh "$FARM" --tiles 4 --rendrib "$RENDRIB" --submit --wait "$TMP/seq.rib" \
    >"$TMP/farm.out" 2>&1)
frc=$?
for f in 1 2 3; do
    if [ $frc = 0 ] && cmp "$TMP/farm/seq.000$f.exr" "$TMP/one/seq.000$f.exr"; then
        pass slurm_frame_${f}_bit_equal
    else
        fail slurm_frame_${f}_bit_equal "farm.sh exit $frc" "$(cat "$TMP/farm.out")" \
            "$(cat "$TMP/farm/farm.seq/logs/"*.log 2>/dev/null | tail -20)"
    fi
done
grep -q "tiles: job array [0-9]* (tasks 0-11)" "$TMP/farm.out" &&
    [ "$(grep -c "merge job [0-9]* (after tasks" "$TMP/farm.out")" = 3 ] &&
    grep -q "^    $TMP/farm/seq.0002.exr\$" "$TMP/farm.out" && pass slurm_jobs_printed ||
    fail slurm_jobs_printed "$(cat "$TMP/farm.out")"
[ $frc = 0 ] && [ -z "$(ls "$TMP/farm" | grep tile)" ] && pass slurm_tiles_removed ||
    fail slurm_tiles_removed "$(ls "$TMP/farm")"

# the tiles right of NDC x 0.8 (2 and 4 of 4) fail: the merge job says so
mkdir "$TMP/bad"
cat >"$TMP/bad/edge.sl" <<'SL'
surface edge() { float x = 0; if (xcomp(transform("NDC", P)) > 0.8) { while (x >= 0) x += 1; } Ci = Cs; Oi = 1; }
SL
(cd "$TMP/bad" && "$SLC" edge.sl) || echo "slc failed"
cat >"$TMP/bad/bad.rib" <<'RIB'
Format 64 48 1
PixelSamples 1 1
Option "limits" "runaway" [20000]
Option "searchpath" "shader" [".:@"]
Display "bad.exr" "openexr" "rgba"
FrameBegin 1
Translate 0 0 5
WorldBegin
Surface "edge"
Polygon "P" [-9 -9 0  -9 9 0  9 9 0  9 -9 0]
WorldEnd
FrameEnd
RIB
if (cd "$TMP/bad" && sh "$FARM" --tiles 4 --rendrib "$RENDRIB" --submit --wait bad.rib \
        >"$TMP/bad.out" 2>&1); then
    fail slurm_failing_tile_reported "farm.sh --wait exited 0" "$(cat "$TMP/bad.out")"
else
    merge=$(sed -n 's/.*frame 1: merge job \([0-9]*\) .*/\1/p' "$TMP/bad.out")
    log="$TMP/bad/farm.bad/logs/merge-$merge.log"
    state=$(scontrol show job "$merge" 2>/dev/null | grep -o 'JobState=[A-Z]*')
    grep -q "farm: frame 1: not merged, nothing written: tile 2 failed (exit 1) (log: .*/tile-1.log); tile 4 failed (exit 1) (log: .*/tile-3.log);" "$log" &&
        grep -q "frame 1: failed: tile 2 failed" "$TMP/bad.out" && [ ! -e "$TMP/bad/bad.exr" ] &&
        [ "$state" = JobState=FAILED ] && grep -q "runaway loop" "$TMP/bad/farm.bad/logs/tile-1.log" &&
        pass slurm_failing_tile_reported ||
        fail slurm_failing_tile_reported "$state" "$(cat "$TMP/bad.out" "$log")"
fi

# frames the file does not have: refused, nothing submitted
before=$(squeue -h -o %i | wc -l)
if (cd "$TMP/farm" && sh "$FARM" --tiles 2 --frames 7-9 --rendrib "$RENDRIB" --submit "$TMP/seq.rib" \
        >"$TMP/out" 2>&1); then
    fail slurm_frames_outside "exit 0" "$(cat "$TMP/out")"
else
    grep -q "error: --frames 7-9: frames 7-9 are not in the file (its frames: 1-3)" "$TMP/out" &&
        ! grep -q "job array" "$TMP/out" && [ "$(squeue -h -o %i | wc -l)" = "$before" ] &&
        pass slurm_frames_outside || fail slurm_frames_outside "$(cat "$TMP/out")"
fi

pids=$(cat "$C/run/"*.pid 2>/dev/null)
sh tools/slurm-local.sh stop "$C"
left=
for p in $pids; do kill -0 "$p" 2>/dev/null && left="$left $p"; done
[ -n "$pids" ] && [ -z "$left" ] && pass slurm_cluster_stopped ||
    fail slurm_cluster_stopped "still running:$left (pids: $pids)"

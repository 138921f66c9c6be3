#!/bin/sh
# farm_ao.sh: examples/ao at 1280x960 (its two frames, the occlusion and the
# bent-normal pass) rendered by one process with every core, against 4 tiles
# a frame on a one-node Slurm cluster (tools/slurm-local.sh, started in a
# scratch folder and stopped at the end; as root), one thread a task; then the
# scheduler's own cost: an array of empty tasks and one empty job. Prints the
# wall and CPU seconds (user + system of every rendrib, merges included),
# checks that the merged frames are the one-process frames byte for byte,
# and the seconds per empty job. Run from the top of the tree after make:
#   sh bench/farm_ao.sh [WIDTH HEIGHT]
set -u
W=${1:-1280} H=${2:-960}
ROOT=$(pwd)
RENDRIB=$ROOT/bin/rendrib
T=$(mktemp -d)
chmod 755 "$T"
trap 'sh "$ROOT/tools/slurm-local.sh" stop "$T/cluster" >/dev/null 2>&1; rm -rf "$T"' EXIT
sed "s/^  Format 320 240 1/  Format $W $H 1/" examples/ao/ao.rib >"$T/ao.rib"
grep -q "Format $W $H" "$T/ao.rib" || { echo "farm_ao.sh: examples/ao/ao.rib has no 'Format 320 240 1'" >&2; exit 1; }
# a rendrib that adds its elapsed, user and system seconds to cpu.txt
cat >"$T/timed" <<EOF
#!/bin/sh
exec /usr/bin/time -a -o "$T/cpu.txt" -f "%e %U %S" "$RENDRIB" "\$@"
EOF
chmod 755 "$T/timed"
sum() { awk '{ e += $1; c += $2 + $3 } END { printf "%.1f", c }' "$1"; }
echo "CPU: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"

mkdir "$T/one" "$T/farm"
t0=$(date +%s.%N)
(cd "$T/one" && "$T/timed" "$T/ao.rib" 2>/dev/null) || { echo "farm_ao.sh: the render failed" >&2; exit 1; }
t1=$(date +%s.%N)
one_cpu=$(sum "$T/cpu.txt")
printf 'one process (%s threads): wall %.1f s, CPU %s s\n' "$(nproc)" "$(echo "$t1 - $t0" | bc)" "$one_cpu"

sh tools/slurm-local.sh start "$T/cluster" >"$T/start" || { cat "$T/start"; exit 1; }
export SLURM_CONF="$T/cluster/slurm.conf"
rm -f "$T/cpu.txt"
t0=$(date +%s.%N)
(cd "$T/farm" && sh "$ROOT/tools/farm.sh" --tiles 4 --rendrib "$T/timed" --submit --wait "$T/ao.rib" >"$T/farm.out" 2>&1) ||
    { cat "$T/farm.out"; exit 1; }
t1=$(date +%s.%N)
printf '4 tiles x 2 frames on the cluster (1 thread a task, %s at once): wall %.1f s (submission to the last merge), CPU %s s\n' \
    "$(nproc)" "$(echo "$t1 - $t0" | bc)" "$(sum "$T/cpu.txt")"
for f in ao.exr ao.png ao_bent.exr ao_bent.png; do
    case $f in
    *.exr) cmp -s "$T/farm/$f" "$T/one/$f" || { echo "farm_ao.sh: $f differs from the one-process image" >&2; exit 1; } ;;
    *) idiff -fail 0 -failpercent 0 "$T/farm/$f" "$T/one/$f" >/dev/null || { echo "farm_ao.sh: $f differs" >&2; exit 1; } ;;
    esac
done
echo "merged images equal the one-process images (EXR byte for byte, PNG pixel for pixel)"

# the scheduler alone: 40 empty tasks, then one empty job, submission to end
printf '#!/bin/sh\n#SBATCH --output=/dev/null\n#SBATCH --cpus-per-task=1\ntrue\n' >"$T/empty.sbatch"
n=40
t0=$(date +%s.%N)
a=$(sbatch --parsable --array=1-$n "$T/empty.sbatch")
while [ -n "$(squeue -h -j "${a%%;*}" -o %i)" ]; do sleep 0.1; done
t1=$(date +%s.%N)
t2=$(date +%s.%N)
b=$(sbatch --parsable "$T/empty.sbatch")
while [ -n "$(squeue -h -j "${b%%;*}" -o %i)" ]; do sleep 0.1; done
t3=$(date +%s.%N)
printf 'scheduler: %d empty array tasks in %.1f s (%.2f s a task on each of %s CPUs); one empty job %.2f s from sbatch to its end\n' \
    $n "$(echo "$t1 - $t0" | bc)" "$(echo "($t1 - $t0) * $(nproc) / $n" | bc -l)" "$(nproc)" "$(echo "$t3 - $t2" | bc)"

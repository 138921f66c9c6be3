# environment(map, R, "blur", b) is the map convolved with a smooth lobe
# about R whose diameter is b times the map's width (360 degrees; b = 1
# the whole map, as PRMan's blur is a fraction of the map): (1 - u)^2,
# u = (1 - cos a) / (1 - cos r), r = pi b. On a map black but for a disc
# 1.5 degrees in radius about +x, blurred 0.1 (r = 18 degrees): half way
# out the lookup is (1 - u)^2 = 0.56 of the peak (the disc's own width
# makes it 0.55) in every azimuth alike, and past 1.4 r it is nothing (a
# MIP lookup's coarse texel spreads it evenly over 20 degrees and beyond).
# Over a sweep of the blur from 0.05 to 0.45 (in even ratios) 5 degrees
# from the disc, the lookup changes in steps of at most 2% of its range,
# none more than twice its neighbours (no jump); a constant map stays constant at every blur (the lobe is
# normalised, at the poles too); blur 0 is the unblurred lookup.
. tests/scripts/lib.inc
expect_checks 5
SLSHADE="$ROOT/$BIN/slshade"
cd "$TMP" || exit 1
cat > eqspot.sl <<'SL'
surface eqspot(float k = 0;) {
    float phi = 2 * PI * s - PI, theta = PI * t;
    vector d = vector(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
    Ci = k > 0 ? k : (d . vector(1, 0, 0) > cos(radians(1.5)) ? 1000 : 0);
    Oi = 1;
}
SL
cat > ring.sl <<'SL'
/* lookups a degrees from +x, at azimuth 2 pi s; blur b, or a sweep of
 * the blur from 0.05 to `sweep` along s (a sweep at azimuth 0) */
surface ring(string envMap = ""; float b = 0.1; float a = 9; float sweep = 0; float plain = 0;)
{
    float ar = radians(a), az = sweep > 0 ? 0 : 2 * PI * s;
    vector d = vector(cos(ar), sin(ar) * cos(az), sin(ar) * sin(az));
    if (sweep > 0)
        Ci = color environment(envMap, d, "blur", 0.05 * pow(sweep / 0.05, s));
    else if (plain != 0)
        Ci = color environment(envMap, d);
    else
        Ci = color environment(envMap, d, "blur", b);
    Oi = 1;
}
SL
"$SLC" eqspot.sl ring.sl 2>err || fail compile "$(cat err)"
"$SLSHADE" -g 512 256 -o Ci spot.exr eqspot.slo 2>>err
"$SLSHADE" -g 64 32 -param k 0.7 -o Ci const.exr eqspot.slo 2>>err
vals() { "$SLSHADE" "$@" ring.slo 2>>err | awk '{ print $5 }'; }
peak=$(vals -g 1 1 -p Ci -param a 0 -param envMap spot.exr)
half=$(vals -g 8 1 -p Ci -param a 9 -param envMap spot.exr | tr '\n' ' ')
ok=$(echo "$peak $half" | awk '{ mn = 1e30; mx = 0; for (i = 2; i <= NF; i++) { mn = $i < mn ? $i : mn; mx = $i > mx ? $i : mx }
    print (NF == 9 && mn / $1 > 0.5 && mx / $1 < 0.62 && mx / mn < 1.03) ? 1 : 0 }')
[ "$ok" = 1 ] && pass envblur_lobe_half_way || fail envblur_lobe_half_way "peak $peak, 9 degrees out: $half" "$(cat err)"
far=$(vals -g 8 1 -p Ci -param a 25.2 -param envMap spot.exr | tr '\n' ' ')
ok=$(echo "$far" | awk '{ for (i = 1; i <= NF; i++) if ($i != 0) bad = 1; print (NF == 8 && !bad) ? 1 : 0 }')
[ "$ok" = 1 ] && pass envblur_nothing_past_the_lobe || fail envblur_nothing_past_the_lobe "1.4 r out: $far"
steps=$(vals -g 400 1 -p Ci -param a 5 -param sweep 0.45 -param envMap spot.exr | awk '
    { v[NR] = $1; hi = NR == 1 || $1 > hi ? $1 : hi; lo = NR == 1 || $1 < lo ? $1 : lo }
    END { for (i = 2; i <= NR; i++) { d[i] = v[i] - v[i - 1]; d[i] = d[i] < 0 ? -d[i] : d[i]; m = d[i] > m ? d[i] : m }
          for (i = 3; i < NR; i++) { q = d[i] / (d[i - 1] > d[i + 1] ? d[i - 1] : d[i + 1]); j = q > j ? q : j }
          printf "%.5f %.3f %d\n", m / (hi - lo), j, NR }')
ok=$(echo "$steps" | awk '{ print ($3 == 400 && $1 < 0.02 && $2 < 2) ? 1 : 0 }')
[ "$ok" = 1 ] && pass envblur_continuous_in_blur || fail envblur_continuous_in_blur "largest step / range, largest step / its neighbours', points: $steps"
worst=$(for b in 0.05 0.2 0.5 1; do for a in 0 60 90 180; do vals -g 4 1 -p Ci -param a $a -param b $b -param envMap const.exr; done; done |
    awk '{ d = $1 - 0.7; d = d < 0 ? -d : d; m = d > m ? d : m; n++ } END { print n == 64 ? m : 1 }')
ok=$(echo "$worst" | awk '{ print ($1 < 1e-4) ? 1 : 0 }')
[ "$ok" = 1 ] && pass envblur_keeps_a_constant || fail envblur_keeps_a_constant "worst error $worst" "$(cat err)"
a=$(vals -g 8 4 -p Ci -param a 1 -param b 0 -param envMap spot.exr | tr '\n' ' ')
b=$(vals -g 8 4 -p Ci -param a 1 -param plain 1 -param envMap spot.exr | tr '\n' ' ')
[ -n "$a" ] && [ "$a" = "$b" ] && pass envblur_zero_is_unblurred || fail envblur_zero_is_unblurred "blur 0: $a" "none: $b"

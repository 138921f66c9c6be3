# tools/reportcalc.c, the numbers of make report: the irradiance of a
# lat-long map summed over every texel against closed forms (a constant
# map gives its constant; a map of 1 over the upper hemisphere, z > 0,
# and 0 below gives E(n)/pi = (1 + n_z) / 2), within 0.002 (the texels'
# cosine taken at their centres; measured 0.0008), and the RMS
# differences: 0 between an image and itself, the known value between
# two constant images; the largest relative error of one direction, the
# known one of two constant images.
. tests/scripts/lib.inc
expect_checks 4
RC="$ROOT/$BIN/reportcalc"
cd "$TMP" || exit 1
cat > maps.sl <<'SL'
surface maps(float half = 0; float k = 1;) { Ci = k; if (half != 0 && t > 0.5) Ci = 0; Oi = 1; }
SL
"$SLC" maps.sl 2>err || fail compile_maps "$(cat err)"
"$ROOT/$BIN/slshade" -g 64 32 -param k 0.5 -o Ci flat.exr maps.slo &&
"$ROOT/$BIN/slshade" -g 64 32 -param half 1 -o Ci half.exr maps.slo &&
"$ROOT/$BIN/slshade" -g 64 32 -param k 0.25 -o Ci quarter.exr maps.slo 2>>err
"$RC" irradiance flat.exr 8 4 flatE.exr && "$RC" irradiance half.exr 8 4 halfE.exr 2>>err
worst=$(for y in 0 1 2 3; do for x in 0 3; do
    echo "$y $("$IMGTOOL" pixel flatE.exr $x $y) $("$IMGTOOL" pixel halfE.exr $x $y)"; done; done |
    awk '{ nz = cos(3.14159265358979 * ($1 + 0.5) / 4); e1 = $2 - 0.5; e2 = $5 - (1 + nz) / 2
           e1 = e1 < 0 ? -e1 : e1; e2 = e2 < 0 ? -e2 : e2; w = e1 > w ? e1 : w; w = e2 > w ? e2 : w; n++ }
         END { print (n == 8) ? w : 1 }')
ok=$(echo "$worst" | awk '{ print ($1 < 0.002) ? 1 : 0 }')
[ "$ok" = 1 ] && pass reportcalc_irradiance_closed_forms || fail reportcalc_irradiance_closed_forms "worst error $worst" "$(cat err)"
same=$("$RC" latlong-rmse half.exr half.exr)
[ "$same" = "0 0" ] && pass reportcalc_rmse_same || fail reportcalc_rmse_same "$same"
d=$("$RC" rmse flat.exr quarter.exr 0 2); l=$("$RC" latlong-rmse quarter.exr flat.exr)
[ "$d" = 0.25 ] && [ "$l" = "0.25 0.5" ] && pass reportcalc_rmse_known || fail reportcalc_rmse_known "rmse $d, latlong $l"
mx=$("$RC" latlong-max quarter.exr flat.exr); m0=$("$RC" latlong-max half.exr half.exr)
[ "$mx" = 0.5 ] && [ "$m0" = 0 ] && pass reportcalc_latlong_max || fail reportcalc_latlong_max "quarter against flat $mx, half against itself $m0"

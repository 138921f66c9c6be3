# Accuracy against a closed form: a sphere of radius r whose centre is h >= r
# above the ground occludes a ground point at distance d from its centre by
# r^2 h / d^3 of the cosine-weighted hemisphere. Metric and tolerance: see
# "imgtool aosphere" (every pixel within 5 sigma of one shading point's
# Monte-Carlo standard deviation at 256 samples, the image mean within 4
# sigma of the mean).
. tests/scripts/lib.inc
if render ao_sphere.rib; then
    "$IMGTOOL" aosphere "$TMP/ao_sphere.exr" 1 1.5 3 256 --name ao_sphere_closed_form
else
    fail ao_sphere_closed_form "render failed: $(cat "$TMP/err")"
fi

/* Seed for fuzz_slc (fuzz/README.md). */
light spot(float intensity = 1; point from = point "shader" (0, 0, 0);
           point to = point "shader" (0, 0, 1); float coneangle = radians(30))
{
    uniform vector A = normalize(to - from);
    illuminate(from, A, coneangle) {
        float d = L . L;
        Cl = intensity * smoothstep(cos(coneangle), 1, (L . A) / sqrt(d)) / d;
    }
}

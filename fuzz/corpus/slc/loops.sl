/* Seed for fuzz_slc (fuzz/README.md). */
#define STEPS 4
float add(float a; output float b) { b += a; return b; }
surface loops(uniform float n = STEPS; string name = "x"; color tint[2] = {1, 0.5})
{
    float acc = 0, i;
    for (i = 0; i < n; i += 1) {
        if (s > 0.5) { acc += noise(P * i); continue; }
        while (acc < 0.1) { acc = add(0.05, acc); if (t < 0.2) break; }
    }
    varying point q = transform("world", P);
    Ci = mix(tint[0], tint[1], acc) * (xcomp(q) > 0 ? 1 : 0.5);
    Oi = 1;
    printf("%s %f\n", name, acc);
}

/*
 * stucco.sl: a displacement for the peer benchmark: P moved along N by
 * three octaves of noise in shader space (amplitude Km, feature size
 * 1/freq), N recomputed. Both peers compile it as it is.
 */
displacement stucco(float Km = 0.05; float freq = 6;)
{
    point Pshad = transform("shader", P) * freq;
    float amp = 1, mag = 0, o;
    for (o = 0; o < 3; o += 1) {
        mag += amp * (noise(Pshad) - 0.5);
        Pshad *= 2.07;
        amp *= 0.5;
    }
    P += Km * mag * normalize(N);
    N = calculatenormal(P);
}

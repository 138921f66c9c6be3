/*
 * aolisting.sl: Listing 5.3's ambient occlusion (shaders/occlusion.sl) for
 * the peer benchmark: "samples" cosine-weighted rays a point, Ci the
 * fraction that escape, or the bent normal as (bend + 1) / 2. The project
 * and the listing ask each ray with rayhittest (SLRENDER is slc's own
 * macro); Pixie has no rayhittest, so it asks the same ray with a
 * one-sample, zero-angle gather in the same direction.
 */
#define BIG 1e20
surface aolisting(float samples = 16; float doBendNormal = 0;)
{
    normal NN = normalize(N);
    vector up = vector(0, 1, 0);
    float sum = 0;
    float i;
    vector dirsum = 0;
    vector side = up ^ NN;
    for (i = 0; i < samples; i = i + 1) {
        float phi = random() * 2 * PI;
        float theta = acos(sqrt(random()));
        vector dir = rotate(NN, theta, point(0), side);
        dir = rotate(dir, phi, point(0), NN);
        float miss = 0;
#ifdef SLRENDER
        point Ph;
        normal Nh;
        if (rayhittest(P, dir, Ph, Nh) > BIG)
            miss = 1;
#else
        gather("illuminance", P, dir, 0, 1, "maxdist", BIG) {
        } else {
            miss = 1;
        }
#endif
        if (miss > 0) {
            sum = sum + 1;
            dirsum = dirsum + dir;
        }
    }
    sum /= samples;
    dirsum = normalize(dirsum);
    if (doBendNormal != 0)
        Ci = ((color (dirsum - NN)) + 1) / 2;
    else
        Ci = sum;
}

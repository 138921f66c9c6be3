/*
 * bakeocclusion.sl: Listing 5.3's ambient occlusion (shaders/occlusion.sl),
 * baked in texture space (section 5.4.4 of Landis, "Production-Ready Global
 * Illumination": occlusion rendered once per model, reused by every
 * instance in any scene).
 *
 * The loop is the listing's: "samples" cosine-weighted rays around N, the
 * fraction that escape and the mean of their directions. Instead of (only)
 * an image, each shading point hands its (s, t) and
 *   occlFile  the accessibility sum (1: open, 0: every ray blocked)
 *   bentFile  the bent normal's offset from the normal, encoded as
 *             (offset + 1) / 2 as the listing's vector2color does, in
 *             object space, where Listing 5.4 adds it to
 *             normalize(ntransform("object", N)): the map then holds for
 *             every instance of the model, however it is placed
 * to bake() (PRMan 11); bin/bake2tex makes each file a texture that
 * texture(map, s, t) reads back. An empty name bakes nothing. Ci is the
 * accessibility, as the listing's, so the pass can be looked at too.
 * The same two values leave as output variables, occl and bent (encoded
 * likewise), so with no bake file the shader is a screen-space pass of
 * what Listing 5.4 reads through NDC: Display "m.exr" "openexr"
 * "occl,bent" writes the four channels of its map in one image, the
 * occlusion in R (channel 0) and the offset in G, B and A (channels 1-3).
 * When every ray is blocked the bent normal is the normal (offset 0).
 * Only what the bake pass dices is baked: its camera must frame the whole
 * model (an orthographic view of it does; the hider's depth order does
 * not matter, every diced grid is shaded), and bake2tex fills the rest of
 * the texture from the nearest samples.
 */
#define BIG 1e20
color vector2color(vector v) {
    return ((color v) + 1) / 2;
}
surface bakeocclusion (float samples = 16;
                       string occlFile = "";
                       string bentFile = "";
                       output varying float occl = 1;
                       output varying color bent = 0.5;)
{
    normal NN = normalize(N);
    vector up = vector(0,1,0);
    float sum = 0;
    float i;
    vector dirsum = 0;
    vector side = up ^ NN;
    for (i = 0; i < samples; i = i+1) {
        float phi = random()*2*PI;
        float theta = acos(sqrt(random()));
        vector dir = rotate(NN,theta,point(0),side);
        dir = rotate(dir,phi,point(0),NN);
        point Ph;
        normal Nh;
        if (rayhittest(P,dir,Ph,Nh) > BIG) {
            sum = sum + 1;
            dirsum = dirsum + dir;
        }
    }
    sum /= samples;
    if (occlFile != "")
        bake(occlFile, s, t, sum);
    normal Nobj = normalize(ntransform("object", NN));
    vector bend = 0;
    if (length(dirsum) > 0)
        bend = normalize(vtransform("object", dirsum)) - vector Nobj;
    occl = sum;
    bent = vector2color(bend);
    if (bentFile != "")
        bake(bentFile, s, t, bent);
    Ci = sum;
    Oi = 1;
}

/*
 * occlusion.sl: Listing 5.3 of Hayden Landis, "Production-Ready Global
 * Illumination" (SIGGRAPH 2002 course 16), "Entropy Ambient Occlusion example
 * shader", as printed.
 *
 * Changes against the printed listing (the print lost the closing braces):
 *   1. a "}" closes the function vector2color after its return statement;
 *   2. a "}" closes the final else branch after "Ci = sum;";
 *   3. a "}" closes the shader body.
 * Nothing else differs: every other line is the listing's, in its order.
 *
 * What it computes: for each shading point, "samples" cosine-weighted rays
 * over the hemisphere around N (theta = acos(sqrt(xi)) tilts N away from
 * itself about the axis side = up ^ N, then phi spins it about N). Ci is the
 * fraction of rays that escape (the accessibility), or with doBendNormal != 0
 * the bent normal's offset from N encoded as a colour (bend + 1) / 2.
 */
#define BIG 1e20
color vector2color(vector v) {
    return ((color v) + 1) / 2;
}
surface occlusion (float samples = 16;
                   float doBendNormal = 0;)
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
    dirsum = normalize(dirsum);
    if (doBendNormal != 0) {
        vector bend = dirsum - NN;
        Ci = vector2color(bend);
    } else {
        Ci = sum;
    }
}

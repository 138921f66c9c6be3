/*
 * ambocclenv.sl: Listing 5.4 of Hayden Landis, "Production-Ready Global
 * Illumination" (SIGGRAPH 2002 course 16), "how we convert the information
 * stored in the Ambient Occlusion images back into occlusion and 'bent
 * normal' data", as printed, inside a surface shader that lights itself by
 * the Ambient Environment it computes.
 *
 * The map ambOcclMap holds the occlusion (the accessibility, 1 open) in
 * channel 0 and the bent normal's offset from the normal in channels 1-3,
 * encoded (offset + 1) / 2, in object space: the listing adds it to
 * normalize(ntransform("object", N)). shaders/bakeocclusion.sl bakes both
 * that way, and `bake2tex occl.bake bent.bake map.tx` puts them in that
 * layout; with ambOcclST = 1 the map is read at (s, t), as a baked map is
 * (0 reads it at the point's NDC position, as printed, for a screen-space
 * pass of the same four channels: bakeocclusion's output variables,
 * Display "m.exr" "openexr" "occl,bent", examples/ambenv). Listing 5.3 as printed
 * (shaders/occlusion.sl) writes its offset in current space instead, one
 * quantity per image; the pair agree through the bake shader, which runs
 * Listing 5.3's loop unchanged and writes what this listing reads.
 *
 * Changes against the printed listing:
 *   1. declarations: its free names are parameters (ambOcclMap,
 *      ambOcclDensity, envMap, environmentSpace, blurAmount) or locals
 *      declared where first set (Pndc, ambS, ambT, ambOccAmt, R, Cenv);
 *   2. the print error "R = normalize(R):" ends in ';';
 *   3. the listing prints two environment forms one after the other, the
 *      one-direction lookup and the four-direction workaround for blurring
 *      across the map's seam; they are the two branches of
 *      "if (envCorners == 0)". R is declared holding the bent normal, so
 *      the workaround's "R = vtransform("object",environmentSpace,R)"
 *      turns it once, as the first form does, and its "color Cenv =" (a
 *      second declaration) is an assignment;
 *   4. the map reads are skipped when ambOcclMap is "" (the occlusion
 *      then is 1 and the normal unbent) and the environment lookups when
 *      envMap is "" (Cenv is 0), and "if (ambOcclST != 0)" after the NDC
 *      lines reads the map at (s, t);
 *   5. after the listing: Ci = Os Cs (Ka ambOccAmt Cenv + Kd diffuse()),
 *      the fill light attenuated by the occlusion, and Oi = Os.
 * Every other line is the listing's, in its order.
 */
surface ambocclenv(string ambOcclMap = "";
                   uniform float ambOcclDensity = 1; // Amount of the original occlusion you want
                                                     // to mix in (usually 1)
                   string envMap = "";
                   string environmentSpace = "world";
                   float blurAmount = 0.3;
                   float envCorners = 0;
                   float ambOcclST = 0;
                   float Ka = 1; float Kd = 0;)
{
    vector IN = normalize(I);
    normal NN = normalize(N);
    normal bentNormal = normalize( ntransform("object", faceforward(NN,IN)) );
    color ambBendNormColor = 0;
    float ambOccAmt = 1;
    if (ambOcclMap != "") {
        point Pndc = transform("NDC",P);
        float ambS = xcomp(Pndc);
        float ambT = ycomp(Pndc);
        if (ambOcclST != 0) {
            ambS = s;
            ambT = t;
        }
        ambOccAmt = float texture(ambOcclMap[0], ambS, ambT);
        ambOccAmt = mix(1, ambOccAmt, ambOcclDensity);
        ambBendNormColor = color texture(ambOcclMap[1], ambS, ambT);
        /*This line actually reads the "bent normal" channels 1-3 of the map,
         not just channel 1 as it might appear. */
        normal addNormal = -1 + 2 * (normal ambBendNormColor);
        bentNormal = normalize(bentNormal + addNormal);
    }
    vector R = vector bentNormal;
    color Cenv = 0;
    if (envMap == "") {
        Cenv = 0;
    } else if (envCorners == 0) {
        R = vtransform("object",environmentSpace,bentNormal);
        R = normalize(R);
        Cenv = color environment (envMap, R, "blur", blurAmount, "filter", "gaussian");
    } else {
        /* Note: We have come across a problem with the way RenderMan blurs
         * across texture seams. Sometimes this shows up as a pixel wide line
         * that appears in the results of your environment() calls. If you do run
         * into this problem the following is a workaround.
         */
        R = vtransform("object",environmentSpace,R);
        vector R1 = R + Du(R)*du;
        vector R2 = R + Dv(R)*dv;
        vector R3 = R1 + R2 - R;
        Cenv = color environment (envMap, R,R1,R2,R3, "blur", blurAmount,
                                  "filter", "gaussian");
    }

    Oi = Os;
    Ci = Os * Cs * (Ka * ambOccAmt * Cenv + Kd * diffuse(faceforward(NN, IN)));
}

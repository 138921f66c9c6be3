/*
 * refloctl.sl: Listing 5.2 of Hayden Landis, "Production-Ready Global
 * Illumination" (SIGGRAPH 2002 course 16), "Example of an Entropy shader
 * that produces a reflection occlusion image", as printed.
 *
 * Changes against the printed listing (print errors):
 *   1. "0i = 0s:" reads "Oi = Os;" (the letter O was printed as a zero, and
 *      the statement ended with a colon);
 *   2. "Ci = (1-occ)*0i;" reads "Ci = (1-occ)*Oi;" (the same letter).
 * Nothing else differs.
 *
 * What it computes: environment("reflection", R, ...) traces rflBlurSamples
 * rays in a cone about the mirror direction (half-angle rflBlurPercent% of a
 * right angle) and returns the fraction that hit the scene; Ci is the
 * unoccluded fraction, so the pass is white where reflections see the
 * environment and black where other objects block them. Rays that reach
 * this shader from other rays (raylevel() > 0) just return Oi.
 */
#include "entropy.h"
surface reflOccl_srf (float rflBlurPercent = 0.00;
                      float rflBlurSamples = 4.00;)
{
    Oi = Os;
    if (raylevel() > 0) {
        Ci = Oi;
    } else {
        float rflBlur = rflBlurPercent/100;
        normal NN = normalize(N);
        vector IN = normalize(I);
        vector R = reflect(IN,NN);
        float occ = environment ("reflection", R, "blur", rflBlur,
                                 "samples", rflBlurSamples);
        Ci = (1-occ)*Oi;
    }
}

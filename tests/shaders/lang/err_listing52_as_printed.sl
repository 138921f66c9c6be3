// Listing 5.2 (refloctl.sl) exactly as printed in the chapter: every slip is
// reported, each with its fix, and nothing else.
// expect error: 12:5 invalid number '0i'; did you mean 'Oi'?
// expect error: 12:10 invalid number '0s'; did you mean 'Os'?
// expect error: 12:12 expected ';' before ':'
// expect error: 22:22 invalid number '0i'; did you mean 'Oi'?
// expect error count: 4
#include "entropy.h"
surface reflOccl_srf (float rflBlurPercent = 0.00;
                      float rflBlurSamples = 4.00;)
{
    0i = 0s:
    if (raylevel() > 0) {
        Ci = Oi;
    } else {
        float rflBlur = rflBlurPercent/100;
        normal NN = normalize(N);
        vector IN = normalize(I);
        vector R = reflect(IN,NN);
        float occ = environment ("reflection", R, "blur", rflBlur,
                                 "samples", rflBlurSamples);
        Ci = (1-occ)*0i;
    }
}

/* The file is named after nothing: slc names its output after the shader. */
#ifndef BLUR
#define BLUR 0.5
#endif
surface reflOccl_srf(float rflBlurPercent = BLUR; float rflBlurSamples = 4;)
{
    Oi = Os;
#ifdef TINT
    Ci = color(rflBlurPercent, rflBlurSamples, 0) * Oi;
#else
    Ci = (rflBlurPercent + rflBlurSamples) * Oi;
#endif
}

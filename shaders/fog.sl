/* fog.sl: the RenderMan Interface's standard fog volume shader. Light
 * travelling the length of I through the medium fades exponentially
 * towards the background colour: d = 1 - exp(-|I| / distance) is the part
 * of the colour the fog replaces, and the fog becomes opaque in the same
 * measure. */
volume fog(float distance = 1; color background = 0;)
{
    float d = 1 - exp(-length(I) / distance);
    Ci = mix(Ci, background, d);
    Oi = mix(Oi, color(1, 1, 1), d);
}

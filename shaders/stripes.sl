/* stripes.sl: a pattern surface of stripes across s. `frequency` stripes
 * per unit of s, each `width` (0..1) of its period wide, in stripecolor
 * over Cs; unlit, as constant is. The edges are antialiased with
 * smoothstep over `fuzz` of a period, so they ramp instead of stepping. */
surface stripes(float frequency = 10; float width = 0.5; float fuzz = 0.05;
                color stripecolor = color(1, 0, 0);)
{
    float ss = mod(s * frequency, 1);
    float inside = smoothstep(1 - width - fuzz, 1 - width, ss) - smoothstep(1 - fuzz, 1, ss);
    Oi = Os;
    Ci = Os * mix(Cs, stripecolor, inside);
}

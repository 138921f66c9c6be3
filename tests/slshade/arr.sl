/* Array parameters: defaults, and values set from outside (slshade, RIB). */
surface arr(float w[3] = {1, 2, 3}; color c[2] = {color(1, 0, 0), color(0, 1, 0)};)
{
    Ci = color(w[0] + w[1] * 10 + w[2] * 100, comp(c[1], 1), comp(c[0], 0));
}

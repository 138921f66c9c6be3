/* Writes where each point lands: NDC x, y in red and green, and the
 * point's world-space y in blue (tests/scripts/space.sh). */
surface ndc()
{
    point p = transform("NDC", P);
    point w = transform("world", P);
    Ci = color(xcomp(p), ycomp(p), ycomp(w));
    Oi = 1;
}

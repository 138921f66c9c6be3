/* rotate about a null axis on every point: one warning for the grid. */
surface warn()
{
    Ci = color rotate(point(1, 2, 3), 1, point(0), point(0));
}

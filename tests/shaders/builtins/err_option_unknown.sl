// A builtin's optional "name", value parameters are checked against its row
// of the builtin table when compiling: an unknown name is a located error
// that lists the names the builtin knows.
// expect error: 7:35 'occlusion' has no parameter "bogus" (it knows maxdist, coneangle, bias, distribution, maxerror, maxpixeldist)
surface err_option_unknown()
{
    float o = occlusion(P, N, 16, "bogus", 1);
    Ci = o;
}

// Listing 5.2 as printed: zero for the letter O, a colon for a semicolon.
// expect error: 8:5 invalid number '0i'; did you mean 'Oi'?
// expect error: 8:10 invalid number '0s'; did you mean 'Os'?
// expect error: 8:12 expected ';' before ':'
// expect error count: 3
surface err_listing52_0i(float rflBlurPercent = 0.00;)
{
    0i = 0s:
    Ci = Oi * rflBlurPercent;
}

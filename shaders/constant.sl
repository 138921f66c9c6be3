/* constant.sl: the standard constant surface: the object's colour and
 * opacity, unlit. */
surface constant()
{
    Oi = Os;
    Ci = Os * Cs;
}

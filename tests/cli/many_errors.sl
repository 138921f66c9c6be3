/* 25 mistakes: 20 are shown, the rest counted. */
surface many()
{
    Ci = nosuch0 * 2 + Cs;
    Ci = nosuch1 * 2 + Cs;
    Ci = nosuch2 * 2 + Cs;
    Ci = nosuch3 * 2 + Cs;
    Ci = nosuch4 * 2 + Cs;
    Ci = nosuch5 * 2 + Cs;
    Ci = nosuch6 * 2 + Cs;
    Ci = nosuch7 * 2 + Cs;
    Ci = nosuch8 * 2 + Cs;
    Ci = nosuch9 * 2 + Cs;
    Ci = nosuch10 * 2 + Cs;
    Ci = nosuch11 * 2 + Cs;
    Ci = nosuch12 * 2 + Cs;
    Ci = nosuch13 * 2 + Cs;
    Ci = nosuch14 * 2 + Cs;
    Ci = nosuch15 * 2 + Cs;
    Ci = nosuch16 * 2 + Cs;
    Ci = nosuch17 * 2 + Cs;
    Ci = nosuch18 * 2 + Cs;
    Ci = nosuch19 * 2 + Cs;
    Ci = nosuch20 * 2 + Cs;
    Ci = nosuch21 * 2 + Cs;
    Ci = nosuch22 * 2 + Cs;
    Ci = nosuch23 * 2 + Cs;
    Ci = nosuch24 * 2 + Cs;
}

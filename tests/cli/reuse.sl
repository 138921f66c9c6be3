/* Straight-line temporaries: at -O2 a few registers serve them all. */
surface reuse()
{
    float c = 0;
    c = c + (u * 2 + v * 3) * (u - v * 1);
    c = c + (u * 3 + v * 3) * (u - v * 2);
    c = c + (u * 4 + v * 3) * (u - v * 3);
    c = c + (u * 5 + v * 3) * (u - v * 4);
    c = c + (u * 6 + v * 3) * (u - v * 5);
    c = c + (u * 7 + v * 3) * (u - v * 6);
    c = c + (u * 8 + v * 3) * (u - v * 7);
    c = c + (u * 9 + v * 3) * (u - v * 8);
    c = c + (u * 10 + v * 3) * (u - v * 9);
    c = c + (u * 11 + v * 3) * (u - v * 10);
    c = c + (u * 12 + v * 3) * (u - v * 11);
    c = c + (u * 13 + v * 3) * (u - v * 12);
    Ci = c;
}

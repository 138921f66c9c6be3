// expect error: 5:14 unknown identifier 'Nn'
surface err_unknown_ident()
{
    normal a = 0;
    Ci = a + Nn;
}

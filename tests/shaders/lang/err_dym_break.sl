// A misspelt break, seen as an identifier.
// expect error: 7:9 unknown identifier 'brek'; did you mean 'break'?
surface err_dym_break()
{
    float i;
    for (i = 0; i < 3; i += 1)
        brek;
    Ci = i;
}

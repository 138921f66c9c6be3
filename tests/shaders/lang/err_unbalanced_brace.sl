// A missing '}' at the end of the file names the '{' it should close.
// expect error: 6:1 expected '}' to match '{' at 4:1 before end of file
surface err_unbalanced_brace()
{
    Ci = 1;

// An unclosed parenthesis names its opener.
// expect error: 5:16 expected ')' to match '(' at 5:10 before ';'
surface err_unbalanced_paren()
{
    Ci = (u + 1;
}

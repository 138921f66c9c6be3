// A misspelt loop keyword; the statement is skipped, the next is checked.
// expect error: 6:5 unknown keyword 'whiel'; did you mean 'while'?
// expect error: 7:5 unknown keyword 'fi'; did you mean 'if'?
surface err_dym_while()
{
    whiel (u < 2) { Ci = 1; }
    fi (u > 1) { Ci = 0; }
}
// expect error count: 2

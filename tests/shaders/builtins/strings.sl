// concat, format and match on uniform strings.
// expect: ab-cd
// expect: x=1.5 n=3 s=word
// expect: 1 0 1 0
// expect: [a b c] 4
surface strings()
{
    string s = concat("ab", "-", "cd");
    printf("%s\n", s);
    printf("%s\n", format("x=%g n=%d s=%s", 1.5, 3, "word"));
    printf("%g %g %g %g\n", match("^a.c$", "abc"), match("b{2}", "abc"), match("[0-9]+", "x42"),
           match("", "") - 1);
    string t = format("[%s]", concat("a ", "b ", "c"));
    printf("%s %g\n", t, match(t, t) + 3);
}

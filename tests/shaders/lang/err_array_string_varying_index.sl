// Strings are uniform, so a string array takes only a uniform index.
// expect error: 6:25 the index of string array 'names' varies across points (strings must be uniform)
surface err_array_string_varying_index()
{
    string names[2] = {"a", "b"};
    printf("%s\n", names[u * 2]);
}

// An array of strings with a uniform index.
// expect: beta
// expect: gamma
surface array_string()
{
    string names[3] = {"alpha", "beta", "gamma"};
    float i = 1;
    printf("%s\n", names[i]);
    names[0] = names[2];
    printf("%s\n", names[0]);
}

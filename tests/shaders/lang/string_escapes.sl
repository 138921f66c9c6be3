// Escapes in string literals.
// expect: quote["] backslash[\] octal[A]
surface string_escapes()
{
    printf("quote[\"] backslash[\\] octal[\101]\n");
}

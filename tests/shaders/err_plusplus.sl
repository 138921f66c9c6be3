// expect error: 5:6 '++' is not part of the shading language
surface err_plusplus()
{
    float i = 0;
    i++;
}

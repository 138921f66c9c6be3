// environment() of a texture map is not supported yet: 0, one warning.
// grid: 4
// expect warning: 7 only the ray-traced
// expect: 0
surface environment_texture_warns()
{
    float e = environment("sky.tx", vector(0, 0, 1));
    if (u == 0)
        printf("%g\n", e);
}

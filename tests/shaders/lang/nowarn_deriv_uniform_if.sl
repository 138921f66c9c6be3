// Derivatives under a uniform condition or loop: no warning.
// grid: 3
surface nowarn_deriv_uniform_if(float on = 1)
{
    float i, d = 0;
    if (on > 0)
        d = Du(u);
    for (i = 0; i < 2; i += 1)
        d += Dv(u);
    Ci = d;
}

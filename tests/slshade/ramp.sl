/* A ramp for tests/scripts/slshade.sh: Ci = tint * (u, v, 0) * gain. */
surface ramp(float gain = 1; color tint = 1;)
{
    Ci = tint * color(u, v, 0) * gain;
    Oi = 1;
}

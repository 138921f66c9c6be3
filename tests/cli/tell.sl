/* Parameters of every kind sltell reports. */
surface tell_me(float Kd = 0.5;
                uniform color tint = color(1, 0.5, 0.25);
                string map = "a\"b";
                varying float ramp = u;
                point p0 = point(1, 2, -3);
                vector down = -1;
                float twice = 2 * 3;
                float Ks = Kd;
                float weights[3] = {1, 2.5, -3};
                string names[2] = {"x", "y"};
                output varying color layers[2] = {0, color(1, 0, 0)};
                output varying float aov = 0;)
{
    aov = ramp * Ks + twice + weights[1];
    layers[1] = Ci;
    if (names[0] == names[1])
        aov = 1;
    if (map == "")
        aov = 0;
    Ci = tint * Kd * comp(p0, 0) * xcomp(down);
}

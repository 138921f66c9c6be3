/* matte.sl: a matte-like surface for scenes without lights. The standard
 * matte is Ka*ambient() + Kd*diffuse(N); until light shaders exist this one
 * lights the surface from the eye: Ka is a constant ambient term and the
 * diffuse term is the cosine between the normal and the view direction. */
surface matte(float Ka = 0.2; float Kd = 0.8;)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * Cs * (Ka + Kd * max(0, Nf . V));
}

// Each illuminance statement runs the lights at its own position, as a
// volume shader marching along the ray needs (Aqsis invalidates its light
// cache at every illuminance): a point light at the eye gives 1/d^2 at
// P = (0,0,1), 1/4 at 2P and 1 at P again, and a narrow spot along z lights
// P and not a point beside it.
// expect: near 1.0000 far 0.2500 again 1.0000 in-cone 1 beside 0
light pt(string __category = "pt";) { illuminate(point "shader" (0, 0, 0)) Cl = 1 / (L . L); }
light spot(string __category = "spot";)
{
    illuminate(point "shader" (0, 0, 0), vector "shader" (0, 0, 1), 0.1) Cl = 1;
}

surface lit()
{
    float near = 0, far = 0, again = 0, in = 0, beside = 0;
    illuminance("pt", P) near += comp(Cl, 0);
    illuminance("pt", P * 2) far += comp(Cl, 0);
    illuminance("pt", P) again += comp(Cl, 0);
    illuminance("spot", P) in += comp(Cl, 0);
    illuminance("spot", P + vector(3, 0, 0)) beside += comp(Cl, 0);
    printf("near %.4f far %.4f again %.4f in-cone %g beside %g\n", near, far, again, in, beside);
}

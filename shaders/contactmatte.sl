/*
 * contactmatte.sl: the standard matte with a contact-shadow pass applied
 * (Landis, "Production-Ready Global Illumination", section 5.4.6, Figure
 * 5.13). The pass is an ambient-occlusion render (Listing 5.3,
 * shaders/occlusion.sl) of the surfaces that receive the shadow, with the
 * objects that cast it hidden from the camera and seen by rays
 * (Attribute "visibility" "camera" [0]): what it shows is only the
 * darkening those objects bring where they touch or come near, even
 * behind them. The beauty render reads it at each point's NDC position,
 * as the pass was rendered with the same camera:
 *     Ci = Os Cs contact (Ka ambient() + Kd diffuse(Nf))
 * contact = mix(1, pass, contactDensity) (1 without a contactMap), so no
 * ray is cast for it; the casters, visible again, are rendered over it.
 */
surface contactmatte(float Ka = 1; float Kd = 1;
                     string contactMap = ""; float contactDensity = 1;)
{
    normal Nf = faceforward(normalize(N), I);
    float contact = 1;
    if (contactMap != "") {
        point Pndc = transform("NDC", P);
        contact = mix(1, float texture(contactMap[0], xcomp(Pndc), ycomp(Pndc)), contactDensity);
    }
    Oi = Os;
    Ci = Os * Cs * contact * (Ka * ambient() + Kd * diffuse(Nf));
}

/* envlookup.sl: section 5.4.3's two environment lookups (Figure 5.7):
 * along the reflection vector, R = reflect(IN, NN), as a reflection
 * environment does, or (useNormal != 0) along the surface normal,
 * R = normalize(faceforward(NN, I)), the direction of the greatest
 * diffuse contribution; "blur" widens the lookup (0.3: the chapter's
 * 30%, standing in for the diffuse light of the map). The normal is faced
 * towards the eye first, so the reflection of a one-sided ground plane
 * points up whichever way its polygon winds. R is turned from current
 * space into environmentSpace, where the map's axes lie. */
surface envlookup(string envMap = "";
                  string environmentSpace = "world";
                  float useNormal = 0;
                  float blur = 0;)
{
    vector IN = normalize(I);
    normal NN = faceforward(normalize(N), IN);
    vector R = reflect(IN, NN);
    if (useNormal != 0)
        R = normalize(faceforward(NN, I));
    R = normalize(vtransform(environmentSpace, R));
    Ci = 0;
    if (envMap != "")
        Ci = color environment(envMap, R, "blur", blur, "filter", "gaussian");
    Oi = 1;
}

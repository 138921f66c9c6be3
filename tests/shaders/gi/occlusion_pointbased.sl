// PRMan's point-based occlusion (its "filename", "microbufres", ... over a
// baked point cloud) compiles with one warning per call and runs the
// ray-traced form: its rays reach the plane 1 away along +z, with 32 of
// them where samples is 0 (the point-based form ignores it); a variable
// name of a point-based parameter is skipped without a warning too.
// expect compile warning: 12:35 'occlusion' parameter "filename" is not honoured: the ray-traced form of 'occlusion' is used (32 rays where samples is below 1)
// expect compile warning: 13:36 'occlusion' parameter "pointbased" is not honoured
// expect: 1 0.5 2
surface occ(string mb = "microbufres")
{
    normal up = normal(0, 0, 1);
    float a = occlusion(P, up, 0, "filename", "box.ptc", "microbufres", 10, "maxsolidangle", 0.03);
    float b = occlusion(P, -up, 4, "pointbased", 1, "hitsides", "both", "clamp", 1, "sortbleeding", 1,
                        "coordsystem", "world", "coneangle", 1.5);
    float d = occlusion(P, up, 0, mb, 10);
    printf("%g %g %g\n", a, b + 0.5, d + 1);
}

// bake3d (PRMan's point-cloud baking, as Aqsis's point-based examples call
// it) compiles and runs with one warning: no point cloud is written, and it
// returns 0, PRMan's value for a failed call.
// grid: 2
// expect warning: 11 bake3d: point clouds are not written here; nothing is baked to 'box.ptc' (returns 0)
// expect: 0
// expect: 0
surface bake_points()
{
    normal Nn = normalize(N);
    float ok = bake3d("box.ptc", "", P, Nn, "_area", area(P), "_radiosity", Cs, "interpolate", 1);
    printf("%g\n", ok);
}

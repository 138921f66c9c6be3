// Aqsis's occlusion(map, P, N, samples, ...) from a set of shadow maps is
// ray traced (the map is not read; a warning says so): toward the plane
// 1 away along +z every ray hits, away from it none does. Its "samples"
// parameter is the number of rays (the argument is 0, as Aqsis's occlusion
// lights pass it), 32 where that is below 1 too; "blur" is accepted with a
// compile warning.
// grid: 3
// expect compile warning: 16:74 'occlusion' parameter "blur" is not honoured
// expect warning: 16 the form that reads shadow maps (Aqsis's) is ray traced here; 'occl.sm' is not read
// expect: 1
// expect: 0
// expect: 1
surface occ()
{
    normal n = u > 0.25 && u < 0.75 ? normal(0, 0, -1) : normal(0, 0, 1);
    float a = occlusion("occl.sm", P, n, 0, "samples", u > 0.75 ? 0 : 8, "blur", 0.01, "bias", 0.01);
    printf("%g\n", a);
}

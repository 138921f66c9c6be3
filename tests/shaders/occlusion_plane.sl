// The listing's sampling loop, restated with a printf: the test host's
// scene is the plane z = 2 in front of P = (u, 0, 1). With N = (0,0,-1)
// (away from the plane) every ray escapes: accessibility 1, and the bent
// normal leans along N. With N flipped towards the plane every ray hits it:
// accessibility 0, and normalize() of the zero sum is the zero vector.
// grid: 2
// expect: 1 1
// expect: 1 1
// expect: 0 0
// expect: 0 0
#define BIG 1e20
float accessibility(normal NN; output vector dirsum) {
    vector up = vector(0,1,0);
    float sum = 0;
    float i;
    vector side = up ^ NN;
    dirsum = 0;
    for (i = 0; i < 32; i = i+1) {
        float phi = random()*2*PI;
        float theta = acos(sqrt(random()));
        vector dir = rotate(NN,theta,point(0),side);
        dir = rotate(dir,phi,point(0),NN);
        point Ph;
        normal Nh;
        if (rayhittest(P,dir,Ph,Nh) > BIG) {
            sum = sum + 1;
            dirsum = dirsum + dir;
        }
    }
    dirsum = normalize(dirsum);
    return sum / 32;
}
surface occlusion_plane()
{
    vector d;
    normal NN = normalize(N);
    float a = accessibility(NN, d);
    printf("%g %g\n", a, d . NN > 0.8);
    a = accessibility(-NN, d);
    printf("%g %g\n", a, length(d));
}

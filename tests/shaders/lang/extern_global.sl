// extern of a global inside a function, as real shader libraries write it.
// grid: 2
// expect: 0
// expect: 1
float px()
{
    extern point P;
    return xcomp(P);
}
surface extern_global() { printf("%g\n", px()); }

// gather with its else branch parses; it is not supported yet.
// expect error: 6:5 'gather' is not supported yet (the VM has no light loop)
surface err_gather_unsupported()
{
    float hits = 0;
    gather ("illuminance", P, N, PI / 2, 8) {
        hits += 1;
    } else {
        hits -= 1;
    }
    Ci = hits;
}

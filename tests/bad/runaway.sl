/* A shader that never finishes: the VM must stop it with a located error. */
surface runaway()
{
    float x = 0;
    while (1) {
        x += 1;
    }
    Ci = x;
}

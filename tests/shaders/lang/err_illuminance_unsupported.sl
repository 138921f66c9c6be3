// illuminance parses, and its body is checked, but the VM has no light loop yet.
// expect error: 6:5 'illuminance' is not supported yet (the VM has no light loop)
// expect error: 7:20 unknown identifier 'nonesuch'
surface err_illuminance_unsupported()
{
    illuminance (P, N, PI / 2) {
        Ci += Cl * nonesuch;
    }
}
// expect error count: 2

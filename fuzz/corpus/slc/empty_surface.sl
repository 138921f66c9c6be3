/* Seed for fuzz_slc (fuzz/README.md). */
surface s(){}

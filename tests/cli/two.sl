/* Two shaders in one file: each goes to its own .slo. */
surface first_srf() { Ci = 1; }
surface second_srf() { Ci = 0; }

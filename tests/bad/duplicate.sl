surface a() { Ci = 1; }
surface a() { Ci = 0; }

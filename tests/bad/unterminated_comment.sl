/* never closed
surface s() {}

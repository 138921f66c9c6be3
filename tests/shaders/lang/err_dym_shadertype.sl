// A misspelt shader type.
// expect error: 3:1 expected a function or shader definition before 'surfce'; did you mean 'surface'?
surfce err_dym_shadertype() { Ci = 1; }

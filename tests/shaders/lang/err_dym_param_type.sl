// A misspelt type in a parameter list.
// expect error: 3:28 expected a type before 'flot'; did you mean 'float'?
surface err_dym_param_type(flot Kd = 1) { Ci = Kd; }

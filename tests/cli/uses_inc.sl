#include "cli_inc.h"
surface uses_inc() { Ci = CLI_GREY; }

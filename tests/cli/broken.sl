surface broken() { Ci = nosuch; }

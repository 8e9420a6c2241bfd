const char *r = R"d(raw ) " still raw )" not yet )d";
const char *u = u8R"x(
<<<
)x";
const char *open = R"zz(never closed

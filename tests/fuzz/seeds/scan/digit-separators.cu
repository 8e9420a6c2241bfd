int n = 1'000'000;
int m = 0x1'F;
char q = '"';
void g() { }

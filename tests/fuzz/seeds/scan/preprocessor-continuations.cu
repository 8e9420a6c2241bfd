#define LONG_MACRO(a) \
  do { /* comment \
  continues */ a; } \
  while (0)
// line comment with continuation \
still comment { ( [
void h(void) { }
#include "a.h" /* x
y */ int z;
  #  include <b.h>

#ifndef K_H
#define K_H
void k(float *x, int n);
#endif

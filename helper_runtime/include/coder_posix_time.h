/* coder_posix_time.h (gc2cl host emulation): the clock MATLAB Coder's tic/toc and pause call in
   lib/exe targets. MATLAB ships the real header, exports do not; generated code calls
   coderInitTimeFunctions(&freq) once, then coderTimeClockGettimeMonotonic(&t, freq). Seconds and
   nanoseconds as doubles; 0 = success. Both the translation and verify's reference use this one. */
#ifndef GC2CL_CODER_POSIX_TIME_H
#define GC2CL_CODER_POSIX_TIME_H

#include <time.h>

typedef struct {
  double tv_sec;
  double tv_nsec;
} coderTimespec;

static inline int coderInitTimeFunctions(double* freq) {
  *freq = 1.0e9; /* the clock below counts nanoseconds */
  return 0;
}

static inline int coderTimeClockGettimeMonotonic(coderTimespec* t, double freq) {
  struct timespec now;
  (void)freq;
  if (clock_gettime(CLOCK_MONOTONIC, &now) != 0) return -1;
  t->tv_sec = (double)now.tv_sec;
  t->tv_nsec = (double)now.tv_nsec;
  return 0;
}

static inline int coderTimeSleep(const coderTimespec* t) {
  struct timespec d;
  d.tv_sec = (time_t)t->tv_sec;
  d.tv_nsec = (long)t->tv_nsec;
  return nanosleep(&d, NULL);
}

#endif /* GC2CL_CODER_POSIX_TIME_H */

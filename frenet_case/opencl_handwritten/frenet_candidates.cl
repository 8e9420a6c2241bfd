// The hand-written OpenCL port of the FOT planner: one fused kernel, one work-item per candidate
// (frenet_spec.md §2.5). Same operation order as the baseline; a work-item stops at its first
// failed check, as the sequential code does. The only output is the cost, +inf for an infeasible
// candidate (a feasible cost is always finite), so one read per cycle returns mask and costs.
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#ifdef FRENET_FP_CONTRACT_OFF
#pragma OPENCL FP_CONTRACT OFF
#endif

#define N_KNOTS 13
#define N_SEG 12
#define N_OBS 8
#define MAX_SAMPLES 26

// PoCL 3.1's double atan2 costs ~4 ms of a 4,000-candidate cycle on this CPU (measured by
// replacing it), more than the whole sequential baseline spends in glibc. These are the fdlibm
// 5.3 algorithms (error < 1 ulp, like glibc): atan/atan2 in full, sin/cos through their kernels
// on |x| <= pi/4 (reference headings stay near 0), the builtins elsewhere.
// FRENET_BUILTIN_MATH selects the OpenCL builtins instead.
#ifndef FRENET_BUILTIN_MATH
#define FRENET_ATAN2 fd_atan2
#define FRENET_SIN fd_sin
#define FRENET_COS fd_cos

static int fd_high_word(double x) { return (int)(as_ulong(x) >> 32); }

static double fd_atan(double x)
{
  const double atanhi[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                            9.82793723247329054082e-01, 1.57079632679489655800e+00};
  const double atanlo[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                            1.39033110312309984516e-17, 6.12323399573676603587e-17};
  const int hx = fd_high_word(x);
  const int ix = hx & 0x7fffffff;
  int id;
  if (ix >= 0x44100000) {  // |x| >= 2^66, or NaN
    if (isnan(x)) return x + x;
    return hx > 0 ? atanhi[3] + atanlo[3] : -atanhi[3] - atanlo[3];
  }
  if (ix < 0x3fdc0000) {  // |x| < 0.4375
    if (ix < 0x3e400000) return x;  // |x| < 2^-27
    id = -1;
  } else {
    x = fabs(x);
    if (ix < 0x3ff30000) {    // |x| < 1.1875
      if (ix < 0x3fe60000) {  // 7/16 <= |x| < 11/16
        id = 0;
        x = (2.0 * x - 1.0) / (2.0 + x);
      } else {  // 11/16 <= |x| < 19/16
        id = 1;
        x = (x - 1.0) / (x + 1.0);
      }
    } else {
      if (ix < 0x40038000) {  // |x| < 2.4375
        id = 2;
        x = (x - 1.5) / (1.0 + 1.5 * x);
      } else {  // 2.4375 <= |x| < 2^66
        id = 3;
        x = -1.0 / x;
      }
    }
  }
  const double z = x * x;
  const double w = z * z;
  const double s1 = z * (3.33333333333329318027e-01 +
                         w * (1.42857142725034663711e-01 +
                              w * (9.09088713343650656196e-02 +
                                   w * (6.66107313738753120669e-02 +
                                        w * (4.97687799461593236017e-02 +
                                             w * 1.62858201153657823623e-02)))));
  const double s2 = w * (-1.99999999998764832476e-01 +
                         w * (-1.11111104054623557880e-01 +
                              w * (-7.69187620504482999495e-02 +
                                   w * (-5.83357013379057348645e-02 +
                                        w * -3.65315727442169155270e-02))));
  if (id < 0) return x - x * (s1 + s2);
  const double r = atanhi[id] - ((x * (s1 + s2) - atanlo[id]) - x);
  return hx < 0 ? -r : r;
}

static double fd_atan2(double y, double x)
{
  const double pi = 3.1415926535897931160e+00;
  const double pi_o_2 = 1.5707963267948965580e+00;
  const double pi_lo = 1.2246467991473531772e-16;
  if (isnan(x) || isnan(y)) return x + y;
  if (x == 1.0) return fd_atan(y);
  const int hx = fd_high_word(x);
  const int hy = fd_high_word(y);
  const int ix = hx & 0x7fffffff;
  const int iy = hy & 0x7fffffff;
  const int m = ((hy >> 31) & 1) | ((hx >> 30) & 2);  // 2*sign(x) + sign(y)
  if (y == 0.0) {
    if (m <= 1) return y;
    return m == 2 ? pi : -pi;
  }
  if (x == 0.0) return hy < 0 ? -pi_o_2 : pi_o_2;
  if (isinf(x) || isinf(y)) return atan2(y, x);  // rare: leave to the builtin
  const int k = (iy - ix) >> 20;
  double z;
  if (k > 60) {
    z = pi_o_2 + 0.5 * pi_lo;
  } else if (hx < 0 && k < -60) {
    z = 0.0;
  } else {
    z = fd_atan(fabs(y / x));
  }
  switch (m) {
    case 0: return z;
    case 1: return -z;
    case 2: return pi - (z - pi_lo);
    default: return (z - pi_lo) - pi;
  }
}

static double fd_sin(double x)
{
  if (!(fabs(x) <= 0.78539816339744827900)) return sin(x);
  if (fabs(x) < 7.450580596923828125e-9) return x;  // 2^-27
  const double z = x * x;
  const double v = z * x;
  const double r = 8.33333333332248946124e-03 +
                   z * (-1.98412698298579493134e-04 +
                        z * (2.75573137070700676789e-06 +
                             z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)));
  return x + v * (-1.66666666666666324348e-01 + z * r);
}

static double fd_cos(double x)
{
  if (!(fabs(x) <= 0.78539816339744827900)) return cos(x);
  const int ix = fd_high_word(x) & 0x7fffffff;
  if (ix < 0x3e400000) return 1.0;  // |x| < 2^-27
  const double z = x * x;
  const double r = z * (4.16666666666666019037e-02 +
                        z * (-1.38888888888741095749e-03 +
                             z * (2.48015872894767294178e-05 +
                                  z * (-2.75573143513906633035e-07 +
                                       z * (2.08757232129817482790e-09 +
                                            z * -1.13596475577881948265e-11)))));
  if (ix < 0x3fd33333) return 1.0 - (0.5 * z - z * r);  // |x| < 0.3
  const double qx = ix > 0x3fe90000 ? 0.28125 : as_double((ulong)(uint)(ix - 0x00200000) << 32);
  const double hz = 0.5 * z - qx;
  const double a = 1.0 - qx;
  return a - (hz - z * r);
}
#else
#define FRENET_ATAN2 atan2
#define FRENET_SIN sin
#define FRENET_COS cos
#endif

__kernel void frenet_candidates(
    const double s0, const double v0, const double a0, const double d0, const double dd0,
    const double ddd0, const double d_min, const double v_ref, const double v_max,
    const double a_max, const double k_max, const double k_j, const double k_t,
    const double k_d, const double k_lat, const double k_lon, const int n_cand,
    __global const double* restrict knots, __global const double* restrict coef,
    __global const double* restrict obstacles, __global double* restrict cost)
{
  const int c = (int)get_global_id(0);
  if (c >= n_cand) return;

  const int i_d = c / 100;
  const int i_t = c / 10 - i_d * 10;
  const int i_v = c - c / 10 * 10;
  const double D = d_min + 0.25 * (double)i_d;
  const double T = (double)(i_t + 16) * 0.25;
  const double V = v_ref + (double)(i_v - 5);
  const int N = i_t + 17;

  const double a2 = ddd0 / 2.0;
  const double T2 = T * T;
  const double T3 = T2 * T;
  const double h = D - ((d0 + dd0 * T) + a2 * T2);
  const double h1 = -(dd0 + 2.0 * a2 * T);
  const double h2 = -2.0 * a2;
  const double a3 = ((10.0 * h - 4.0 * h1 * T) + 0.5 * h2 * T2) / T3;
  const double a4 = ((-15.0 * h + 7.0 * h1 * T) - h2 * T2) / (T3 * T);
  const double a5 = ((6.0 * h - 3.0 * h1 * T) + 0.5 * h2 * T2) / (T3 * T * T);
  const double b2 = a0 / 2.0;
  const double g1 = (V - v0) - 2.0 * b2 * T;
  const double g2 = -2.0 * b2;
  const double b3 = g1 / T2 - g2 / (3.0 * T);
  const double b4 = -g1 / (2.0 * T3) + g2 / (4.0 * T2);
  const double s_end = knots[N_KNOTS - 1];

  // Pass 1, kinematics only (cheap polynomials): speed, acceleration, off-path, jerk sums. Only a
  // candidate that passes goes on to the transcendental Cartesian pass, so candidates that fail a
  // kinematic limit never call atan2. Same checks, same booleans as one pass.
  double S[MAX_SAMPLES];
  double Dl[MAX_SAMPLES];
  double jp = 0.0;
  double js = 0.0;
  double d_last = 0.0;
  double sd_last = 0.0;
  int ok = 1;
  for (int n = 0; n < N; ++n) {
    const double t = (double)n * 0.25;
    const double d = d0 + t * (dd0 + t * (a2 + t * (a3 + t * (a4 + t * a5))));
    const double d3 = 6.0 * a3 + t * (24.0 * a4 + t * (60.0 * a5));
    const double s = s0 + t * (v0 + t * (b2 + t * (b3 + t * b4)));
    const double sd = v0 + t * (2.0 * b2 + t * (3.0 * b3 + t * (4.0 * b4)));
    const double sdd = 2.0 * b2 + t * (6.0 * b3 + t * (12.0 * b4));
    const double s3 = 6.0 * b3 + t * (24.0 * b4);
    jp += d3 * d3;
    js += s3 * s3;
    d_last = d;
    sd_last = sd;
    S[n] = s;
    Dl[n] = d;
    if (sd > v_max || fabs(sdd) > a_max || s > s_end) {
      ok = 0;
      break;
    }
  }

  // Pass 2, Cartesian samples and collisions.
  double X[MAX_SAMPLES];
  double Y[MAX_SAMPLES];
  for (int n = 0; n < N && ok; ++n) {
    const double s = S[n];
    const double d = Dl[n];
    // Bisect right, minus one, clamped to the 12 segments.
    int lo = 0;
    int hi = N_KNOTS;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (s < knots[mid]) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    int m = lo - 1;
    m = m < 0 ? 0 : m;
    m = m > N_SEG - 1 ? N_SEG - 1 : m;
    const double u = s - knots[m];
    const double xr = coef[m] + u * (coef[m + 12] + u * (coef[m + 24] + u * coef[m + 36]));
    const double yr = coef[m + 48] + u * (coef[m + 60] + u * (coef[m + 72] + u * coef[m + 84]));
    const double dx = coef[m + 12] + u * (2.0 * coef[m + 24] + u * (3.0 * coef[m + 36]));
    const double dy = coef[m + 60] + u * (2.0 * coef[m + 72] + u * (3.0 * coef[m + 84]));
    const double psi = FRENET_ATAN2(dy, dx);
    const double x = xr - d * FRENET_SIN(psi);
    const double y = yr + d * FRENET_COS(psi);
    X[n] = x;
    Y[n] = y;
    // obstacles: 8 x, 8 y, 8 squared thresholds (r + R_ROBOT)^2
    for (int o = 0; o < N_OBS; ++o) {
      const double ex = x - obstacles[o];
      const double ey = y - obstacles[o + 8];
      if (ex * ex + ey * ey <= obstacles[o + 16]) ok = 0;
    }
  }

  if (ok) {
    // kappa_k = wrap(theta_{k+1} - theta_k) / ds_k for k <= N-2, theta_{N-1} = theta_{N-2}.
    double theta_prev = FRENET_ATAN2(Y[1] - Y[0], X[1] - X[0]);
    double ds_prev = hypot(X[1] - X[0], Y[1] - Y[0]);
    for (int n = 1; n <= N - 1 && ok; ++n) {
      double theta = theta_prev;
      double ds = ds_prev;
      if (n <= N - 2) {
        const double ex = X[n + 1] - X[n];
        const double ey = Y[n + 1] - Y[n];
        theta = FRENET_ATAN2(ey, ex);
        ds = hypot(ex, ey);
      }
      double dth = theta - theta_prev;
      while (dth > 3.1415926535897931) dth -= 6.2831853071795862;
      while (dth <= -3.1415926535897931) dth += 6.2831853071795862;
      if (fabs(dth / ds_prev) > k_max) ok = 0;
      theta_prev = theta;
      ds_prev = ds;
    }
  }

  cost[c] = ok ? k_lat * ((k_j * jp + k_t * T) + k_d * (d_last * d_last)) +
                     k_lon * ((k_j * js + k_t * T) + k_d * ((v_ref - sd_last) * (v_ref - sd_last)))
               : INFINITY;
}

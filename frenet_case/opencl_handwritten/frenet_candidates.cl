// The hand-written OpenCL port of the FOT planner: one fused kernel, one work-item per candidate
// (frenet_spec.md §2.5). Same operation order as the baseline; a work-item stops at its first
// failed check, as the sequential code does (its cost is then +inf and unused).
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#ifdef FRENET_FP_CONTRACT_OFF
#pragma OPENCL FP_CONTRACT OFF
#endif

#define N_KNOTS 13
#define N_SEG 12
#define N_OBS 8
#define MAX_SAMPLES 26

__kernel void frenet_candidates(
    const double s0, const double v0, const double a0, const double d0, const double dd0,
    const double ddd0, const double d_min, const double v_ref, const double v_max,
    const double a_max, const double k_max, const double k_j, const double k_t,
    const double k_d, const double k_lat, const double k_lon, const int n_cand,
    __global const double* restrict knots, __global const double* restrict coef,
    __global const double* restrict obstacles, __global double* restrict cost,
    __global uchar* restrict feasible)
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

  double X[MAX_SAMPLES];
  double Y[MAX_SAMPLES];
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
    if (sd > v_max || fabs(sdd) > a_max || s > s_end) {
      ok = 0;
      break;
    }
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
    const double psi = atan2(dy, dx);
    const double x = xr - d * sin(psi);
    const double y = yr + d * cos(psi);
    X[n] = x;
    Y[n] = y;
    // obstacles: 8 x, 8 y, 8 squared thresholds (r + R_ROBOT)^2
    for (int o = 0; o < N_OBS; ++o) {
      const double ex = x - obstacles[o];
      const double ey = y - obstacles[o + 8];
      if (ex * ex + ey * ey <= obstacles[o + 16]) ok = 0;
    }
    if (!ok) break;
  }

  if (ok) {
    // kappa_k = wrap(theta_{k+1} - theta_k) / ds_k for k <= N-2, theta_{N-1} = theta_{N-2}.
    double theta_prev = atan2(Y[1] - Y[0], X[1] - X[0]);
    double ds_prev = hypot(X[1] - X[0], Y[1] - Y[0]);
    for (int n = 1; n <= N - 1 && ok; ++n) {
      double theta = theta_prev;
      double ds = ds_prev;
      if (n <= N - 2) {
        const double ex = X[n + 1] - X[n];
        const double ey = Y[n + 1] - Y[n];
        theta = atan2(ey, ex);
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

  feasible[c] = (uchar)ok;
  cost[c] = ok ? k_lat * ((k_j * jp + k_t * T) + k_d * (d_last * d_last)) +
                     k_lon * ((k_j * js + k_t * T) + k_d * ((v_ref - sd_last) * (v_ref - sd_last)))
               : INFINITY;
}

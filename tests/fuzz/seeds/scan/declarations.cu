extern "C" {
static __inline__ __device__ double rt_d(double u0, const double *p[4], unsigned int &r)
{ return u0; }
}
typedef struct { int a[3]; } S;
struct T { S s; };
__constant__ float c_tab[16];
static __device__ int d_g;
__global__ __launch_bounds__(256, 1) void k(const real_T x[1000000], emxArray_real_T *y) { }
template <typename T> void t(std::vector<std::map<int, T>> v);
void (*fp)(int) = 0;
int (*arr)[8];
void k2(void);
static void k3() __attribute__((unused));

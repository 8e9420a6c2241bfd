void f() {
{{{{((((
}
)))) ]]] }}}}
__global__ void
__device__ int g(int a, ...

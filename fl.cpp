#include <chrono>
#include <cstdio>
#include <immintrin.h>
__attribute__((target("avx2,fma"))) int main(){ __m256 a=_mm256_set1_ps(1.0001f), b[8]; for(int i=0;i<8;++i) b[i]=_mm256_set1_ps(0.5f+i);
auto t0=std::chrono::steady_clock::now();
for (long i=0;i<200000000L;++i){ for(int k=0;k<8;++k) b[k]=_mm256_fmadd_ps(b[k],a,a); }
auto t1=std::chrono::steady_clock::now(); float s=0; for(int k=0;k<8;++k) s+=b[k][0]; printf("%.3f s %f\n", std::chrono::duration<double>(t1-t0).count(), s); }

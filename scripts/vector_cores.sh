#!/usr/bin/env bash
# Do the machine's first two cores share their vector units (SMT siblings on the
# host)? Times a loop of twelve independent AVX-512 (else AVX2) multiply-add chains
# pinned to core 0 and core 1, alone and both at once; if the times at once are
# about those alone, the two cores' arithmetic is their own (docs/speed.md).
# Usage: bash scripts/vector_cores.sh [iterations, default 200000000]
set -euo pipefail
n=${1:-200000000}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat > "$dir/chains.c" <<'C'
#include <immintrin.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#if defined(__AVX512F__)
typedef __m512d vec;
#define SET1 _mm512_set1_pd
#define ADD _mm512_add_pd
#define MUL _mm512_mul_pd
#define SUM(a) _mm512_reduce_add_pd(a)
#else
typedef __m256d vec;
#define SET1 _mm256_set1_pd
#define ADD _mm256_add_pd
#define MUL _mm256_mul_pd
static double SUM(__m256d a) { double t[4]; _mm256_storeu_pd(t, a); return t[0] + t[1] + t[2] + t[3]; }
#endif
int main(int argc, char** argv) {
    const long n = atol(argv[1]);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    vec a[12];
    for (int k = 0; k < 12; ++k) a[k] = SET1(1.0 + k * 1e-9);
    const vec m = SET1(0.9999999), c = SET1(1e-7);
    for (long i = 0; i < n; ++i)
        for (int k = 0; k < 12; ++k) a[k] = ADD(MUL(a[k], m), c);
    double out = 0;
    for (int k = 0; k < 12; ++k) out += SUM(a[k]);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    printf("%.3f s (%g)\n", (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec), out);
}
C
gcc -O2 -march=native -o "$dir/chains" "$dir/chains.c"
echo "core 0 alone: $(taskset -c 0 "$dir/chains" "$n")"
echo "core 1 alone: $(taskset -c 1 "$dir/chains" "$n")"
taskset -c 0 "$dir/chains" "$n" > "$dir/a" &
taskset -c 1 "$dir/chains" "$n" > "$dir/b"
wait
echo "both at once: core 0 $(cat "$dir/a"), core 1 $(cat "$dir/b")"

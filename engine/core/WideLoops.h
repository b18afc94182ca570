// Function multi-versioning for the few loops that run over batches of floats: on x86-64 Linux the
// marked function is compiled twice, for AVX2 and the baseline, and the loader picks the one the
// CPU runs (GCC and Clang target_clones). AVX2 without FMA keeps every rounding the same.
#pragma once

#if defined(__x86_64__) && defined(__linux__) && (defined(__GNUC__) || defined(__clang__))
#define TESSERA_WIDE_LOOPS __attribute__((target_clones("avx2", "default")))
#else
#define TESSERA_WIDE_LOOPS
#endif

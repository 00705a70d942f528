/* simd.h — GDR_SIMD_CLONES: a hot loop's function compiled three times, for AVX-512, AVX2 and
 * baseline x86-64 (SSE2), the processor's best chosen once when the program loads (GCC's
 * target_clones). The optimised build targets baseline x86-64, whose vectors hold two doubles;
 * the clones hold eight or four. Each clone does the same operations on each element in the
 * same order: the library is compiled as ISO C11, where GCC contracts no multiply-add into a
 * fused one (-ffp-contract=off), and a loop whose order would change (a floating-point
 * reduction) is not vectorised without -ffast-math; so the results are bit-identical whichever
 * clone runs. Elsewhere (other compilers or processors) the macro is empty. */
#ifndef GIRDER_CORE_SIMD_H
#define GIRDER_CORE_SIMD_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define GDR_SIMD_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define GDR_SIMD_CLONES
#endif

#endif

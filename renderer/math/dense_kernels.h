#pragma once
// DenseKernels: the large dense steps of RotationPower (n×n products, the symmetric eigensolver,
// an LU determinant) compiled a second time for CPUs with AVX2 and FMA, where Eigen's kernels
// run four doubles a step with fused multiply-adds instead of SSE2's two (a 640×640 product:
// 23.7 ms at x86-64's baseline, 9.2 ms with -mavx2 -mfma).
//
// The library is built for baseline x86-64, so that it runs on any x86-64 CPU. The AVX2 copy is
// one translation unit (dense_kernels_avx2.cpp, built with -mavx2 -mfma, never in a unity batch)
// that includes Eigen with its namespace renamed by the preprocessor: its template instances have
// names of their own, so the linker cannot mix them with the baseline's (a plain -mavx2 file
// would share every inline Eigen function with the baseline files, and the linker keeps one copy
// of each, either one). The interface is plain column-major arrays and function pointers.
//
// dense_kernels() is chosen once: the AVX2 copy if the build has it, the CPU has AVX2 and FMA,
// and core/simd.h's level is avx2 (NDRENDER_SIMD=sse2 or portable keeps the baseline); else
// nullptr, and callers run their baseline Eigen code. The two differ by rounding (FMA rounds
// a·b + c once), so callers use the kernels only from kDenseKernelMinSize on: smaller matrices,
// every rendered scene's among them, keep the baseline's bits on every CPU.

namespace ndr {

struct DenseKernels {
  // c (m×n) = op(a)·op(b), where op(a) is m×k (a is k×m when transpose_a) and op(b) is k×n (b
  // is n×k when transpose_b). c does not overlap a or b.
  void (*product)(const double* a, bool transpose_a, const double* b, bool transpose_b, double* c,
                  long m, long k, long n);
  // The eigenvalues (ascending) and eigenvectors (columns, n×n) of the symmetric n×n matrix s;
  // false if the solver did not converge.
  bool (*symmetric_eigen)(const double* s, long n, double* values, double* vectors);
  // det a of a square n×n matrix, by LU with partial pivoting.
  double (*determinant)(const double* a, long n);
};

inline constexpr long kDenseKernelMinSize = 128;

// The AVX2 kernels, or nullptr (see above).
const DenseKernels* dense_kernels();

}  // namespace ndr

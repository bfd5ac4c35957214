#pragma once
// sin, cos and exp with the same bits on every machine, and vectorised.
//
// glibc picks its sin, cos and exp at load time by CPU (x86-64: an FMA
// build where the CPU has FMA, else SSE2), and the two may differ in the
// last bit, so a run's numbers could depend on the machine. These are
// fdlibm's algorithms (Sun Microsystems 1993: the same argument reduction,
// polynomials and error bound, under 1 ulp) written in plain double
// arithmetic; with -ffp-contract=off (the project's flag) every IEEE-754
// machine computes them to the same bits. The array forms run several
// values per instruction (SSE2, or AVX2 or AVX-512 where the CPU has it:
// the same operations, so the same bits), where glibc's calls take one
// value each.
// The filter's per-particle loops (motion, headings, weights) use them.
#include <cstddef>

namespace world {

// sin and cos of x, each within 1 ulp (fdlibm's bound). Arguments beyond
// 2^19 pi in magnitude, infinities and NaN take std::sin and std::cos.
void portable_sincos(double x, double& sin_x, double& cos_x);
// The same for n values, bit for bit the scalar form's. The outputs may
// not overlap the input.
void portable_sincos(const double* x, std::size_t n, double* sin_x, double* cos_x);

// e^x within 1 ulp (fdlibm's bound): +inf above 709.78, 0 below -745.14
// (subnormal results between), NaN for NaN.
double portable_exp(double x);
// The same for n values, bit for bit the scalar form's; out may be x.
void portable_exp(const double* x, std::size_t n, double* out);

namespace detail {
// The array forms with the instruction set chosen by the caller instead of
// the CPU, so that a test can compare them all (one the CPU lacks runs the
// widest it has below it).
enum class VectorWidth { kBaseline, kAvx2, kAvx512 };
VectorWidth widest_vector_width();  // this CPU's
void portable_sincos_width(const double* x, std::size_t n, double* sin_x, double* cos_x, VectorWidth width);
void portable_exp_width(const double* x, std::size_t n, double* out, VectorWidth width);
}  // namespace detail

}  // namespace world

/* src/explicit/fftconv.h — the surface displacement of piecewise-constant pressure on a
 * uniform grid, as one FFT convolution (the explicit solver's operator).
 *
 * n cells of width dx; the displacement at cell centre i of unit pressure on cell j is the
 * exact integral of the Flamant kernel over cell j (plane strain, modulus Estar):
 *
 *   K(i - j) = -(2 / (pi Estar)) int_{cell j} ln(|x_i - xi| / dx) dxi            (open)
 *   K(i - j) = -(2 / (pi Estar)) int_{cell j} ln|2 sin(pi (x_i - xi) / (n dx))| dxi  (periodic)
 *
 * The open kernel is the half-plane's, its datum the cell width (a constant: the caller
 * moves it into the approach); the periodic one is the sum of the open kernel over the
 * images of the window (period n dx), whose cell integral is a difference of Clausen
 * functions and whose mean over the period is zero.  The open convolution is the DC-FFT of
 * Liu, Wang & Liu (2000): the kernel wrapped onto 2n points and the pressure zero-padded to
 * 2n, so that the circular convolution equals the linear one on the window exactly; the
 * periodic one is the plain circular convolution of length n.
 */
#ifndef IC_EXPLICIT_FFTCONV_H
#define IC_EXPLICIT_FFTCONV_H

#include <stddef.h>

typedef struct xp_conv xp_conv;

/* NULL when out of memory; threads: FFTW's threads per transform (1: none). */
xp_conv *xp_conv_new(size_t n, double dx, double Estar, int periodic, int threads);
void xp_conv_free(xp_conv *c);
/* out = K * in (n values each; in and out may be the same array). */
void xp_conv_apply(xp_conv *c, const double *in, double *out);
/* out = M in, M an approximate inverse of K up to a factor: the multiplier |k| on the same
 * transform (the preconditioner of Vollebregt, J. Comput. Phys. 257, 2014). */
void xp_conv_precond(xp_conv *c, const double *in, double *out);
/* Bytes the convolution holds (buffers, plans excluded). */
size_t xp_conv_bytes(const xp_conv *c);

#endif

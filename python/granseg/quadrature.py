"""Two-node Gauss quadrature of four moments, for post-processing.

For moments M0..M3 of a size distribution (M0 > 0) the two-node Gauss
quadrature (what Wheeler's algorithm gives for two nodes, core/quadrature)
in closed form: with the mean m = M1/M0, the standard deviation s and the
skewness g of the normalised moments, the nodes are m + s t_k with
t^2 - g t - 1 = 0 and the weights M0 t2/(t2 - t1), -M0 t1/(t2 - t1). A
single size (variance <= 1e-14 m^2) gives the node m twice with weights
(M0, 0), as layers.dat and layers.csv write it.

The case tests invert moments with their own, deliberately different
method (a linear solve for the monic orthogonal polynomial), not this one.

Reference: Wheeler, J. C. (1974). Modified moments and Gaussian
quadratures. Rocky Mountain Journal of Mathematics 4(2), 287-296.
"""

import math


def two_node(M0, M1, M2, M3):
    """((x1, x2), (w1, w2)), x1 <= x2, w1 + w2 = M0."""
    if not M0 > 0:
        raise ValueError("two-node quadrature: M0 = %r, expected > 0" % M0)
    m1, m2, m3 = M1 / M0, M2 / M0, M3 / M0
    var = m2 - m1 * m1
    if not var > 1e-14 * m1 * m1:
        return (m1, m1), (M0, 0.0)
    s = math.sqrt(var)
    g = (m3 - 3.0 * m1 * m2 + 2.0 * m1 ** 3) / s ** 3
    r = math.sqrt(g * g + 4.0)
    # t1 t2 = -1: the root without cancellation, the other from it
    if g >= 0:
        t2 = 0.5 * (g + r)
        t1 = -1.0 / t2
    else:
        t1 = 0.5 * (g - r)
        t2 = -1.0 / t1
    return (m1 + s * t1, m1 + s * t2), (M0 * t2 / (t2 - t1), -M0 * t1 / (t2 - t1))


def moments(diameters, fractions, n=4):
    """M0..M(n-1) of a discrete distribution (sizes, volume fractions)."""
    return [sum(f * d ** k for d, f in zip(diameters, fractions)) for k in range(n)]

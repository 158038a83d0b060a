"""Can a mu(I) law hold the drum's flowing layer at its angle? The local
inertial number and stress ratio of the layer through the drum's axis, from
a DEM's or a CFD's depth profile, against mu(I) laws.

Where the flowing layer of a rolling drum is uniform along the surface (at
the middle of the chord of a half-full drum the layer is thickest, so its
thickness and speed do not change along the surface), the momentum balance
of the layer above the depth h, along and across the surface, gives

    tau(h) = g sin(theta) m(h),  p(h) = g cos(theta) m(h),
    m(h) = int_0^h rho_p phi(h') dh'          (the overburden per area),

so the stress ratio tau / p is tan(theta) at every depth, whatever the
rheology. A local law must then give mu(I(h)) = tan(theta) across the layer,
with I = gammaDot d / sqrt(p / rho_p) and gammaDot = -du_t/dh (GDR MiDi
2004, Eur. Phys. J. E 14, 341-365; Jop, Forterre & Pouliquen 2006, Nature
441, 727-730). Measuring u_t(h) and phi(h) in the DEM and evaluating a law
at the I(h) found there says whether that law can hold the DEM's layer at
the DEM's angle, without running a CFD: mu_law(I) < tan(theta_DEM) means the
law lets the layer flow at a lower angle, whatever the solver does.

Neglected: the acceleration along the surface (zero where the layer's
thickness is stationary along s, i.e. at the middle of the chord), the
normal-stress differences and the DEM's kinetic stress (small at the
layer's solid fractions 0.45-0.6).

Used by cases/rotatingDrum/rheologyCheck.py; tested in
tests/python/drumrheology_test.py on a synthetic Bagnold layer.
"""

import math

import numpy as np

from granseg import bagnold


class RheologyError(ValueError):
    """A profile from which no flowing layer can be read."""


def local_rheology(h, ut, phi, theta_deg, rho_p, d, g=9.81, phi_min=0.3):
    """The flowing layer's local state along one depth profile.

    h [m] depth below the free surface (increasing), ut [m/s] the velocity
    along the surface (downhill positive), phi the solid fraction, theta_deg
    the surface angle, rho_p the grain density, d the grain diameter of the
    inertial number (a number, or one per depth: a local mean diameter).
    Returns a dict of arrays over the depths where the layer flows (ut > 0,
    phi >= phi_min, gammaDot > 0): h, gamma_dot [1/s] (central differences),
    p [Pa] (the overburden, trapezoidal from h[0] with phi extrapolated as
    phi[0] above), I, and the scalar stress ratio tan(theta)."""
    h, ut, phi = (np.asarray(v, dtype=float) for v in (h, ut, phi))
    if not (len(h) == len(ut) == len(phi) and len(h) >= 3):
        raise RheologyError("a depth profile needs h, u_t and phi of one length >= 3")
    if np.any(np.diff(h) <= 0):
        raise RheologyError("depths h must increase")
    cos_t = math.cos(math.radians(theta_deg))
    # overburden per area from the surface (h = 0) down: the first bin's phi
    # from 0 to h[0] (h[0] may be negative: the top bin straddles the surface)
    top = max(h[0], 0.0) * phi[0]
    layers = 0.5 * (phi[1:] + phi[:-1]) * np.diff(h)
    m = rho_p * (top + np.concatenate(([0.0], np.cumsum(layers))))
    p = g * cos_t * m
    gamma = -np.gradient(ut, h)
    flowing = (ut > 0) & (phi >= phi_min) & (gamma > 0) & (p > 0)
    if np.count_nonzero(flowing) < 2:
        raise RheologyError("fewer than 2 depths of the profile flow (u_t > 0, phi >= %g)"
                            % phi_min)
    pf = p[flowing]
    d = np.broadcast_to(np.asarray(d, dtype=float), h.shape)[flowing]
    inertial = gamma[flowing] * d / np.sqrt(pf / rho_p)
    return {"h": h[flowing], "gamma_dot": gamma[flowing], "p": pf, "I": inertial,
            "stress_ratio": math.tan(math.radians(theta_deg))}


def law_mu(law, inertial):
    """mu of a law dict {muS, mu2, I0} (the Jop et al. 2006 law, which the
    partially regularised law equals above its I_N; the layers here lie
    above it) at the inertial numbers given."""
    return bagnold.jop_mu(law["muS"], law["mu2"], law["I0"], np.asarray(inertial, dtype=float))


def law_angle_deficit(law, state):
    """The angle [deg] by which the law, at the layer's own I(h), falls short
    of the layer's angle: theta - atan(mean mu_law(I(h))) (positive: the law
    would let this layer flow at a lower angle), and the mean mu."""
    mu = float(np.mean(law_mu(law, state["I"])))
    theta = math.degrees(math.atan(state["stress_ratio"]))
    return theta - math.degrees(math.atan(mu)), mu


def depth_weighted_I(state):
    """The layer's mean inertial number, each depth weighted by its bin."""
    return float(np.mean(state["I"]))

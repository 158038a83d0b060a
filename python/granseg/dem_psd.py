"""Sieve PSD of the DEM case: reading, the LIGGGHTS include file, sampling error.

The chute's PSD (``data/seed_psd_10class.csv``: ``diameter_mm,volume_fraction``)
is a list of sieve classes with their volume fractions phi_a.  LIGGGHTS inserts
discrete sizes by mass fraction (= volume fraction at one grain density) and
draws each grain's class from the number fractions

    n_a = (phi_a / d_a^3) / sum_b (phi_b / d_b^3).

A sample of N grains is therefore multinomial in the number fractions: the
count of class a has mean N n_a and standard deviation sqrt(N n_a (1 - n_a))
(the sampling error the realised PSD is tested against).
"""

import math
import os

import numpy as np

# Distinct primes above 10000: LIGGGHTS wants one per particle template.
_TEMPLATE_PRIMES = (10007, 10009, 10037, 10039, 10061, 10067, 10069, 10079, 10091,
                    10093, 10099, 10103, 10111, 10133, 10139, 10141, 10151, 10159,
                    10163, 10169)
_DISTRIBUTION_PRIME = 15485863


class PsdError(ValueError):
    """A PSD file that is not a valid sieve distribution."""


def read_psd(path):
    """Read ``diameter_mm,volume_fraction``; return (d_mm, phi) with sum phi = 1."""
    if not os.path.isfile(path):
        raise PsdError("PSD file '%s' not found (expected a CSV diameter_mm,volume_fraction)"
                       % path)
    from granseg import textfile
    lines = textfile.read_text(path, "PSD file", PsdError).splitlines()
    header = lines[0].strip().split(",")
    if header[:2] != ["diameter_mm", "volume_fraction"]:
        raise PsdError("PSD file '%s': header '%s', expected 'diameter_mm,volume_fraction'"
                       % (path, ",".join(header)[:80]))
    rows = []
    for n, line in enumerate(lines[1:], start=2):
        line = line.strip()
        if not line:
            continue
        parts = line.split(",")
        try:
            rows.append((float(parts[0]), float(parts[1])))
        except (ValueError, IndexError):
            raise PsdError("PSD file '%s' line %d: '%s' is not two numbers" % (path, n, line))
    if not rows:
        raise PsdError("PSD file '%s' has no classes" % path)
    d = np.array([r[0] for r in rows])
    phi = np.array([r[1] for r in rows])
    if not (np.all(np.isfinite(d)) and np.all(np.isfinite(phi))) \
            or np.any(d <= 0) or np.any(phi < 0) or phi.sum() <= 0:
        raise PsdError("PSD file '%s': diameters must be positive and fractions non-negative"
                       % path)
    if np.any(np.diff(d) <= 0):
        raise PsdError("PSD file '%s': diameters must increase strictly" % path)
    if len(d) > len(_TEMPLATE_PRIMES):
        raise PsdError("PSD file '%s': %d classes, at most %d supported"
                       % (path, len(d), len(_TEMPLATE_PRIMES)))
    return d, phi / phi.sum()


def number_fractions(d, phi):
    """Number fractions n_a of the classes (volume fractions phi_a, diameters d_a)."""
    n = phi / np.asarray(d, dtype=float) ** 3
    return n / n.sum()


def moments(d, phi, kmax=3):
    """Volume-based moments M_k = sum phi_a d_a^k, k = 0..kmax (units of d^k)."""
    d = np.asarray(d, dtype=float)
    return np.array([np.sum(phi * d ** k) for k in range(kmax + 1)])


def liggghts_include(d_mm, phi):
    """Text of the include file: particle templates, their distribution, mean sizes.

    Defines the fix ``psd`` (particledistribution/discrete) used by the deck's
    insertion and the variables ``psdD`` (volume-mean diameter M1/M0 [m]) and
    ``psdD3`` (number mean of d^3 [m^3]: the mean grain's volume is pi/6 psdD3).
    """
    d = np.asarray(d_mm, dtype=float) * 1e-3
    lines = ["# Written by granseg.dem_psd: %d sieve classes, fractions by volume" % len(d)]
    for a, (da, p) in enumerate(zip(d, phi)):
        lines.append("fix pts%d all particletemplate/sphere %d atom_type 1 density constant "
                     "${rho} radius constant %.10g" % (a + 1, _TEMPLATE_PRIMES[a], 0.5 * da))
    pairs = " ".join("pts%d %.10g" % (a + 1, p) for a, p in enumerate(phi))
    lines.append("fix psd all particledistribution/discrete %d %d %s"
                 % (_DISTRIBUTION_PRIME, len(d), pairs))
    n = number_fractions(d, phi)
    lines.append("variable psdD equal %.10g" % float(np.sum(phi * d)))
    lines.append("variable psdD3 equal %.10g" % float(np.sum(n * d ** 3)))
    return "\n".join(lines) + "\n"


def classify(diameters_mm, d_mm):
    """Class index of each grain: the nearest class diameter, within 1 %.

    Raises PsdError when a grain matches no class.
    """
    dia = np.asarray(diameters_mm, dtype=float)
    d = np.asarray(d_mm, dtype=float)
    idx = np.argmin(np.abs(dia[:, None] - d[None, :]), axis=1)
    if dia.size:
        err = np.abs(dia - d[idx]) / d[idx]
        if np.max(err) > 0.01:
            raise PsdError("a grain of diameter %.4g mm matches no sieve class"
                           % dia[np.argmax(err)])
    return idx


def realised_fractions(diameters_mm, d_mm):
    """Class counts and volume fractions of a sample of grain diameters."""
    dia = np.asarray(diameters_mm, dtype=float)
    d = np.asarray(d_mm, dtype=float)
    idx = classify(dia, d)
    counts = np.bincount(idx, minlength=len(d))
    vol = np.bincount(idx, weights=dia ** 3, minlength=len(d))
    return counts, vol / vol.sum() if vol.sum() > 0 else vol


def sampling_test(counts, d_mm, phi, sigmas=4.0):
    """Compare class counts with the multinomial sample of the target PSD.

    Returns (ok, z, chi2, dof): z_a = (n_a - N p_a) / sqrt(N p_a (1 - p_a));
    ok when every |z_a| <= sigmas (4: a false alarm below 1e-3 over 10 classes).
    """
    counts = np.asarray(counts, dtype=float)
    N = counts.sum()
    p = number_fractions(d_mm, phi)
    sd = np.sqrt(N * p * (1.0 - p))
    z = np.where(sd > 0, (counts - N * p) / np.where(sd > 0, sd, 1.0), 0.0)
    expected = N * p
    chi2 = float(np.sum(np.where(expected > 0, (counts - expected) ** 2
                                 / np.where(expected > 0, expected, 1.0), 0.0)))
    return bool(np.all(np.abs(z) <= sigmas)), z, chi2, len(d_mm) - 1


def rayleigh_time(radius, rho, youngs, poisson):
    """Rayleigh time pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu))."""
    G = youngs / (2.0 * (1.0 + poisson))
    return math.pi * radius * math.sqrt(rho / G) / (0.1631 * poisson + 0.8766)


def main(argv=None):
    """``python3 -m granseg.dem_psd PSD.csv OUT``: write the LIGGGHTS include file."""
    import argparse
    import sys
    parser = argparse.ArgumentParser(
        prog="python3 -m granseg.dem_psd",
        description="Write the LIGGGHTS include file (particle templates and their "
                    "distribution) of a sieve PSD CSV (diameter_mm,volume_fraction).")
    parser.add_argument("psd", help="PSD CSV file")
    parser.add_argument("out", help="include file to write")
    args = parser.parse_args(argv)
    try:
        d, phi = read_psd(args.psd)
    except PsdError as e:
        sys.stderr.write("error: %s\n" % e)
        return 1
    if os.path.exists(args.out) and os.path.samefile(args.out, args.psd):
        sys.stderr.write("error: %s: is the PSD input, expected another file to write\n"
                         % args.out)
        return 1
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(liggghts_include(d, phi))
    os.replace(tmp, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Single-collision checks of the hard-sphere impulse (Tanaka et al., Eq. 9-13).

Test-hardSphereImpulse (applications/test/hardSphereImpulse) compiles the
library's HardSphereImpulse.C and applies one impulse per input line; the
results are compared with an independent formulation written here (the
classic contact-point form of Walton / Brach: relative velocity of the
particle's contact point with respect to the partner's, restitution on its
normal part, Coulomb friction capped by the impulse that stops the slip),
and with hand-computed cases.
"""

from __future__ import annotations

import subprocess
import time

import numpy as np

from conftest import report
from dsmcparcel.openfoam import foam_env

APP = "Test-hardSphereImpulse"


def run_app(lines: list[str]) -> list[list[float]]:
    result = subprocess.run([APP], input="\n".join(lines) + "\n", capture_output=True, text=True,
                            env=foam_env(), timeout=60)
    assert result.returncode == 0, result.stdout + result.stderr
    out = []
    for line in result.stdout.splitlines():
        parts = line.split()
        out.append([float(x) for x in parts[1:]])
    return out


def sphere(m, d, U, w):
    return {"m": m, "d": d, "I": 0.1 * m * d * d, "U": np.asarray(U, float), "w": np.asarray(w, float)}


def line_for(e, muF, s1, s2, n):
    vals = [e, muF]
    for s in (s1, s2):
        vals += [s["m"], s["d"], s["I"], *s["U"], *s["w"]]
    vals += list(n)
    return "impulse " + " ".join(repr(float(v)) for v in vals)


def reference(e, muF, s1, s2, n):
    """Independent contact-point formulation. Returns post-collision states."""
    n = np.asarray(n, float)
    r1, r2 = s1["d"] / 2, s2["d"] / 2
    # velocity of particle 1's contact point relative to the partner's
    uc = (s1["U"] + np.cross(s1["w"], r1 * n)) - (s2["U"] + np.cross(s2["w"], -r2 * n))
    un = uc @ n
    if un <= 0:  # not approaching
        return s1["U"], s1["w"], s2["U"], s2["w"], False
    mu = s1["m"] * s2["m"] / (s1["m"] + s2["m"])
    m_t = 1.0 / (1 / s1["m"] + 1 / s2["m"] + r1**2 / s1["I"] + r2**2 / s2["I"])
    ut = uc - un * n
    P = -(1 + e) * mu * un * n  # normal impulse on 1
    sliding = False
    if np.linalg.norm(ut) > 0:
        tdir = ut / np.linalg.norm(ut)
        p_slide = muF * (1 + e) * mu * un
        p_stick = m_t * np.linalg.norm(ut)
        sliding = p_slide < p_stick
        P = P - min(p_slide, p_stick) * tdir
    U1 = s1["U"] + P / s1["m"]
    w1 = s1["w"] + np.cross(r1 * n, P) / s1["I"]
    U2 = s2["U"] - P / s2["m"]
    w2 = s2["w"] + np.cross(-r2 * n, -P) / s2["I"]
    return U1, w1, U2, w2, sliding


def energy(m, I, U, w):
    return 0.5 * m * U @ U + 0.5 * I * w @ w


def test_impulse_against_independent_formulation():
    rng = np.random.default_rng(4)
    cases = []
    for k in range(400):
        m1, m2 = (1.0, 1.0) if k % 2 == 0 else tuple(rng.uniform(0.2, 5.0, 2))
        d1, d2 = (1e-3, 1e-3) if k % 2 == 0 else tuple(rng.uniform(2e-4, 2e-3, 2))
        s1 = sphere(m1, d1, rng.normal(size=3), rng.normal(size=3) * 2e3)
        s2 = sphere(m2, d2, rng.normal(size=3), rng.normal(size=3) * 2e3)
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        if (s2["U"] - s1["U"]) @ n > 0:
            n = -n  # make them approach (n from 1 to 2, g = U2 - U1)
        e = rng.choice([0.0, 0.5, 0.9, 1.0])
        muF = rng.choice([0.0, 0.05, 0.3, 1e6])
        cases.append((e, muF, s1, s2, n))
    t0 = time.perf_counter()
    out = run_app([line_for(*c) for c in cases])
    wall = time.perf_counter() - t0
    worst = 0.0
    n_slide = n_stick = 0
    worst_gain = -np.inf
    for (e, muF, s1, s2, n), res in zip(cases, out):
        U1, w1, U2, w2, sliding = reference(e, muF, s1, s2, n)
        got = np.asarray(res[4:])
        want = np.concatenate([U1, w1, U2, w2])
        scale = np.concatenate([np.full(3, 1.0), np.full(3, 2e3), np.full(3, 1.0), np.full(3, 2e3)])
        worst = max(worst, np.max(np.abs(got - want) / scale))
        assert bool(res[3]) == sliding
        n_slide += sliding
        n_stick += not sliding
        # energy (translation + spin) never created
        E0 = energy(s1["m"], s1["I"], s1["U"], s1["w"]) + energy(s2["m"], s2["I"], s2["U"], s2["w"])
        E1 = (energy(s1["m"], s1["I"], got[0:3], got[3:6])
              + energy(s2["m"], s2["I"], got[6:9], got[9:12]))
        worst_gain = max(worst_gain, (E1 - E0) / E0)
        # momentum of the pair conserved
        P0 = s1["m"] * s1["U"] + s2["m"] * s2["U"]
        P1 = s1["m"] * got[0:3] + s2["m"] * got[6:9]
        assert np.allclose(P0, P1, rtol=0, atol=1e-12 * np.abs(P0).sum() + 1e-14)
    report("impulse vs independent formulation (400 collisions)", worst, wall,
           sliding=n_slide, sticking=n_stick, max_energy_gain=worst_gain)
    assert worst < 1e-12
    assert n_slide > 50 and n_stick > 50
    assert worst_gain < 1e-13


def test_hand_computed_cases():
    t0 = time.perf_counter()
    d = 1e-3
    # 1. head-on, equal masses, e = 1: velocities exchanged
    s1 = sphere(1.0, d, [1, 0, 0], [0, 0, 0])
    s2 = sphere(1.0, d, [-1, 0, 0], [0, 0, 0])
    # 2. head-on, e = 0.5: relative normal velocity reversed and halved
    # 3. oblique with spin, equal solid spheres, sticking:
    #    Jt = m |gF| / 7 (Eq. 13), slip stops
    s3 = sphere(2.0, d, [0, 0, 0], [0, 0, 0])
    s4 = sphere(2.0, d, [-1, 3, 0], [0, 0, 0])
    # 4. same geometry, muF = 0.1: sliding, Jt = -muF Jn
    lines = [
        line_for(1.0, 0.0, s1, s2, [1, 0, 0]),
        line_for(0.5, 0.0, s1, s2, [1, 0, 0]),
        line_for(1.0, 10.0, s3, s4, [1, 0, 0]),
        line_for(1.0, 0.1, s3, s4, [1, 0, 0]),
    ]
    out = run_app(lines)
    wall = time.perf_counter() - t0
    errs = []
    r = np.array(out[0][4:])
    errs.append(np.abs(r[0:3] - [-1, 0, 0]).max())
    errs.append(np.abs(r[6:9] - [1, 0, 0]).max())
    r = np.array(out[1][4:])
    # Jn = 0.5 (1 + e) m (n.g) = 0.5 * 1.5 * 1 * (-2) = -1.5
    errs.append(np.abs(np.array(out[1][:3]) - [-1.5, 0, 0]).max())
    errs.append(abs((r[6] - r[0]) - 0.5 * 2))  # post relative normal velocity = e * 2
    # case 3: g = (-1, 3, 0), n = x: Jn = 0.5*2*2*(-1) = -2, gF = (0,3,0)
    # sticking Jt = m|gF|/7 = 6/7 < muF|Jn| = 20
    J3 = np.array(out[2][:3])
    errs.append(np.abs(J3 - [-2, 6 / 7, 0]).max())
    assert out[2][3] == 0
    r = np.array(out[2][4:])
    U1, w1, U2, w2 = r[0:3], r[3:6], r[6:9], r[9:12]
    slip = (U2 - np.cross(w2, d / 2 * np.array([1, 0, 0]))) - (U1 + np.cross(w1, d / 2 * np.array([1, 0, 0])))
    errs.append(abs(slip[1]) + abs(slip[2]))  # slip stopped
    # Eq. 10: w1* = (d/2I) n x J = (d/(2*0.1*m*d^2)) * (0, 0, 6/7)
    errs.append(abs(w1[2] - (1 / (0.2 * 2.0 * d)) * 6 / 7) * d)
    # case 4: sliding Jt = muF |Jn| = 0.2
    J4 = np.array(out[3][:3])
    errs.append(np.abs(J4 - [-2, 0.2, 0]).max())
    assert out[3][3] == 1
    err = max(errs)
    report("impulse hand-computed cases", err, wall)
    assert err < 1e-12


def test_elastic_smooth_conserves_energy_exactly():
    rng = np.random.default_rng(7)
    lines, states = [], []
    for _ in range(200):
        s1 = sphere(1.0, 1e-3, rng.normal(size=3), rng.normal(size=3) * 1e3)
        s2 = sphere(1.0, 1e-3, rng.normal(size=3), rng.normal(size=3) * 1e3)
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        if (s2["U"] - s1["U"]) @ n > 0:
            n = -n
        lines.append(line_for(1.0, 0.0, s1, s2, n))
        states.append((s1, s2))
    t0 = time.perf_counter()
    out = run_app(lines)
    wall = time.perf_counter() - t0
    worst = 0.0
    for (s1, s2), res in zip(states, out):
        g = np.asarray(res[4:])
        E0 = 0.5 * (s1["U"] @ s1["U"] + s2["U"] @ s2["U"])
        E1 = 0.5 * (g[0:3] @ g[0:3] + g[6:9] @ g[6:9])
        worst = max(worst, abs(E1 - E0) / E0)
        # spins untouched (smooth spheres)
        assert np.allclose(g[3:6], s1["w"], rtol=1e-14, atol=1e-10)
    report("impulse e=1 muF=0 translational energy conservation", worst, wall)
    assert worst < 1e-14


def test_contact_normal_sampling():
    """n over the collision cross-section: |n| = 1, n.g < 0, impact parameter
    b/d = sin(theta) uniform over the disc (<sin^2> = 1/2, <sin^4> = 1/3),
    azimuth uniform."""
    rng = np.random.default_rng(3)
    g = np.array([0.3, -1.2, 0.7])
    ghat = g / np.linalg.norm(g)
    r = rng.uniform(size=(20000, 2))
    t0 = time.perf_counter()
    out = np.array(run_app([f"normal {g[0]} {g[1]} {g[2]} {a} {b}" for a, b in r]))
    wall = time.perf_counter() - t0
    norm_err = np.abs(np.linalg.norm(out, axis=1) - 1).max()
    cos = -(out @ ghat)
    sin2 = 1 - cos**2
    err = max(norm_err, abs(sin2.mean() - 0.5), abs((sin2**2).mean() - 1 / 3))
    # the tangential part averages to zero (uniform azimuth)
    tang = out + cos[:, None] * ghat
    report("contact normal sampling", err, wall, mean_sin2=sin2.mean())
    assert norm_err < 1e-14
    assert np.all(cos >= 0)
    assert abs(sin2.mean() - 0.5) < 0.01  # 5 sigma at 20000 samples
    assert abs((sin2**2).mean() - 1 / 3) < 0.01
    assert np.abs(tang.mean(axis=0)).max() < 0.02
    # deterministic mapping: sin^2 theta is exactly the first random number
    assert np.abs(sin2 - r[:, 0]).max() < 1e-12

"""Verification of the spinning cloud's forces, torque and integration
(Tanaka et al., Eq. 3-8 and Table 1), with real dsmcCloudFoam runs
in a prescribed frozen gas.

Every reference value is computed here, independently of the C++ code:
the Morsi-Alexander correlation, Eq. 6 (Magnus), Eq. 7 (Saffman), Eq. 8
(Takagi / Dennis et al. torque) are written out again below.

Two facts about the cloud's time stepping that the exact comparisons use:
  - a parcel's step is cut into sub-steps, each at most maxCo of the time
    step and maxCo of a cell length (KinematicParcel::move); with maxCo = 1
    and a parcel that stays inside its cell, one time step is exactly one
    integration step;
  - with no implicit (drag) part the "analytical" scheme adds F/m dt
    exactly (dtEff = dt when Beta dt = 0), so one step of a parcel at rest
    gives the explicit force to round-off.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from callgrind import callgrind_wrapper, read_callgrind
from conftest import report, run_foam
from dsmcparcel.cloudcase import (
    FORCES_FALL, MU_GAS, RHO_GAS, RHO_PARTICLE, CloudSettings, buoyant_gravity, cloud_wall_time, drag_rate,
    mid_plane, parcel_field, parcel_positions, run_cloud, written_times, write_cloud_case)
from dsmcparcel.cloudcase import terminal_velocity_in_air as terminal_velocity
from dsmcparcel.lagrangian import write_cloud
from dsmcparcel.mesh import PeriodicBox

# Tanaka et al., Table 1
RHO_F = RHO_GAS
MU = MU_GAS
NU = MU / RHO_F
RHO_P = RHO_PARTICLE

# --------------------------------------------------------------------------
# Independent reference formulas (drag, its terminal velocity and the
# buoyant gravity: dsmcparcel.cloudcase, from Morsi & Alexander's table in
# dsmcparcel.physics)
# --------------------------------------------------------------------------


def particle_mass(d: float) -> float:
    return RHO_P * math.pi * d**3 / 6


def magnus_force(d: float, u_rel: np.ndarray, omega_rel: np.ndarray) -> np.ndarray:
    """Eq. 4 second term with Eq. 6: 1/2 rho |u_R| A C_L (u_R x omega_R)/|omega_R|."""
    mag_u, mag_w = np.linalg.norm(u_rel), np.linalg.norm(omega_rel)
    if mag_u == 0 or mag_w == 0:
        return np.zeros(3)
    c_l = min(0.5, 0.25 * d * mag_w / mag_u)
    area = math.pi * d * d / 4
    return 0.5 * RHO_F * mag_u * area * c_l * np.cross(u_rel, omega_rel) / mag_w


def saffman_force(d: float, u_rel_z: float, dudy: float) -> np.ndarray:
    """Eq. 7, horizontal (y) component only."""
    if dudy == 0:
        return np.zeros(3)
    f_y = 1.62 * u_rel_z * d * d * math.sqrt(RHO_F * MU) * dudy / math.sqrt(abs(dudy))
    return np.array([0.0, f_y, 0.0])


def torque_coefficient(re_r: float) -> float:
    """C_T(Re_r), Re_r = |omega_R| d^2/(4 nu) as in Tanaka et al.: Takagi (1977)
    16 pi/Re_r (the Stokes torque pi mu d^3 omega) at low Re_r, Dennis et
    al. (1980) 12.9/sqrt(Re) + 128.4/Re with Re = rho d^2 omega/mu = 4 Re_r
    above the crossing of the two curves."""
    takagi = 16 * math.pi / re_r
    dennis = 12.9 / math.sqrt(4 * re_r) + 128.4 / (4 * re_r)
    crossing = ((16 * math.pi - 128.4 / 4) / (12.9 / 2)) ** 2
    return takagi if re_r <= crossing else dennis


def spin_rate(d: float, omega: float) -> float:
    """Eq. 8: |d omega/dt| / omega = C_T (rho/2) (d/2)^5 |omega| / I, I = m d^2/10."""
    if omega == 0:
        return 16 * math.pi * NU * 4 / (d * d) * RHO_F / 2 * (d / 2) ** 5 / (0.1 * particle_mass(d) * d * d)
    re_r = omega * d * d / (4 * NU)
    return torque_coefficient(re_r) * RHO_F / 2 * (d / 2) ** 5 * omega / (0.1 * particle_mass(d) * d * d)


# --------------------------------------------------------------------------
# Running the cloud
# --------------------------------------------------------------------------

#: The box cross-section of Tanaka et al. with coarse cells (the gas is prescribed)
BOX = PeriodicBox(width=0.2, height=0.25, ny=8, nz=10)


def cell_centres(box: PeriodicBox) -> np.ndarray:
    """Cell centres in blockMesh order (y fastest, then z)."""
    hy, hz = box.width / box.ny, box.height / box.nz
    iy, iz = np.meshgrid(np.arange(box.ny), np.arange(box.nz))
    return np.column_stack([np.full(box.n_cells, 0.5 * box.dx), (iy.ravel() + 0.5) * hy, (iz.ravel() + 0.5) * hz])


# --------------------------------------------------------------------------
# Terminal velocity (Table 1 gas and particles)
# --------------------------------------------------------------------------

TANAKA_TERMINAL = {61.3e-6: 0.1881, 200e-6: 1.0860, 500e-6: 3.0036}


def test_reference_terminal_velocities_match_the_issue():
    """The independent brentq solution reproduces these 4-digit values (Tanaka et al.
    quote 0.188, 1.09 and 3.00 m/s, Sec. 3.1)."""
    for d, v_issue in TANAKA_TERMINAL.items():
        assert terminal_velocity(d) == pytest.approx(v_issue, abs=5e-5)


def test_terminal_velocity_in_still_air(tmp_case):
    diameters = np.array(list(TANAKA_TERMINAL))
    n = len(diameters)
    # Three independent parcels from rest; 5 s is 16 relaxation times of the
    # 500 um particle
    result = run_cloud(tmp_case, BOX, CloudSettings(forces=FORCES_FALL),
                       mid_plane(n, BOX, [0.0375, 0.1125, 0.1625], 0.1375), np.zeros((n, 3)), diameters,
                       end_time=5.0, delta_t=0.05, write_interval=1.0)
    U = parcel_field(tmp_case, "5", "U")
    assert np.all(U[:, :2] == 0), "a still-air fall must stay vertical"
    for i, d in enumerate(diameters):
        v = -U[i, 2]
        exact = terminal_velocity(d)
        error_issue = abs(v - TANAKA_TERMINAL[d]) / TANAKA_TERMINAL[d]
        error_exact = abs(v - exact) / exact
        report(f"terminal velocity d={d * 1e6:.1f}um", error_exact, result.wall_time,
               v=v, v_exact=exact, error_vs_issue=error_issue, Re=RHO_F * exact * d / MU)
        assert error_issue < 5e-3
        assert error_exact < 1e-6


# --------------------------------------------------------------------------
# Spin decay (Eq. 8)
# --------------------------------------------------------------------------

def test_spin_decay_low_rotational_reynolds(tmp_case):
    """Stokes range: omega(t) = omega0 exp(-t/tau), tau = rho_p d^2/(60 mu)."""
    d = np.array([100e-6, 200e-6, 200e-6])
    omega0 = np.array([[400.0, 0.0, 0.0], [0.0, -300.0, 200.0], [150.0, 250.0, -100.0]])
    re_r = np.linalg.norm(omega0, axis=1) * d**2 / (4 * NU)
    assert re_r.max() < 7.9, "must stay in the Takagi range"
    n = len(d)
    result = run_cloud(tmp_case, BOX, CloudSettings(forces={}, torque_model="viscousTorque"),
                       mid_plane(n, BOX, [0.0375, 0.1125, 0.1625], 0.1375), np.zeros((n, 3)), d,
                       omega=omega0, end_time=0.2, delta_t=1e-3, write_interval=0.01)
    times = written_times(tmp_case)
    t = np.array([float(x) for x in times])
    omega = np.array([parcel_field(tmp_case, x, "omega") for x in times])  # (nt, n, 3)
    worst = 0.0
    for i in range(n):
        tau = RHO_P * d[i] ** 2 / (60 * MU)
        mag = np.linalg.norm(omega[:, i], axis=1)
        keep = t < 4 * tau
        slope, intercept = np.polyfit(t[keep], np.log(mag[keep]), 1)
        tau_fit = -1 / slope
        error = abs(tau_fit - tau) / tau
        # The decay is exponential: the log is a straight line through omega0
        residual = np.max(np.abs(np.log(mag[keep] / np.linalg.norm(omega0[i])) + t[keep] / tau))
        direction = np.max(np.linalg.norm(omega[:, i] / mag[:, None] - omega0[i] / np.linalg.norm(omega0[i]),
                                          axis=1))
        report(f"spin decay d={d[i] * 1e6:.0f}um", error, result.wall_time, tau=tau, tau_fit=tau_fit,
               log_residual=residual, direction_change=direction, Re_r=re_r[i])
        worst = max(worst, error)
        assert error < 0.01
        assert residual < 1e-3
        assert direction < 1e-9
    assert worst < 0.01


def test_spin_decay_through_the_torque_switch(tmp_case):
    """From Re_r = 40 (Dennis et al.) down through the switch to the Takagi
    range, against Eq. 8 integrated with solve_ivp: the coefficient is
    frozen over a step, so the scheme is first order; with dt = 1/400 of the
    spin time the difference is a few 1e-5."""
    d = 200e-6
    re_r0 = 40.0
    omega0 = re_r0 * 4 * NU / d**2
    n = 1
    result = run_cloud(tmp_case, BOX, CloudSettings(forces={}, torque_model="viscousTorque"),
                       mid_plane(n, BOX, 0.1125, 0.1375), np.zeros((n, 3)), d,
                       omega=[[0.0, 0.0, omega0]], end_time=0.25, delta_t=1e-4, write_interval=0.01)
    times = written_times(tmp_case)
    t = np.array([float(x) for x in times])
    omega = np.array([parcel_field(tmp_case, x, "omega")[0, 2] for x in times])
    exact = solve_ivp(lambda _, w: [-spin_rate(d, abs(w[0])) * w[0]], (0, t[-1]), [omega0], t_eval=t,
                      rtol=1e-11, atol=1e-9 * omega0).y[0]
    error = np.max(np.abs(omega - exact)) / omega0
    report("spin decay across the Takagi/Dennis switch", error, result.wall_time,
           Re_r_end=omega[-1] * d**2 / (4 * NU))
    assert omega[-1] * d**2 / (4 * NU) < 2.0, "the run must end well below the switch"
    assert error < 2e-4


# --------------------------------------------------------------------------
# Magnus and Saffman lift: one exact step of a parcel at rest, drag off
# --------------------------------------------------------------------------

def measured_force(case: Path, d: float, dt: float, U0: np.ndarray) -> np.ndarray:
    (time_name,) = written_times(case)
    return particle_mass(d) * (parcel_field(case, time_name, "U") - U0) / dt


def relative_errors(measured: np.ndarray, expected: np.ndarray) -> np.ndarray:
    scale = np.maximum(np.linalg.norm(expected, axis=1), 1e-300)
    return np.linalg.norm(measured - expected, axis=1) / scale


def test_magnus_lift_in_a_uniform_stream(tmp_case):
    d, dt = 200e-6, 1e-4
    gas = np.array([0.0, 0.4, 1.2])
    omega0 = np.array([
        [300.0, 0.0, 0.0],          # C_L = 0.25 d omega/|u_R| = 0.012 (linear branch), in-plane lift
        [-800.0, 0.0, 0.0],
        [0.0, 2000.0, 0.0],         # lift out of the plane (x): kept by the parcel
        [3.0e4, -1.0e4, 6.0e3],     # 3D spin, C_L capped at 0.5
        [0.0, 5.0e4, -2.0e4],       # capped
        [0.0, 400.0, 1200.0],       # parallel to u_R: no lift
    ])
    n = len(omega0)
    U0 = np.zeros((n, 3))
    settings = CloudSettings(forces={"MagnusLift": None}, max_co=1.0)
    result = run_cloud(tmp_case, BOX, settings, mid_plane(n, BOX, 0.0125 + 0.025 * np.arange(n), 0.1375), U0, d,
                       omega=omega0, end_time=dt, delta_t=dt, gas_velocity=gas)
    force = measured_force(tmp_case, d, dt, U0)
    expected = np.array([magnus_force(d, gas - U0[i], omega0[i]) for i in range(n)])
    c_l = [min(0.5, 0.25 * d * np.linalg.norm(w) / np.linalg.norm(gas)) for w in omega0]
    assert min(c_l[:3]) < 0.5 and c_l[3] == 0.5 and c_l[4] == 0.5, "both branches of Eq. 6"
    errors = relative_errors(force[:-1], expected[:-1])
    report("Magnus lift, uniform stream", errors.max(), result.wall_time,
           zero_lift=np.abs(force[-1]).max(), out_of_plane_force=force[2, 0])
    assert errors.max() < 1e-6
    assert np.all(force[-1] == 0), "spin parallel to the slip gives no lift"
    assert abs(force[2, 0]) > 0 and np.all(force[2, 1:] == 0), "out-of-plane lift must be kept"


#: A shear that is linear in y on each half of the box and periodic across
#: the cyclic y sides (a triangle wave): interior cells of each half see an
#: exact Gauss gradient dUz/dy = +-SHEAR
SHEAR_BOX = PeriodicBox(width=0.24, height=0.08, ny=12, nz=4)
SHEAR = 20.0
SHEAR_CELLS_Y = (1, 2, 3, 4, 7, 8, 9, 10)      # away from the two kinks


def shear_gas() -> tuple[np.ndarray, callable]:
    centres = cell_centres(SHEAR_BOX)
    w = SHEAR_BOX.width

    def velocity(y):
        y = np.asarray(y, dtype=float)
        tri = np.where(y < w / 2, y, w - y)
        return np.stack([np.zeros_like(y), np.full_like(y, 0.3), SHEAR * tri - 1.2], axis=-1)

    return velocity(centres[:, 1]), velocity


def shear_parcels():
    hy, hz = SHEAR_BOX.width / SHEAR_BOX.ny, SHEAR_BOX.height / SHEAR_BOX.nz
    y = (np.array(SHEAR_CELLS_Y) + 0.5) * hy
    z = (np.arange(len(y)) % SHEAR_BOX.nz + 0.5) * hz
    dudy = np.where(y < SHEAR_BOX.width / 2, SHEAR, -SHEAR)
    return mid_plane(len(y), SHEAR_BOX, y, z), dudy


def test_saffman_lift_in_a_linear_shear(tmp_case):
    d, dt = 200e-6, 1e-4
    gas_cells, velocity = shear_gas()
    positions, dudy = shear_parcels()
    n = len(positions)
    U0 = np.zeros((n, 3))
    settings = CloudSettings(forces={"SaffmanLift": None}, max_co=1.0)
    result = run_cloud(tmp_case, SHEAR_BOX, settings, positions, U0, d, end_time=dt, delta_t=dt,
                       gas_velocity=gas_cells)
    force = measured_force(tmp_case, d, dt, U0)
    u_rel = velocity(positions[:, 1]) - U0
    assert np.any(u_rel[:, 2] > 0) and np.any(u_rel[:, 2] < 0)
    expected = np.array([saffman_force(d, u_rel[i, 2], dudy[i]) for i in range(n)])
    errors = relative_errors(force, expected)
    signs = np.sign(force[:, 1]) == np.sign(u_rel[:, 2] * dudy)
    report("Saffman lift, linear shear", errors.max(), result.wall_time, n_parcels=n)
    assert errors.max() < 1e-6
    assert np.all(signs) and np.all(force[:, [0, 2]] == 0), "Eq. 7 acts along the horizontal only"


def test_magnus_and_saffman_with_the_gas_vorticity(tmp_case):
    """Both lifts on spinning and non-spinning parcels in the shear:
    omega_R = omega - curl(u)/2 (Eq. 5) with curl(u) = (dUz/dy, 0, 0)."""
    d, dt = 200e-6, 1e-4
    gas_cells, velocity = shear_gas()
    positions, dudy = shear_parcels()
    n = len(positions)
    U0 = np.zeros((n, 3))
    omega0 = np.zeros((n, 3))
    omega0[1::2] = [[25.0, -40.0, 15.0]]
    settings = CloudSettings(forces={"MagnusLift": None, "SaffmanLift": None}, max_co=1.0)
    result = run_cloud(tmp_case, SHEAR_BOX, settings, positions, U0, d, omega=omega0, end_time=dt,
                       delta_t=dt, gas_velocity=gas_cells)
    force = measured_force(tmp_case, d, dt, U0)
    u_rel = velocity(positions[:, 1]) - U0
    expected = np.array([
        magnus_force(d, u_rel[i], omega0[i] - 0.5 * np.array([dudy[i], 0.0, 0.0]))
        + saffman_force(d, u_rel[i, 2], dudy[i])
        for i in range(n)
    ])
    errors = relative_errors(force, expected)
    report("Magnus + Saffman lift with gas vorticity", errors.max(), result.wall_time)
    assert errors.max() < 1e-6


# --------------------------------------------------------------------------
# Stiff: time step 100 x the relaxation time
# --------------------------------------------------------------------------

#: Cells far larger than a stiff step's travel: with maxCo = 1 a time step
#: of 100 relaxation times is then one single integration step
STIFF_BOX = PeriodicBox(width=8000.0, height=8000.0, ny=2, nz=2, thickness=4000.0)


@pytest.mark.parametrize("d, max_co", [(10e-6, 1.0), (10e-6, 0.3), (61.3e-6, 1.0), (200e-6, 1.0), (500e-6, 1.0)])
def test_stiff_step_reaches_and_holds_terminal_velocity(tmp_case, d, max_co):
    """dt = 100 tau (tau = v_t/g', the Stokes m/(3 pi mu d) for 10 um):
    every written step on the terminal velocity, no overshoot, from rest,
    from faster, from upward and from sideways; the spin (viscous torque,
    dt = 333 spin times for 10 um) goes to zero without changing sign.
    For 10 um (Stokes range, constant coefficient) this is the analytical
    scheme alone; for the larger particles the drag coefficient changes
    with Re and it is the stiff-step coefficient of SpinningParcel that
    keeps the step from passing the terminal velocity."""
    v_t = terminal_velocity(d)
    tau = v_t / buoyant_gravity()
    tau_spin = RHO_P * d * d / (60 * MU)
    dt = 100 * tau
    U0 = np.array([
        [0.0, 0.0, 0.0],
        [0.0, 0.0, -3 * v_t],     # three times faster than terminal, downward
        [0.0, 0.0, 2 * v_t],      # upward
        [v_t, -v_t, 0.0],         # out-of-plane and horizontal
    ])
    omega_scale = 0.5 * 4 * NU / d**2    # Re_r = 0.5
    omega0 = np.array([[1.0, -2.0, 0.5]] * len(U0)) * omega_scale
    n = len(U0)
    settings = CloudSettings(forces=FORCES_FALL, torque_model="viscousTorque", max_co=max_co)
    if max_co == 1.0:
        box, n_steps = STIFF_BOX, 8
        start = mid_plane(n, box, 2000.0 + 10 * np.arange(n), 6000.0)
        assert (3 + n_steps) * v_t * dt < 1900, "the parcels must stay in their cell"
    else:
        box, n_steps = BOX, 30
        start = mid_plane(n, box, [0.0375, 0.0875, 0.1375, 0.1875], 0.1375)
    result = run_cloud(tmp_case, box, settings, start, U0, d, omega=omega0, end_time=n_steps * dt,
                       delta_t=dt, write_interval=dt)
    times = written_times(tmp_case)
    assert len(times) == n_steps
    U = np.array([parcel_field(tmp_case, x, "U") for x in times])      # (nt, n, 3)
    omega = np.array([parcel_field(tmp_case, x, "omega") for x in times])
    target = np.array([0.0, 0.0, -v_t])
    error = np.max(np.abs(U - target)) / v_t
    overshoot = max(0.0, np.max(-U[..., 2] - v_t) / v_t)
    spin = np.max(np.linalg.norm(omega, axis=-1)) / np.linalg.norm(omega0[0])
    sign_flips = np.any(omega * omega0 < 0)
    report(f"stiff d={d * 1e6:.1f}um dt=100tau maxCo={max_co}", error, result.wall_time, overshoot=overshoot,
           spin_left=spin, dt_over_tau_spin=dt / tau_spin, Re_t=RHO_F * v_t * d / MU)
    assert np.all(np.isfinite(U)) and np.all(np.isfinite(omega))
    assert error < 1e-9, "every written step must sit on the terminal velocity"
    assert overshoot < 1e-9
    assert spin < 1e-12 and not sign_flips


# --------------------------------------------------------------------------
# Out-of-plane velocity on the 2D mesh
# --------------------------------------------------------------------------

def test_out_of_plane_velocity_decays_only_by_drag(tmp_case):
    d = 200e-6
    U0 = np.array([[1.0, 0.0, 0.0], [0.6, 0.8, 0.0], [0.3, 0.0, -0.4]])
    n = len(U0)
    settings = CloudSettings(forces={"MorsiAlexanderDrag": None})
    start = mid_plane(n, BOX, [0.0375, 0.1125, 0.1625], [0.0625, 0.1375, 0.1875])
    end_time, dt = 0.3, 1e-3
    result = run_cloud(tmp_case, BOX, settings, start, U0, d, end_time=end_time, delta_t=dt,
                       write_interval=0.02)
    times = written_times(tmp_case)
    t = np.array([float(x) for x in times])
    U = np.array([parcel_field(tmp_case, x, "U") for x in times])
    X = np.array([parcel_positions(tmp_case, x) for x in times])
    errors, plane = [], 0.0
    for i in range(n):
        # In still gas the drag keeps the direction: a 1D problem in the speed
        speed0 = np.linalg.norm(U0[i])
        sol = solve_ivp(lambda _, s: [-drag_rate(d, s[0]) * s[0]], (0, t[-1]), [speed0], t_eval=t,
                        rtol=1e-12, atol=1e-14)
        exact = sol.y[0][:, None] * U0[i] / speed0
        errors.append(np.max(np.abs(U[:, i] - exact)) / speed0)
        plane = max(plane, np.max(np.abs(X[:, i, 0] - 0.5 * BOX.dx)))
        assert np.all(np.sign(U[:, i, 0]) == np.sign(U0[i, 0])), "x velocity must be kept"
    error = max(errors)
    report("out-of-plane velocity vs 1D drag solution", error, result.wall_time, off_plane=plane,
           Ux_end=U[-1, 0, 0], Ux_exact_end=solve_ivp(lambda _, s: [-drag_rate(d, s[0]) * s[0]], (0, t[-1]),
                                                      [1.0], rtol=1e-12).y[0, -1])
    # First-order (frozen Re over a sub-step of at most maxCo dt) against exact
    assert error < 5e-4
    assert plane < 1e-12, "the parcel must stay on the mid-plane"
    # The in-plane parcel really moved in y and z (tracking is not frozen)
    assert abs(X[-1, 1, 1] - start[1, 1]) > 0.05


# --------------------------------------------------------------------------
# Convergence of the integration (from rest toward terminal velocity)
# --------------------------------------------------------------------------

#: Cells much larger than the distance travelled and maxCo = 1: one time
#: step is one integration step
CONVERGENCE_BOX = PeriodicBox(width=20.0, height=20.0, ny=2, nz=2, thickness=1.0)


def accelerating_fall_error(case: Path, d: float, end_time: float, n_steps: int, scheme: str):
    """Error of the velocity at end_time against solve_ivp; cloud wall time."""
    settings = CloudSettings(forces=FORCES_FALL, integration=scheme, max_co=1.0)
    box = CONVERGENCE_BOX
    result = run_cloud(case, box, settings, mid_plane(1, box, 5.0, 15.0), np.zeros((1, 3)), d,
                       end_time=end_time, delta_t=end_time / n_steps)
    (time_name,) = written_times(case)[-1:]
    v = -parcel_field(case, time_name, "U")[0, 2]
    exact = solve_ivp(lambda _, w: [buoyant_gravity() - drag_rate(d, w[0]) * w[0]], (0, end_time), [0.0],
                      rtol=1e-12, atol=1e-14).y[0, -1]
    return abs(v - exact) / exact, cloud_wall_time(result.log), result.wall_time


def test_convergence_order_analytical_and_euler(tmp_path):
    d, end_time = 200e-6, 0.1
    steps = (4, 8, 16, 32)
    table = {}
    for scheme in ("analytical", "Euler"):
        errors = []
        for n in steps:
            error, _, wall = accelerating_fall_error(tmp_path / f"{scheme}{n}", d, end_time, n, scheme)
            errors.append(error)
        orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
        table[scheme] = (errors, orders)
        report(f"convergence {scheme}", errors[-1], wall, order_min=orders.min(), order_max=orders.max(),
               error_coarse=errors[0])
        assert np.all(np.diff(errors) < 0), f"{scheme}: the error must fall with dt"
        assert 0.8 < orders.min() and orders.max() < 1.3, f"{scheme}: first order expected, got {orders}"
    assert np.all(np.array(table["analytical"][0]) < np.array(table["Euler"][0]))


# --------------------------------------------------------------------------
# Nothing computed for lift and torque that are not selected
# --------------------------------------------------------------------------

def test_unselected_lift_and_torque_cost_nothing(tmp_path):
    STEPS = 50  # noqa: N806
    box = PeriodicBox(width=0.2, height=0.25, ny=16, nz=20)
    rng = np.random.default_rng(3)
    n = 5000
    positions = mid_plane(n, box, rng.uniform(0, box.width, n), rng.uniform(0, box.height, n))
    U0 = rng.normal(0.0, 0.1, (n, 3))
    omega0 = rng.normal(0.0, 100.0, (n, 3))
    centres = cell_centres(box)
    gas = np.zeros((box.n_cells, 3))
    gas[:, 2] = 0.5 + 0.3 * np.sin(2 * np.pi * centres[:, 1] / box.width)
    configurations = {
        "without": CloudSettings(forces=FORCES_FALL, torque_model="none"),
        "with": CloudSettings(forces={**FORCES_FALL, "MagnusLift": None, "SaffmanLift": None},
                              torque_model="viscousTorque"),
    }
    counts, logs = {}, {}
    total = 0.0
    # one run each under callgrind, counting the instructions of the cloud's
    # steps: unlike seconds, they do not follow the shared machine's other jobs
    for name, settings in configurations.items():
        case = tmp_path / name
        result = run_cloud(case, box, settings, positions, U0, 61.3e-6, omega=omega0, end_time=STEPS * 1e-3,
                           delta_t=1e-3, gas_velocity=gas, debug_switches={"objectRegistry": 1},
                           wrapper=callgrind_wrapper(case / "callgrind.out"), timeout=1800)
        counts[name] = read_callgrind(case / "callgrind.out")
        logs[name] = result.log
        total += result.wall_time
    ratio = counts["with"].total / counts["without"].total

    def registered_in_loop(log: str) -> list[str]:
        """Objects registered during the cloud steps (from the cloud's
        "Solving" line to its report), not by the writes between steps."""
        steps = re.findall(r"^Solving 2-D cloud.*?^Cloud: ", log, flags=re.M | re.S)
        assert len(steps) == STEPS
        return re.findall(r"objectRegistry::checkIn : \S+ : checking in (\S+)", "".join(steps))

    without, with_ = registered_in_loop(logs["without"]), registered_in_loop(logs["with"])
    report("no lift/torque selected: cloud step cost", 0.0, total, instructions_without=counts["without"].total,
           instructions_with=counts["with"].total, ratio=ratio, registered_without=len(without),
           registered_with=len(with_))
    # The positive control: with the lifts and torque the gas curl and
    # gradient are computed and registered once per step...
    assert with_.count("curlUc") == STEPS and with_.count("gradUc") == STEPS
    # ...without them the cloud step registers (allocates) no field at all
    assert without == [], f"fields created without lift/torque: {sorted(set(without))}"
    # ...and none of their code runs in the cloud's steps
    assert counts["with"].models_run() == {"MagnusLift", "SaffmanLift", "viscousTorque"}
    assert not counts["without"].models_run()
    assert ratio > 1.2, "the cloud step without lift and torque must execute fewer instructions"


# --------------------------------------------------------------------------
# Bad input: non-zero exit and a FatalIOError naming dictionary/file and keyword
# --------------------------------------------------------------------------

def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, f"{old!r} not in {path}"
    path.write_text(text.replace(old, new, 1))


BAD_INPUTS = {
    # name: (settings changes, file edit (relative path, old, new) or None, names expected in the message)
    "unknown force": (dict(forces={"MorsiAlexanderDrag": None, "magnusLift": None}), None,
                      ["constant/cloudProperties.subModels.particleForces", "magnusLift"]),
    "unknown force keyword": (dict(forces={"SaffmanLift": {"horizonal": [0, 1, 0]}}), None,
                              ["particleForces.SaffmanLift", "horizonal"]),
    "horizontal along gravity": (dict(forces={"SaffmanLift": {"horizontal": [0, 0, 1]}}), None,
                                 ["particleForces.SaffmanLift", "horizontal"]),
    "unknown torque model": (dict(torque_model="viscosTorque"), None,
                             ["constant/cloudProperties.subModels", "viscosTorque"]),
    "missing rho0": ({}, ("constant/cloudProperties", "rho0", "rhoZero"),
                     ["constant/cloudProperties.constantProperties", "rho0"]),
    "missing muGas": ({}, ("constant/gasProperties", "muGas", "mu"), ["constant/gasProperties", "muGas"]),
    "missing rhoGas": ({}, ("constant/gasProperties", "rhoGas", "rho"), ["constant/gasProperties", "rhoGas"]),
    "negative rho0": (dict(rho0=-1780.0), None, ["constant/cloudProperties.constantProperties", "rho0"]),
    "negative diameter": ({}, ("0/lagrangian/cloud/d", "\n0.0001\n", "\n-0.0001\n"),
                          ["0/lagrangian/cloud/d", "d = -0.0001"]),
    "negative parcel density": ({}, ("0/lagrangian/cloud/rho", "\n1780\n", "\n-1780\n"),
                                ["0/lagrangian/cloud/rho", "rho = -1780"]),
}


@pytest.mark.parametrize("name", list(BAD_INPUTS))
def test_bad_input_stops_with_fatal_io_error(tmp_case, name):
    changes, edit, expected = BAD_INPUTS[name]
    settings = CloudSettings(**{"forces": {"MorsiAlexanderDrag": None}, **changes})
    box = PeriodicBox(width=0.2, height=0.25, ny=4, nz=4)
    write_cloud_case(tmp_case, box, settings, end_time=1e-3, delta_t=1e-3)
    positions = mid_plane(2, box, [0.03, 0.13], 0.07)
    write_cloud(tmp_case, "0", positions, box.cell_of(positions[:, 1], positions[:, 2]), np.zeros((2, 3)),
                1e-4, RHO_P, 1.0)
    if edit:
        _edit(tmp_case / edit[0], edit[1], edit[2])
    result = run_foam(tmp_case, "dsmcCloudFoam", timeout=120, check=False)
    message = result.log[result.log.find("FOAM FATAL"):]
    report(f"bad input: {name}", float(result.returncode == 0), result.wall_time, returncode=result.returncode)
    assert result.returncode != 0
    assert "FOAM FATAL IO ERROR" in result.log, message[:800]
    for text in expected:
        assert text in message, f"{text!r} missing from:\n{message[:800]}"

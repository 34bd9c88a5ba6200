"""gelmech.dem: the DEM system through its NumPy views, against physics computed here: energy of an undamped
head-on pair (velocity Verlet's bound for a harmonic contact), its contact time (half a period of the contact
spring), momentum conservation of a damped, frictional, attractive cluster, the drag decay and equipartition of
the Langevin thermostat; and the views themselves (same memory, writes reach the C++ state, owner kept alive)."""
import gc
import math

import numpy as np
import pytest

from gelmech import dem


def check(err, tol, what):
    assert np.all(err <= tol), f"{what}: {err} > {tol}"


def head_on(dt, speed=0.1, gap=0.05):
    return dem.System([[0, 0, 0], [1 + gap, 0, 0]], radii=0.5, masses=1.0,
                      velocities=[[speed / 2, 0, 0], [-speed / 2, 0, 0]], dt=dt, gamma_n=0.0, F0=0.0, mu=0.5)


def pair_energy(s):
    """Kinetic + Hookean spring energy k_n delta^2 / 2 from the views (not from the library's energies())."""
    x, v = s.x, s.v
    delta = max(0.0, 1.0 - np.linalg.norm(x[1] - x[0]))
    return 0.5 * np.sum(s.mass[:, None] * v * v) + 0.5 * 1.0 * delta * delta


@pytest.mark.parametrize("dt", [0.02, 0.01])
def test_undamped_head_on_pair_conserves_energy(dt):
    s = head_on(dt)
    E0 = pair_energy(s)
    omega = math.sqrt(1.0 / 0.5)          # k_n / m_eff, m_eff = m/2
    worst, steps_in_contact, max_overlap = 0.0, 0, 0.0
    for _ in range(int(20 / dt)):
        s.step()
        worst = max(worst, abs(pair_energy(s) - E0) / E0)
        overlap = 1.0 - np.linalg.norm(s.x[1] - s.x[0])
        if overlap > 0:
            steps_in_contact += 1
            max_overlap = max(max_overlap, overlap)
    # Velocity Verlet on a harmonic spring conserves x^2 w^2 (1 - (w dt)^2/4) + v^2: the true energy of the contact
    # swings by (w dt)^2/4 of E; the kink of the force at touch-down adds O((w dt)^3). Bound: (w dt)^2/4 x 1.1.
    check(worst, 1.1 * (omega * dt) ** 2 / 4, "energy drift")
    assert worst > 0  # the check is not vacuous: the particles did collide
    # The contact lasts half a period, pi/w (to a step at each end), with amplitude v_rel/w ((w dt)^2 relative).
    check(abs(steps_in_contact * dt - math.pi / omega), 2 * dt, "contact time")
    check(abs(max_overlap - 0.1 / omega) / (0.1 / omega), (omega * dt) ** 2, "largest overlap")
    # after separation: equal and opposite velocities, reversed
    check(abs(s.v[0, 0] + 0.05) / 0.05, 1.1 * (omega * dt) ** 2 / 4, "outgoing speed")


def cluster(n=40, seed=7):
    rng = np.random.default_rng(seed)
    pts = []
    while len(pts) < n:
        p = rng.uniform(0, 4.0, 3)
        if all(np.linalg.norm(p - q) > 0.97 for q in pts):   # slight overlaps: contacts from the start
            pts.append(p)
    x = np.array(pts)
    v = rng.normal(0, 0.05, x.shape)
    w = rng.normal(0, 0.1, x.shape)
    m = rng.uniform(0.8, 1.2, n)
    r = rng.uniform(0.45, 0.55, n)
    return x, v, w, m, r


def test_momentum_is_conserved():
    x, v, w, m, r = cluster()
    s = dem.System(x, radii=r, masses=m, velocities=v, omegas=w, F0=0.02, gamma_n=0.5, gamma_t=0.1, mu=0.5, mu_r=0.5)
    p0 = (s.mass[:, None] * s.v).sum(axis=0)
    scale = np.sum(s.mass[:, None] * np.abs(s.v))
    s.step(2000)
    assert s.contact_numbers().sum() > 0
    p = (s.mass[:, None] * s.v).sum(axis=0)
    # Newton's third law pair by pair: the total changes only by rounding, ~n eps per step on forces of O(scale);
    # docs/dem.md measured ~1e-15 after 2000 steps and tests 1e-12.
    check(np.max(np.abs(p - p0)) / scale, 1e-12, "momentum")
    # the system's own energy report sees the springs the views do
    e = s.energies()
    check(abs(e["elastic"] - (e["normal"] + e["tangential"] + e["rolling"])), 1e-15, "elastic sum")


def test_views_are_the_cpp_storage():
    s = dem.System([[0, 0, 0], [3, 0, 0]], dt=0.01, F0=0.0, gamma_n=0.0)
    x = s.x
    ptr = x.__array_interface__["data"][0]
    assert s.x.__array_interface__["data"][0] == ptr and s.f.__array_interface__["data"][0] != ptr
    assert x.shape == (2, 3) and x.dtype == np.float64 and x.base is not None
    s.step(5)
    assert np.array_equal(x, s.x)                      # the old view sees the new state: no copy
    # write a position through the view: particle 1 now overlaps particle 0 by 0.1
    x[1] = [0.9, 0.0, 0.0]
    s.rebuild()
    assert list(s.contact_numbers()) == [1, 1]
    # the C++ force of that state: Hooke k_n delta along the normal, no damping, no attraction
    check(abs(s.f[1, 0] - 0.1), 1e-15, "force after the write")
    check(abs(s.f[0, 0] + 0.1), 1e-15, "reaction")
    assert s.contacts()["overlap"][0] == pytest.approx(0.1, rel=1e-14)
    with pytest.raises(ValueError):
        s.f[0, 0] = 1.0                                # forces are read-only
    v = s.v
    v[0, 1] = 0.25                                     # velocities are writable
    assert s.v[0, 1] == 0.25
    del s
    gc.collect()
    assert v[0, 1] == 0.25 and x[1, 0] == 0.9          # the views keep the system alive


def test_sorting_permutes_rows_in_place():
    x, v, w, m, r = cluster(30, seed=3)
    s = dem.System(x, radii=0.5, velocities=v * 10, ids=np.arange(100, 130), sort_every=1, skin=0.05, mu=0.0, mu_r=0.0)
    view = s.x
    ptr = view.__array_interface__["data"][0]
    s.step(3000)
    assert s.rebuilds > 2
    ids = s.ids.copy()
    assert sorted(ids) == list(range(100, 130))
    assert view.__array_interface__["data"][0] == ptr   # same memory, rows reordered
    for k in (100, 115, 129):
        assert s.index_of(k) == int(np.nonzero(ids == k)[0][0])


def test_drag_decay():
    tau, dt = 5.0, 0.01
    s = dem.LangevinSystem([[0, 0, 0]], velocities=[[1.0, 0, 0]], kT=0.0, damp=tau, dt=dt)
    n = 500
    s.step(n)
    t = n * dt
    ref = math.exp(-t / tau)
    # the drag enters the two half kicks of each step: second order, each step off by O((dt/tau)^3), so
    # (t/tau)(dt/tau)^2 bounds the sum (4e-6 here; measured 1.7e-7).
    check(abs(s.v[0, 0] - ref) / ref, (t / tau) * (dt / tau) ** 2, "v(t) = v0 exp(-t/tau)")


def test_langevin_equipartition():
    n = 400
    g = np.arange(n)
    x = np.stack([(g % 20) * 3.0, (g // 20) * 3.0, np.zeros(n)], axis=1)   # far apart: no contacts
    kT, tau, dt = 1e-3, 1.0, 0.01
    s = dem.LangevinSystem(x, kT=kT, damp=tau, dt=dt, seed=11)
    s.step(1000)                                   # 10 tau to equilibrate
    samples = []
    for _ in range(40):
        s.step(100)                                # one tau between samples: nearly independent
        samples.append(np.mean(s.mass[:, None] * s.v**2))
    # <m v_k^2> = kT per component. Sampling: 40 x 400 x 3 ~ 5e4 nearly independent values -> ~0.6 % rms;
    # the noise is applied per step (dt/tau = 1 %): a bias of order dt/(2 tau). Tolerance 3 %.
    check(abs(np.mean(samples) / kT - 1), 0.03, "equipartition")


def test_errors_name_parameter_and_value():
    with pytest.raises(ValueError, match=r"radius = -1 must be finite and > 0"):
        dem.System([[0, 0, 0]], radii=-1.0, dt=0.01)
    with pytest.raises(ValueError, match=r"positions.shape = \(3, 2\) must be \(n, 3\)"):
        dem.System(np.zeros((3, 2)), dt=0.01)
    with pytest.raises(ValueError, match=r"mode\[1\] = sliding must be free, frozen or prescribed"):
        dem.System([[0, 0, 0], [2, 0, 0]], mode=["free", "sliding"], dt=0.01)
    with pytest.raises(ValueError, match=r"box_lo = None must be given for a periodic box"):
        dem.System([[0, 0, 0]], periodic=(True, True, False), dt=0.01)
    with pytest.raises(ValueError, match=r"dt = 5"):
        dem.System([[0, 0, 0], [2, 0, 0]], dt=5.0)
    with pytest.raises(ValueError, match=r"group\[0\] = 1.5 must be a 32-bit integer"):
        dem.System([[0, 0, 0]], group=1.5, dt=0.01)
    with pytest.raises(ValueError, match=r"kT = -1 must be finite and >= 0"):
        dem.LangevinSystem([[0, 0, 0]], kT=-1.0, damp=1.0, dt=0.01)

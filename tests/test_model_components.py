"""Force laws of single components against their closed forms, called directly
(the compiled kernels are plain functions of body positions and velocities)."""
import math

import numpy as np
import pytest

from model.components import contact, soft_tissue_coupling, torque_generator
from model.components.kernel_tools import body_states


def one_body(x=0.0, y=0.0, angle=0.0, vx=0.0, vy=0.0, omega=0.0):
    return body_states([[x, y, angle]]), np.array([[vx, vy, omega]])


def run_contact(y, vy, vx=0.0, anchor=0.0, a=1e9, b=2.5, c=1e5, d=1.0, mu=0.5, kt=1e5, ct=100.0):
    pos, vel = one_body(x=0.01, y=y, angle=-math.pi / 2, vx=vx, vy=vy)
    # no bottoming, no hysteresis, no gap, the whole law
    p = np.array([0.0, 0.0, 0.0, a, b, c, d, mu, kt, ct, 0.02, 0.0, 2.0, 0.0, 0.0, 0.05, 0.0, 1.0])
    wrench, dxs, out = np.zeros((1, 3)), np.zeros(1), np.zeros(4)
    energy, power = contact.kernel(p, 0.0, pos, vel, np.array([anchor]), wrench, dxs, out)
    return wrench, dxs, out, energy, power


def test_contact_normal_law_while_compressing():
    x, rate = 0.004, 1.5
    wrench, _, out, energy, _ = run_contact(-x, -rate)
    expected = 1e9 * x ** 2.5 + 1e5 * x * rate
    assert out[1] == pytest.approx(expected) and wrench[0, 1] == pytest.approx(expected)
    assert energy == pytest.approx(1e9 * x ** 3.5 / 3.5)


def test_contact_never_pulls_on_fast_rebound():
    wrench, _, out, energy, power = run_contact(-0.001, vy=+5.0)   # a x^b + c x^d x' < 0
    assert out[1] == 0.0 and wrench[0, 1] == 0.0
    assert power == pytest.approx(-1e9 * 0.001 ** 2.5 * 5.0)        # the spring's work is lost


def test_contact_is_zero_in_the_air_and_the_touch_point_follows():
    wrench, dxs, out, energy, _ = run_contact(+0.001, vy=-1.0, vx=0.7)
    assert np.all(wrench == 0.0) and energy == 0.0
    assert dxs[0] == pytest.approx(0.7)


def test_friction_spring_damper_and_coulomb_limit():
    _, dxs, out, _, _ = run_contact(-0.004, -0.1, vx=0.02, anchor=0.0, mu=10.0)
    assert out[0] == pytest.approx(-(1e5 * 0.01 + 100.0 * 0.02))              # below the limit
    assert dxs[0] == 0.0
    _, _, out, _, _ = run_contact(-0.004, -0.1, vx=0.02, anchor=-1.0, mu=0.3)
    assert out[0] == pytest.approx(-0.3 * out[1])                              # saturated


def test_torque_generator_law():
    pos = body_states([[0.0, 0.0, 0.3], [0.0, 0.0, 0.5]])      # proximal, distal
    vel = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 3.0]])
    k, c, tau0, reference = 400.0, 2.0, 15.0, 0.1
    p = np.array([0.0, 1.0, k, c, tau0, reference, 0.0, 0.0, 1.0, 0.0, 0.03])     # no ramp, no reflex
    wrench, out = np.zeros((2, 3)), np.zeros(1)
    energy, _ = torque_generator.kernel(p, 0.0, pos, vel, np.zeros(0), wrench, np.zeros(0), out)
    expected = tau0 - k * (0.2 - reference) - c * 2.0
    assert out[0] == pytest.approx(expected)
    assert wrench[1, 2] == pytest.approx(expected) and wrench[0, 2] == pytest.approx(-expected)
    assert energy == pytest.approx(0.5 * k * 0.1 ** 2)
    # the reflex: -G z2 added, its two lags of D/2 driven by the joint rate (2 rad/s here)
    gain, delay, z1, z2 = 30.0, 0.04, 0.5, 0.2
    reflex = p.copy()
    reflex[9], reflex[10] = gain, delay
    wrench, out, dxs = np.zeros((2, 3)), np.zeros(1), np.zeros(2)
    _, power = torque_generator.kernel(reflex, 0.0, pos, vel, np.array([z1, z2]), wrench, dxs, out)
    assert out[0] == pytest.approx(expected - gain * z2)
    assert dxs == pytest.approx([(2.0 - z1) / (delay / 2), (z1 - z2) / (delay / 2)])
    assert power == pytest.approx((expected - gain * z2 + k * 0.1) * 2.0)     # all but the spring's share


@pytest.mark.parametrize("rest", [(0.0, 0.0), (0.08, -0.05)])
def test_coupling_force_in_the_bone_frame_and_zero_net_moment(rest):
    """A rider displaced by (d_ax, d_tr) from its rest position (bone COM + rest
    offset, bone frame) feels -(k d_ax e + k d_tr n) at each attachment; the
    pair's net force and moment vanish; at its rest position nothing acts."""
    angle = 0.4
    e = np.array([math.sin(angle), math.cos(angle)])
    n = np.array([math.cos(angle), -math.sin(angle)])
    bone = np.array([0.2, 0.5])
    k_ax, k_tr = 2e4, 3e4
    p = np.array([0.0, 1.0, -0.2, 0.2, *rest, k_ax, 0.0, 0.0, k_tr, 0.0, 0.0])

    def forces(shift, tilt):
        soft = bone + rest[0] * e + rest[1] * n + shift
        pos = body_states([[*bone, angle], [*soft, angle + tilt]])
        wrench = np.zeros((2, 3))
        energy, _ = soft_tissue_coupling.kernel(p, 0.0, pos, np.zeros((2, 3)), np.zeros(0), wrench, np.zeros(0),
                                                np.zeros(0))
        return pos, wrench, energy

    _, at_rest, energy = forces(np.zeros(2), 0.0)
    assert np.all(np.abs(at_rest) < 1e-9) and energy < 1e-20          # rounding of the rest point only
    pos, wrench, energy = forces(0.01 * e + 0.004 * n, 0.02)
    # small rotation: the attachment displacements average to the COM shift
    expected = -2 * (k_ax * 0.01 * e + k_tr * 0.004 * n)
    np.testing.assert_allclose(wrench[1, :2], expected, rtol=2e-3)
    np.testing.assert_allclose(wrench[0, :2], -wrench[1, :2], atol=1e-9)
    # the tilt swings the attachments by -+ 0.2 m x 0.02 rad across the axis
    assert energy == pytest.approx(k_ax * 0.01 ** 2 + k_tr * (0.004 ** 2 + (0.2 * 0.02) ** 2), rel=1e-2)
    # net clockwise moment about the origin: tau + F.(y, -x) summed over both bodies
    moment = sum(wrench[i, 2] + wrench[i, 0] * pos[i, 1] - wrench[i, 1] * pos[i, 0] for i in range(2))
    assert abs(moment) < 1e-9


def settle_contact(start, end, h, anchor):
    """contact.settle for a body moving from ``start`` to ``end`` (each
    ((x, y, angle), (vx, vy, omega))) in a step of h [s]; the point is the COM."""
    p = np.array([0.0, 0.0, 0.0, 1e9, 2.5, 1e5, 1.0, 0.5, 1e5, 100.0, 0.02, 0.0, 2.0, 0.0, 0.0, 0.05, 0.0, 1.0])
    xs = np.array([anchor])
    changed = contact.settle(p, *one_body(*start[0], *start[1]), *one_body(*end[0], *end[1]), h, xs)
    return xs[0], changed


def test_touch_point_is_put_on_the_point_in_the_air():
    """Whatever it carried from the last contact, an airborne point's touch point is the point."""
    xs, changed = settle_contact(((0.30, -0.001, 0.0), (1.0, 1.0, 0.0)),
                                 ((0.31, 0.009, 0.0), (1.0, 1.0, 0.0)), 0.01, anchor=0.25)
    assert xs == pytest.approx(0.31) and not changed


def test_touch_point_is_where_the_point_crossed_the_ground_during_the_step():
    """Straight-line motion (its cubic interpolant is exact): from height 3 mm at
    -1.5 m/s it crosses zero after 2 ms, at x = 0.10 + 0.8 * 0.002."""
    h, vx, vy = 0.005, 0.8, -1.5
    xs, changed = settle_contact(((0.10, 0.003, 0.0), (vx, vy, 0.0)),
                                 ((0.10 + vx * h, 0.003 + vy * h, 0.0), (vx, vy, 0.0)), h, anchor=0.104)
    assert xs == pytest.approx(0.10 + vx * 0.002, abs=1e-12) and changed


def test_touch_point_stays_while_in_contact_even_when_sliding():
    xs, changed = settle_contact(((0.10, -0.004, 0.0), (0.8, 0.0, 0.0)),
                                 ((0.14, -0.004, 0.0), (0.8, 0.0, 0.0)), 0.05, anchor=0.02)
    assert xs == 0.02 and not changed


def contact_row(bottoming=(0.0, 2.0, 0.0), hysteresis=(0.0, 0.05), a=1e9, b=2.5, c=1e5):
    return np.array([0.0, 0.0, 0.0, a, b, c, 1.0, 0.5, 1e5, 100.0, 0.02, *bottoming, *hysteresis, 0.0, 1.0])


def contact_at(p, y, vy):
    pos, vel = one_body(x=0.01, y=y, angle=-math.pi / 2, vy=vy)
    wrench, out = np.zeros((1, 3)), np.zeros(4)
    energy, power = contact.kernel(p, 0.0, pos, vel, np.array([0.01]), wrench, np.zeros(1), out)
    return out[1], energy, power


def test_bottoming_adds_k_b_beyond_the_onset_and_stores_its_energy():
    k_b, p_b, onset, x, rate = 3e9, 2.0, 0.004, 0.006, 0.8
    force, energy, power = contact_at(contact_row(bottoming=(k_b, p_b, onset)), -x, -rate)
    elastic = 1e9 * x ** 2.5 + k_b * (x - onset) ** 2
    assert force == pytest.approx(elastic + 1e5 * x * rate)
    assert energy == pytest.approx(1e9 * x ** 3.5 / 3.5 + k_b * (x - onset) ** 3 / 3)
    assert power == pytest.approx(-1e5 * x * rate * rate)            # only the damper is non-conservative
    below, _, _ = contact_at(contact_row(bottoming=(k_b, p_b, 0.01)), -x, -rate)
    assert below == pytest.approx(1e9 * x ** 2.5 + 1e5 * x * rate)  # nothing before the onset


def test_hysteresis_softens_unloading_only():
    """Compressing fast (x' = 40 v) the pad is nearly its loading self; unloading
    fast it is (1 - h) of it, and the missing force is non-conservative power."""
    h, v, x = 0.4, 0.05, 0.005
    p = contact_row(hysteresis=(h, v), c=0.0)
    elastic = 1e9 * x ** 2.5
    loading, _, loading_power = contact_at(p, -x, -40 * v)
    unloading, energy, power = contact_at(p, -x, +40 * v)
    assert loading == pytest.approx(elastic, rel=1e-30 + 1e-12 + h * 0.5 * (1 - math.tanh(40)))
    assert unloading == pytest.approx((1 - h) * elastic, rel=1e-12)
    assert energy == pytest.approx(elastic * x / 3.5)                 # the stored part is unchanged
    assert power == pytest.approx((unloading - elastic) * 40 * v)     # F_actual - F_conservative, times y'
    assert contact_at(p, -x, 0.0)[0] == pytest.approx((1 - h / 2) * elastic)    # the step's midpoint


@pytest.mark.parametrize("t, scale", [(0.0, 0.3), (0.01, 0.3 + 0.7 * 0.5), (0.02, 1.0), (0.05, 1.0)])
def test_torque_activation_ramps_from_its_touchdown_fraction(t, scale):
    pos = body_states([[0.0, 0.0, 0.3], [0.0, 0.0, 0.5]])
    vel = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 3.0]])
    k, c, tau0, reference = 400.0, 2.0, 15.0, 0.1
    p = np.array([0.0, 1.0, k, c, tau0, reference, 0.0, 0.02, 0.3, 0.0, 0.03])    # ramp 20 ms from 30 %, no reflex
    out = np.zeros(1)
    energy, power = torque_generator.kernel(p, t, pos, vel, np.zeros(0), np.zeros((2, 3)), np.zeros(0), out)
    full = tau0 - k * (0.2 - reference) - c * 2.0
    assert out[0] == pytest.approx(scale * full)
    assert energy == pytest.approx(0.5 * k * 0.1 ** 2)
    assert power == pytest.approx((scale * full + k * 0.1) * 2.0)


def test_force_plate_step_response_is_the_second_order_closed_form():
    """A ground force stepping to 1000 N at t = 0: with an ideal amplifier the
    recorded force is 1000 (1 - e^(-zeta w t) (cos w_d t + zeta / sqrt(1 - zeta^2)
    sin w_d t)); with an ideal plate and the amplifier on, the Butterworth step
    response reaches 1000 N with its 4.3 % overshoot. The observer's own ODE
    (its derivative function) is integrated here with scipy."""
    from scipy.integrate import solve_ivp

    from model.components import force_plate

    def recorded(p, t_end=0.01):
        outputs = np.array([0.0, 1000.0, 0.25])            # fx, fy, x of one share

        def rhs(t, xs):
            dxs, out = np.zeros(12), np.zeros(3)
            force_plate.observe(p, t, outputs, xs, dxs, out)
            return dxs

        times = np.linspace(0.0, t_end, 401)
        solution = solve_ivp(rhs, (0.0, t_end), np.zeros(12), t_eval=times, rtol=1e-10, atol=1e-10)
        out = np.zeros(3)
        values = []
        for xs in solution.y.T:
            force_plate.observe(p, 0.0, outputs, xs, np.zeros(12), out)
            values.append(out.copy())
        return times, np.array(values)

    tau, zeta = 1.0 / (2 * math.pi * 400.0), 0.08
    times, values = recorded(np.array([tau, zeta, 0.0, 1.0, 0.0, 1.0, 2.0]))
    w, wd = 1.0 / tau, math.sqrt(1 - zeta ** 2) / tau
    expected = 1000.0 * (1 - np.exp(-zeta * w * times) * (np.cos(wd * times) + zeta / math.sqrt(1 - zeta ** 2)
                                                         * np.sin(wd * times)))
    np.testing.assert_allclose(values[:, 1], expected, atol=1e-6 * 1000.0)
    np.testing.assert_allclose(values[:, 2], 0.25 * expected, atol=1e-6 * 250.0)    # the moment channel
    assert np.all(values[:, 0] == 0.0)
    _, amplified = recorded(np.array([0.0, zeta, tau, 1.0, 0.0, 1.0, 2.0]))
    # zeta = 1/sqrt 2: overshoot exp(-pi); the 25 us samples see its peak to 1e-5
    assert amplified[:, 1].max() == pytest.approx(1000.0 * (1 + math.exp(-math.pi)), rel=2e-5)
    assert amplified[-1, 1] == pytest.approx(1000.0, rel=1e-3)


def test_a_contacts_gap_delays_it_and_its_share_scales_every_force():
    """gap g: the law sees the compression beyond g; share s: normal and friction force and the energy
    stored are s times the whole law's (p[16], p[17])."""
    pos, vel = one_body(x=0.01, y=-0.006, angle=-math.pi / 2, vx=0.3, vy=-1.5)
    whole = np.array([0.0, 0.0, 0.0, 1e9, 2.5, 1e5, 1.0, 0.5, 1e5, 100.0, 0.02, 0.0, 2.0, 0.0, 0.0, 0.05, 0.0, 1.0])
    gapped, shared = whole.copy(), whole.copy()
    gapped[16], shared[17] = 0.002, 0.3
    results = {}
    for name, p in (("whole", whole), ("gapped", gapped), ("shared", shared)):
        wrench, out = np.zeros((1, 3)), np.zeros(4)
        energy, _ = contact.kernel(p, 0.0, pos, vel, np.array([0.0]), wrench, np.zeros(1), out)
        results[name] = (out.copy(), energy)
    (whole_out, whole_energy), (gap_out, gap_energy), (share_out, share_energy) = (
        results["whole"], results["gapped"], results["shared"])
    assert gap_out[3] == pytest.approx(0.004) and whole_out[3] == pytest.approx(0.006)
    assert gap_out[1] == pytest.approx(1e9 * 0.004 ** 2.5 + 1e5 * 0.004 * 1.5)
    assert gap_energy == pytest.approx(1e9 * 0.004 ** 3.5 / 3.5)
    np.testing.assert_allclose(share_out[:2], 0.3 * whole_out[:2], rtol=1e-12)
    assert share_energy == pytest.approx(0.3 * whole_energy, rel=1e-12) and share_out[3] == whole_out[3]
    # settling: from 1 to 3 mm below the ground in a step, the gapped point touches down in it (at -2 mm)
    xs = np.array([0.5])
    changed = contact.settle(gapped, *one_body(0.10, -0.001, 0.0, 0.0, -1.0, 0.0),
                             *one_body(0.10, -0.003, 0.0, 0.0, -1.0, 0.0), 0.002, xs)
    assert changed and xs[0] == pytest.approx(0.10)
    xs = np.array([0.5])                             # the whole law's point was in contact already: it stays
    assert not contact.settle(whole, *one_body(0.10, -0.001, 0.0, 0.0, -1.0, 0.0),
                              *one_body(0.10, -0.003, 0.0, 0.0, -1.0, 0.0), 0.002, xs) and xs[0] == 0.5

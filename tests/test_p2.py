"""Paper 2: the multi-sine, the fuzzy scheduler, the controller on a linear plant, the arm's physics."""

import numpy as np
import pytest

from common.config import load_paper_config
from papers.p2_narx_fuzzy import experiments as ex
from papers.p2_narx_fuzzy.fuzzy import (
    ALPHA_RULES,
    ALPHA_SETS,
    ALPHA_UNIVERSE,
    CENTRES,
    GAIN_SETS,
    GAIN_UNIVERSE,
    KD_RULES,
    KP_RULES,
    LABELS,
    SCHEDULERS,
    TaskSpacePID,
    memberships,
    schedule,
)
from papers.p2_narx_fuzzy.narx import NarxPlant, free_run, regressors
from papers.p2_narx_fuzzy.plant import equilibrium, make_plant, tendon_geometry


@pytest.fixture
def cfg(repo):
    return load_paper_config(repo / "papers" / "p2_narx_fuzzy")


def test_multisine_has_the_spectrum_it_was_asked_for(cfg):
    c = {**cfg, "excitation": {**cfg["excitation"], "samples": 2**14}}
    q, f, A = ex.multisine(c, np.random.default_rng(0))
    dt = cfg["plant"]["sample_time_s"]
    n = len(q)
    window = np.hanning(n)
    spectrum = 2 * np.abs(np.fft.rfft((q[:, 0] - q[:, 0].mean()) * window)) / window.sum()
    freqs = np.fft.rfftfreq(n, dt)
    for fj, aj in zip(f[0], A[0], strict=True):
        k = np.argmin(np.abs(freqs - fj))
        assert spectrum[k - 2 : k + 3].max() == pytest.approx(aj, rel=0.1)
    lo, hi = cfg["excitation"]["min_frequency_hz"], cfg["excitation"]["max_frequency_hz"]
    assert np.all((f >= lo) & (f <= hi))
    far = (freqs > 2 * hi) & (freqs < 5 * hi)
    assert spectrum[far].max() < 0.02 * A[0].max()  # nothing outside the band


def centroid(shape, universe):
    return float((shape * universe).sum() / shape.sum())


@pytest.mark.parametrize("how", ["zti", "singleton"])
def test_weighted_average_schedulers_return_each_table_value_at_the_centre_of_its_cell(how):
    for i, e in enumerate(CENTRES):
        for j, de in enumerate(CENTRES):
            kp, kd, alpha = schedule(e, de, how)
            assert (kp, kd, alpha) == pytest.approx((KP_RULES[i, j], KD_RULES[i, j], ALPHA_RULES[i, j]))


def test_mamdani_returns_the_centroid_of_each_cells_table_set_at_its_centre():
    """One rule fires fully at a cell's centre: the output is the centroid of the set Tables 3-5 name."""
    for i, e in enumerate(CENTRES):
        for j, de in enumerate(CENTRES):
            kp, kd, alpha = schedule(e, de, "mamdani")
            assert kp == pytest.approx(centroid(GAIN_SETS[KP_RULES[i, j]], GAIN_UNIVERSE))
            assert kd == pytest.approx(centroid(GAIN_SETS[KD_RULES[i, j]], GAIN_UNIVERSE))
            assert alpha == pytest.approx(centroid(ALPHA_SETS[ALPHA_RULES[i, j]], ALPHA_UNIVERSE))
    assert centroid(GAIN_SETS[0.0], GAIN_UNIVERSE) == pytest.approx(0.33)  # S, on MATLAB's 101 points


@pytest.mark.parametrize("how", SCHEDULERS)
def test_scheduler_stays_within_its_bounds_everywhere(rng, how):
    for e, de in rng.uniform(-3, 3, size=(500, 2)):
        kp, kd, alpha = schedule(e, de, how)
        assert 0.0 <= kp <= 1.0 and 0.0 <= kd <= 1.0 and 2.0 <= alpha <= 5.0


def test_mamdani_scheduler_equals_simpful(rng):
    """The same fuzzy system stated in simpful (Mamdani: min, min, max, centroid on 101 points)."""
    sf = pytest.importorskip("simpful")
    fs = sf.FuzzySystem(show_banner=False, verbose=False)
    half = 1 / 3
    inputs = [
        sf.TriangleFuzzySet(c - half, c, c + half, term=t) for c, t in zip(CENTRES, LABELS, strict=True)
    ]
    for name in ("e", "de"):
        fs.add_linguistic_variable(name, sf.LinguisticVariable(inputs, universe_of_discourse=[-1, 1]))
    gains = [sf.TriangleFuzzySet(0, 0, 1, term="S"), sf.TriangleFuzzySet(0, 1, 1, term="B")]
    for name in ("Kp", "Kd"):
        fs.add_linguistic_variable(name, sf.LinguisticVariable(gains, universe_of_discourse=[0, 1]))
    alphas = [sf.TriangleFuzzySet(a - 1, a, a + 1, term=f"A{a}") for a in (2, 3, 4, 5)]
    fs.add_linguistic_variable("alpha", sf.LinguisticVariable(alphas, universe_of_discourse=[2, 5]))
    rules = []
    for i, le in enumerate(LABELS):
        for j, lde in enumerate(LABELS):
            cond = f"IF (e IS {le}) AND (de IS {lde}) THEN"
            rules += [f"{cond} (Kp IS {'B' if KP_RULES[i, j] else 'S'})",
                      f"{cond} (Kd IS {'B' if KD_RULES[i, j] else 'S'})",
                      f"{cond} (alpha IS A{int(ALPHA_RULES[i, j])})"]  # fmt: skip
    fs.add_rules(rules)
    for e, de in [*rng.uniform(-1, 1, size=(25, 2)), (0.1, -0.25), (-1.0, 1.0)]:
        fs.set_variable("e", e)
        fs.set_variable("de", de)
        firing = np.minimum(memberships(e)[:, None], memberships(de)[None, :]).repeat(3)  # 3 rules per cell
        np.testing.assert_allclose(fs.get_firing_strengths(), firing, atol=1e-12)
        out = fs.Mamdani_inference(["Kp", "Kd", "alpha"], subdivisions=101)
        ours = schedule(e, de, "mamdani")
        assert ours == pytest.approx((out["Kp"], out["Kd"], out["alpha"]), abs=1e-9), (e, de)


def test_pid_converges_on_a_simple_linear_plant():
    """x = J q with a first-order lag: the task-space PID reaches the target without steady error."""
    rng = np.random.default_rng(1)
    J = rng.normal(size=(3, 6))
    pid = TaskSpacePID(0.05, (0.3, 0.6), (0.001, 0.002), 50.0, 500.0, lambda q, x: J, np.zeros(6), -1e3, 1e3)
    x, target = np.zeros(3), np.array([10.0, -5.0, 3.0])
    for _ in range(300):
        q = pid.step(x, target)
        x = 0.6 * x + 0.4 * (J @ q)
    np.testing.assert_allclose(x, target, atol=1e-3)


def test_tendons_never_push(rng, cfg):
    arm = make_plant(cfg["plant"])
    arm.reset(rng)
    for q in rng.uniform(-20, 150, size=(200, 6)):
        arm.step(q)
        assert np.all(arm.tensions() >= 0.0)


def test_equilibrium_is_the_minimum_of_the_energy(rng, cfg):
    p = make_plant(cfg["plant"]).p
    G = tendon_geometry(p.tendon_radius_mm)
    K = np.diag(np.repeat(p.bending_stiffness - p.gravity_softening(), 2))
    pull = rng.uniform(-2, 8, 6)
    u = equilibrium(pull, G, K, p.tendon_stiffness_n_per_mm)

    def energy(v):
        return 0.5 * v @ K @ v + 0.5 * p.tendon_stiffness_n_per_mm * np.sum(np.maximum(0, pull - G @ v) ** 2)

    for _ in range(200):
        assert energy(u) <= energy(u + rng.normal(scale=1e-3, size=4)) + 1e-12


def test_pulling_a_proximal_tendon_bends_the_arm_towards_it(cfg):
    arm = make_plant(cfg["plant"])
    arm.reset(np.random.default_rng(0))
    straight = arm.tip()
    for _ in range(100):
        arm.step([60, 0, 0, 0, 0, 0])  # tendon 1 sits at psi = 0, on +x
    assert arm.tip()[0] > straight[0] + 50
    assert arm.tip()[2] < straight[2]


def test_holding_a_goal_moves_the_arm_as_stepping_it_does(cfg):
    stepped, held = make_plant(cfg["plant"]), make_plant(cfg["plant"])
    for arm in (stepped, held):
        arm.reset(np.random.default_rng(0))
    goals = (
        [90.0, 0.0, 30.0, 0.0, 60.0, 0.0],
        [10.0, 70.0, 0.0, 40.0, 0.0, 90.0],
        [50.0, 0.0, 0.0, 0.0, 0.0, 5.0],
    )
    for goal, samples in zip(goals, (60, 5, 400), strict=True):  # moving, barely moved, long settled
        for _ in range(samples):
            stepped.step(goal)
        held.hold(goal, samples)
        np.testing.assert_array_equal(held.mode, stepped.mode)  # bit for bit: the same arithmetic
        np.testing.assert_array_equal(held.q, stepped.q)
    np.testing.assert_allclose(held.q, goals[-1], atol=1.0)  # the long hold's servos did settle


def test_narx_regressors_have_18_inputs():
    q, x = np.arange(60.0).reshape(10, 6), np.arange(30.0).reshape(10, 3)
    phi, target = regressors(q, x)  # the text's: current and previous input
    assert phi.shape == (8, 18) and target.shape == (8, 3)
    np.testing.assert_array_equal(phi[0], np.concatenate([q[2], q[1], x[1], x[0]]))
    phi, _ = regressors(q, x, current_input=False)  # the reading: two previous inputs
    assert phi.shape == (8, 18)
    np.testing.assert_array_equal(phi[0], np.concatenate([q[1], q[0], x[1], x[0]]))


def test_the_regressor_with_the_current_input_recovers_a_known_delay(rng):
    """Linear systems fitted by least squares on the regressors (the NARX with its hidden layer removed
    is that fit): with the current input in the regressor, a system that answers within the step,
    x(k) = 0.5 x(k-1) + 0.3 q(k) + 0.2 q(k-1), is recovered exactly, and one with a one-sample delay,
    x(k) = 0.5 x(k-1) + 0.4 q(k-1), comes out with a zero weight on q(k): the fit finds the delay. Without
    the current input the first system is not in the model class."""
    n = 400
    q = rng.normal(size=(n, 1))
    for b0, b1 in ((0.3, 0.2), (0.0, 0.4)):
        x = np.zeros((n, 1))
        for k in range(1, n):
            x[k] = 0.5 * x[k - 1] + b0 * q[k] + b1 * q[k - 1]
        phi, target = regressors(q, x, current_input=True)  # [q(k), q(k-1), x(k-1), x(k-2)]
        w = np.linalg.lstsq(phi, target, rcond=None)[0][:, 0]
        np.testing.assert_allclose(w, [b0, b1, 0.5, 0.0], atol=1e-10)
        if b0:
            phi, target = regressors(q, x, current_input=False)  # [q(k-1), q(k-2), x(k-1), x(k-2)]
            residual = target - phi @ np.linalg.lstsq(phi, target, rcond=None)[0]
            assert np.sqrt(np.mean(residual**2)) > 0.1


def test_the_free_run_feeds_the_inputs_as_the_regressor_was_trained(rng):
    """A model whose one-step prediction is exact has a free run equal to the record, with either
    regressor: the free run takes q(k) (current input) or q(k-1) into its first slot as ``regressors``
    does. Each system below is the weights [0.3, 0.2, 0.5, 0] on its regressor."""

    class Linear:
        def predict(self, phi):
            return phi @ np.array([[0.3], [0.2], [0.5], [0.0]])

    n = 50
    q = rng.normal(size=(n, 1))
    for current, lag in ((True, 0), (False, 1)):  # x(k) = 0.5 x(k-1) + 0.3 q(k-lag) + 0.2 q(k-lag-1)
        x = np.zeros((n, 1))
        for k in range(2, n):
            x[k] = 0.5 * x[k - 1] + 0.3 * q[k - lag] + 0.2 * q[k - lag - 1]
        np.testing.assert_allclose(free_run(Linear(), q, x[:2], current), x, atol=1e-12)


class LinearArm:
    """x(k) = 0.5 x(k-1) + b0 q(k) + b1 q(k-1): a plant whose output, measured after the goal q(k) has been
    sent, answers it within the sample (b0) or one sample later (b1), in the Plant interface."""

    dt, outputs, inputs = 0.05, ("x_mm",), ("q_deg",)

    def __init__(self, b0, b1):
        self.b0, self.b1 = b0, b1

    def reset(self, rng):
        self.x, self.q_prev = np.zeros(1), np.zeros(1)
        return self.x.copy()

    def step(self, q):
        self.x = 0.5 * self.x + self.b0 * np.asarray(q, float) + self.b1 * self.q_prev
        self.q_prev = np.asarray(q, float)
        return self.x.copy()

    @property
    def true_state(self):
        return {}


@pytest.mark.parametrize("b0, b1", [(0.3, 0.2), (0.0, 0.4)])
def test_a_record_fitted_with_the_current_input_recovers_the_plants_delay(rng, b0, b1):
    """Records made as the arm's are (``open_loop_record``), fitted by least squares on the text's regressor
    q(k), q(k-1), x(k-1), x(k-2) (the NARX with its hidden layer removed): a plant that answers within the
    sample keeps its weight on q(k), one with a one-sample delay gets a zero weight there and its weight
    on q(k-1). The alignment neither hides a delay nor invents one. (A plant with b1 = 0 would make q(k-1)
    a combination of x(k-1) and x(k-2), and the fit not unique.)"""
    q = np.vstack([np.zeros((1, 1)), rng.normal(size=(300, 1))])
    record = ex.open_loop_record(LinearArm(b0, b1), q, rng)
    phi, target = regressors(*ex.narx_io(record), current_input=True)
    w = np.linalg.lstsq(phi, target, rcond=None)[0][:, 0]
    np.testing.assert_allclose(w, [b0, b1, 0.5, 0.0], atol=1e-10)


@pytest.mark.parametrize("current", [True, False])
def test_the_model_used_as_a_plant_feeds_its_inputs_as_it_was_trained(rng, current):
    """A model that is exact on its regressor, run as the loop's plant (``NarxPlant``), answers a sequence
    of goals as the plant it models does: with the current input the goal just sent enters now, with the
    previous inputs one step later (the plant is then the delayed one)."""

    class Linear:
        def predict(self, phi):
            return phi @ np.array([[0.4], [0.0], [0.5], [0.0]])  # x = 0.4 q(first slot) + 0.5 x(k-1)

    arm = LinearArm(0.4, 0.0) if current else LinearArm(0.0, 0.4)
    arm.reset(rng)
    model = NarxPlant(Linear(), 0.05, np.zeros(1), np.zeros(1), current_input=current)
    model.reset(rng)
    for q in rng.normal(size=(40, 1)):
        np.testing.assert_allclose(model.step(q), arm.step(q), atol=1e-12)


def diagonal_model(a1, a2, b1, b2):
    """x(k) = a1 x(k-1) + a2 x(k-2) + b1 u(k-1) + b2 u(k-2) per axis, u = Jp g, the servos' part folded in."""
    I3 = np.eye(3)
    B = np.hstack([I3, np.zeros((3, 3))])  # 6 servos, the first three drive x, y, z
    return a1 * I3, a2 * I3, b1 * B, b2 * B, B.T


def test_ultimate_gain_of_a_first_order_loop_is_recovered():
    """x(k) = a x(k-1) - K b x(k-1): unstable through z = -1 at K = (1 + a) / b, Tu = 2 dt."""
    a, b, dt = 0.6, 0.8, 0.05
    ku, tu = ex.ultimate_gain(*diagonal_model(a, 0.0, b, 0.0), dt, axis=1)
    assert ku == pytest.approx((1 + a) / b, rel=1e-9)
    assert tu == pytest.approx(2 * dt)


def test_ultimate_gain_of_a_delayed_loop_is_recovered():
    """x(k) = a x(k-1) - K b x(k-2): z^2 - a z + K b, on the unit circle at K = 1 / b, at angle
    arccos(a / 2), so Tu = 2 pi dt / arccos(a / 2)."""
    a, b, dt = 0.5, 0.4, 0.05
    ku, tu = ex.ultimate_gain(*diagonal_model(a, 0.0, 0.0, b), dt, axis=0)
    assert ku == pytest.approx(1 / b, rel=1e-9)
    assert tu == pytest.approx(2 * np.pi * dt / np.arccos(a / 2), rel=1e-6)


def test_an_axis_the_loop_cannot_destabilise_has_no_ultimate_gain():
    A1, A2, B1, B2, Jp = diagonal_model(0.5, 0.0, 0.0, 0.0)  # the inputs do not reach x
    assert ex.ultimate_gain(A1, A2, B1, B2, Jp, 0.05, axis=2) == (np.inf, pytest.approx(np.nan, nan_ok=True))


@pytest.mark.parametrize("integral", ["eq7", "of_ki_e"])
def test_the_pid_output_is_eq7_under_a_constant_error(integral):
    """Fixed gains, constant error e0, the servos mapped 1:1: after n steps g = Kp e0 + Ki n dt e0."""
    J = np.hstack([np.eye(3), np.zeros((3, 3))])
    pid = TaskSpacePID(0.05, (0.4, 0.4), (0.01, 0.01), 50.0, 500.0, lambda q, x: J, np.zeros(6), -1e3, 1e3,
                       scheduler=None, fixed_alpha=3.0, damping=0.0, integral=integral)  # fmt: skip
    e0, n = np.array([2.0, -1.0, 0.5]), 12
    for _ in range(n):
        q = pid.step(np.zeros(3), e0)
    kp, kd = 0.4, 0.01
    ki = kp**2 / (3.0 * kd)  # eq. 9
    np.testing.assert_allclose(q[:3], kp * e0 + ki * n * 0.05 * e0, rtol=1e-12)


def test_eq7_multiplies_the_whole_integral_by_the_current_ki():
    """When Ki changes, eq. (7) rescales the accumulated integral; the integral of Ki e does not."""
    J = np.hstack([np.eye(3), np.zeros((3, 3))])
    outs = {}
    for integral in ("eq7", "of_ki_e"):
        pid = TaskSpacePID(0.05, (0.4, 0.4), (0.01, 0.01), 50.0, 500.0, lambda q, x: J, np.zeros(6), -1e3,
                           1e3, scheduler=None, fixed_alpha=3.0, damping=0.0, integral=integral)  # fmt: skip
        for _ in range(5):
            pid.step(np.zeros(3), np.ones(3))
        pid.fixed_alpha = 2.0  # Ki rises by 3/2
        outs[integral] = pid.step(np.zeros(3), np.ones(3))[:3]
    ki3, ki2 = 0.16 / 0.03, 0.16 / 0.02
    np.testing.assert_allclose(outs["eq7"], 0.4 + ki2 * 6 * 0.05, rtol=1e-12)
    np.testing.assert_allclose(outs["of_ki_e"], 0.4 + (5 * ki3 + ki2) * 0.05, rtol=1e-12)


def test_the_pid_terms_and_the_anti_windup_do_what_they_say():
    """Fixed gains, constant error, servos mapped 1:1: ``pd`` has no integral (g = Kp e), ``pi`` no
    derivative kick on the first step; without anti-windup the integral grows while a goal is clipped."""
    J = np.hstack([np.eye(3), np.zeros((3, 3))])

    def pid(**kw):
        return TaskSpacePID(0.05, (0.4, 0.4), (0.01, 0.01), 50.0, 500.0, lambda q, x: J, np.zeros(6),
                            kw.pop("q_min", -1e3), kw.pop("q_max", 1e3), scheduler=None, fixed_alpha=3.0,
                            damping=0.0, **kw)  # fmt: skip

    e0 = np.array([2.0, -1.0, 0.5])
    pd = pid(terms="pd")
    for _ in range(5):
        q = pd.step(np.zeros(3), e0)
    np.testing.assert_allclose(q[:3], 0.4 * e0, rtol=1e-12)
    pi, full = pid(terms="pi"), pid()
    pi.step(np.zeros(3), e0), full.step(np.zeros(3), e0)
    y = np.array([1.0, 0.0, 0.0])  # the error falls on x: only the full PID has a derivative term
    dq = full.step(y, e0)[0] - pi.step(y, e0)[0]
    assert dq == pytest.approx(0.01 * (-1.0 / 0.05), rel=1e-9)
    for anti_windup in (True, False):
        clipped = pid(q_min=-1.0, q_max=1.0, anti_windup=anti_windup)
        for _ in range(20):
            clipped.step(np.zeros(3), e0)
        assert (clipped.integral[0] == 0.0) == anti_windup


def test_the_far_target_is_reachable_and_far_from_the_training_record(cfg):
    """The reachable placement: at rest under some goals inside the excited range, and farther from the
    record's tips than the near target; the published placement keeps the paper's point."""
    far = ex.target_of(cfg, "far")
    record = ex.collect(cfg, "training")
    rows = {r["row"]: r for r in ex.target_rows(cfg, record)}
    assert rows["far"]["to_reachable_mm"] == pytest.approx(0.0, abs=1e-6)
    assert rows["far"]["to_training_mm"] > 10 * rows["near"]["to_training_mm"]
    np.testing.assert_allclose([rows["far"][f"{a}_mm"] for a in "xyz"], far)
    published = {**cfg, "control": cfg["control"] | {"far_placement": "as_published"}}
    np.testing.assert_array_equal(ex.target_of(published, "far"), cfg["control"]["far_target_mm"])


def test_every_tip_the_arm_reaches_at_rest_lies_well_inside_its_physical_bound(cfg):
    """Property: over random servo goals the static tip stays within the backbone's length of the base, and
    the declared bound (twice that) leaves room only for a model's errors, not for a reachable tip."""
    from papers.p2_narx_fuzzy.plant import distance_from_base, reach_bound

    arm = make_plant(cfg["plant"])
    goals = np.random.default_rng(7).uniform(0.0, 100.0, (40, 6))
    distance = distance_from_base(arm.p, np.array([arm.static_tip(q) for q in goals]))
    length = 2 * cfg["plant"]["section_length_mm"]
    assert np.all(distance <= length + 1e-9) and reach_bound(arm.p).limit == pytest.approx(2 * length)

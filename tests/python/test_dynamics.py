"""Platform dynamics: Robot.dynamic_wrench against an independent model, inertia checks, Euler rates.

The independent model: the platform as a cloud of point masses m_k at platform-frame points ρ_k.
The robot file gets their mass, centre of mass and inertia about it; the wrench the cables must
supply is then d'Alembert's sum over the particles, with no inertia tensor and no Euler equation:

    a_k = a + α × r_k + ω × (ω × r_k),   r_k = R·ρ_k
    w = ( Σ m_k·(a_k − g) − F ;  Σ r_k × m_k·(a_k − g) − M )
"""

import numpy as np
import pytest

import taut
from taut import Robot, RobotFileError

RNG_SEED = 20261215


def particle_cloud(rng, dim, count=7):
    masses = rng.uniform(0.2, 3.0, count)
    points = rng.uniform(-0.3, 0.3, (count, dim))
    return masses, points


def cloud_properties(masses, points):
    """Mass, centre of mass and the inertia tensor about it, from the particles (3-D points)."""
    mass = masses.sum()
    com = masses @ points / mass
    rel = points - com
    inertia = sum(m * (r @ r * np.eye(3) - np.outer(r, r)) for m, r in zip(masses, rel))
    return mass, com, inertia


def particle_wrench(masses, points3, R, omega, a, alpha, g, F, M):
    """(F_c ; M_c) about the reference point, from the particles (all 3-D)."""
    force, moment = -F.copy(), -M.copy()
    for m, rho in zip(masses, points3):
        r = R @ rho
        a_k = a + np.cross(alpha, r) + np.cross(omega, np.cross(omega, r))
        f = m * (a_k - g)
        force += f
        moment += np.cross(r, f)
    return force, moment


def spatial_robot(masses, points, gravity=(0.0, 0.0, -9.81)):
    mass, com, inertia = cloud_properties(masses, points)
    d = Robot.load(taut.model_path("ouyang-shang-2016")).to_dict()
    d.update(mass=float(mass), center_of_mass=com.tolist(), inertia=inertia.tolist(), gravity=list(gravity))
    return Robot.from_dict(d)


def random_rotation(rng):
    return taut.rotation_zyx(*rng.uniform(-np.pi, np.pi, 3))


def relative_error(got, want):
    return np.max(np.abs(got - want)) / max(1.0, np.max(np.abs(want)))


def test_spatial_dynamic_wrench_equals_the_particle_model():
    rng = np.random.default_rng(RNG_SEED)
    worst = 0.0
    for _ in range(200):
        masses, points = particle_cloud(rng, 3)
        g = rng.normal(size=3) * 5
        robot = spatial_robot(masses, points, g)
        R = random_rotation(rng)
        p, v, omega, a, alpha, F, M = (rng.normal(size=3) * s for s in (1, 2, 3, 5, 10, 20, 5))
        w = robot.dynamic_wrench(p, R, v, omega, a, alpha, F, M)
        force, moment = particle_wrench(masses, points, R, omega, a, alpha, g, F, M)
        worst = max(worst, relative_error(w, np.concatenate([force, moment])))
    assert worst < 1e-12


def test_planar_dynamic_wrench_equals_the_particle_model():
    rng = np.random.default_rng(RNG_SEED + 1)
    base = Robot.load(taut.model_path("planar-5")).to_dict()
    worst = 0.0
    for _ in range(200):
        masses, points = particle_cloud(rng, 2)
        points3 = np.pad(points, ((0, 0), (0, 1)))
        mass, com, inertia = cloud_properties(masses, points3)
        g = np.append(rng.normal(size=2) * 5, 0.0)
        robot = Robot.from_dict({**base, "mass": float(mass), "center_of_mass": com[:2].tolist(),
                                 "inertia": float(inertia[2, 2]), "gravity": g[:2].tolist()})
        theta, omega, alpha, mz = rng.normal(size=4) * (3, 2, 10, 5)
        p, v, a, F = (rng.normal(size=2) * s for s in (1, 2, 5, 20))
        w = robot.dynamic_wrench(p, theta, v, omega, a, alpha, F, mz)
        R = taut.rotation_zyx(theta, 0.0, 0.0)
        force, moment = particle_wrench(masses, points3, R, np.array([0, 0, omega]), np.append(a, 0.0),
                                        np.array([0, 0, alpha]), g, np.append(F, 0.0), np.array([0, 0, mz]))
        worst = max(worst, relative_error(w, np.array([force[0], force[1], moment[2]])))
    assert worst < 1e-12


@pytest.mark.parametrize("name", ["point-mass-4", "point3"])
def test_point_mass_dynamic_wrench_is_m_times_a_minus_g_minus_f(name):
    rng = np.random.default_rng(RNG_SEED + 2)
    if name == "point3":
        d = {"name": "p3", "kind": "point3", "frame_anchors": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
             "tension_limits": {"min": 0, "max": 100}}
    else:
        d = Robot.load(taut.model_path(name)).to_dict()
    for _ in range(50):
        mass = rng.uniform(0.1, 10)
        robot = Robot.from_dict({**d, "mass": mass})
        dim = robot.dim
        p, v, a, F = (rng.normal(size=dim) for _ in range(4))
        w = robot.dynamic_wrench(p, None, v, None, a, None, F)
        assert relative_error(w, mass * (a - robot.gravity) - F) < 1e-14


def test_at_rest_dynamic_wrench_is_the_quasi_static_wrench_for_every_model():
    rng = np.random.default_rng(RNG_SEED + 3)
    for name in taut.shipped_models():
        robot = Robot.load(taut.model_path(name))
        for _ in range(10):
            if robot.kind == "spatial":
                orientation, moment = random_rotation(rng), rng.normal(size=3)
            elif robot.kind == "planar":
                orientation, moment = float(rng.uniform(-3, 3)), float(rng.normal())
            else:
                orientation, moment = None, None
            force = rng.normal(size=robot.dim) * 10
            p = rng.normal(size=robot.dim)
            want = robot.wrench(force, moment, orientation=orientation)
            got = robot.dynamic_wrench(p, orientation, force=force, moment=moment)
            assert relative_error(got, want) < 1e-12, name
            zeros = np.zeros(robot.dim)
            spin = None if robot.kind in ("point2", "point3") else (np.zeros(3) if robot.kind == "spatial" else 0.0)
            assert relative_error(robot.dynamic_wrench(p, orientation, zeros, spin, zeros, spin, force, moment,
                                                       gravity=False),
                                  robot.wrench(force, moment, gravity=False, orientation=orientation)) < 1e-12


def test_free_fall_needs_no_cable_wrench():
    rng = np.random.default_rng(RNG_SEED + 4)
    for _ in range(100):
        masses, points = particle_cloud(rng, 3)
        robot = spatial_robot(masses, points)
        R = random_rotation(rng)
        # dropped without spin: the reference point falls with g
        w = robot.dynamic_wrench(rng.normal(size=3), R, rng.normal(size=3), None, robot.gravity, None)
        assert np.max(np.abs(w)) < 1e-12 * robot.mass * 9.81
        # tumbling: torque-free Euler equations I·α = −ω × (I·ω), the centre of mass falls with g
        I = R @ robot.inertia @ R.T
        c = R @ robot.center_of_mass
        omega = rng.normal(size=3) * 3
        alpha = np.linalg.solve(I, -np.cross(omega, I @ omega))
        a = robot.gravity - np.cross(alpha, c) - np.cross(omega, np.cross(omega, c))
        w = robot.dynamic_wrench(np.zeros(3), R, np.zeros(3), omega, a, alpha)
        scale = robot.mass * (9.81 + np.abs(a).max()) + np.abs(I @ alpha).max()
        assert np.max(np.abs(w)) < 1e-12 * scale


def test_batched_dynamic_wrench_equals_one_at_a_time():
    rng = np.random.default_rng(RNG_SEED + 5)
    robot = spatial_robot(*particle_cloud(rng, 3))
    k = 25
    R = np.array([random_rotation(rng) for _ in range(k)])
    p, v, omega, a, alpha, F, M = (rng.normal(size=(k, 3)) for _ in range(7))
    batch = robot.dynamic_wrench(p, R, v, omega, a, alpha, F, M)
    for s in range(k):
        np.testing.assert_array_equal(batch[s], robot.dynamic_wrench(p[s], R[s], v[s], omega[s], a[s], alpha[s], F[s], M[s]))
    # one value for every sample broadcasts
    np.testing.assert_array_equal(robot.dynamic_wrench(p, R, acceleration=a[0])[3],
                                  robot.dynamic_wrench(p[3], R[3], acceleration=a[0]))


def test_zyx_rates_give_the_angular_velocity_of_the_rotation():
    rng = np.random.default_rng(RNG_SEED + 6)
    for _ in range(50):
        q, qd, qdd = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)
        omega, alpha = taut.angular_velocity_zyx(q, qd, qdd)
        a_, b_ = q[0], q[1]
        E = np.array([[0, -np.sin(a_), np.cos(a_) * np.cos(b_)],
                      [0, np.cos(a_), np.sin(a_) * np.cos(b_)],
                      [1, 0, -np.sin(b_)]])
        dE = np.array([[0, -np.cos(a_) * qd[0], -np.sin(a_) * np.cos(b_) * qd[0] - np.cos(a_) * np.sin(b_) * qd[1]],
                       [0, -np.sin(a_) * qd[0], np.cos(a_) * np.cos(b_) * qd[0] - np.sin(a_) * np.sin(b_) * qd[1]],
                       [0, 0, -np.cos(b_) * qd[1]]])
        np.testing.assert_allclose(omega, E @ qd, atol=1e-14)
        np.testing.assert_allclose(alpha, E @ qdd + dE @ qd, atol=1e-13)
        # [ω]× = Ṙ·Rᵀ, Ṙ by central differences
        h = 1e-6
        dR = (taut.rotation_zyx(*(q + h * qd)) - taut.rotation_zyx(*(q - h * qd))) / (2 * h)
        S = dR @ taut.rotation_zyx(*q).T
        np.testing.assert_allclose([S[2, 1], S[0, 2], S[1, 0]], omega, atol=1e-8)


def test_xyz_rates_follow_caspr_rotation():
    from taut.importers import caspr_rotation

    rng = np.random.default_rng(RNG_SEED + 7)
    for _ in range(20):
        q, qd, qdd = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)
        omega, alpha = taut.angular_velocity_euler(q, qd, qdd, euler="xyz")
        h = 1e-5

        def omega_at(t):
            qt = q + qd * t + 0.5 * qdd * t * t
            return taut.angular_velocity_euler(qt, qd + qdd * t, euler="xyz")[0]

        dR = (caspr_rotation(*(q + h * qd)) - caspr_rotation(*(q - h * qd))) / (2 * h)
        S = dR @ caspr_rotation(*q).T
        np.testing.assert_allclose([S[2, 1], S[0, 2], S[1, 0]], omega, atol=1e-8)
        np.testing.assert_allclose((omega_at(h) - omega_at(-h)) / (2 * h), alpha, atol=1e-7)


# --- inertia in the robot file -------------------------------------------------------------------

def with_inertia(**fields):
    d = Robot.load(taut.model_path("ouyang-shang-2016")).to_dict()
    d.update(fields)
    return d


def test_inertia_round_trips_and_is_returned_as_given():
    I = [[0.2, 0.01, 0.0], [0.01, 0.3, 0.02], [0.0, 0.02, 0.4]]
    robot = Robot.from_dict(with_inertia(mass=2.0, inertia=I))
    np.testing.assert_array_equal(robot.inertia, I)
    assert Robot.from_dict(robot.to_dict()) == robot
    assert Robot.load(taut.model_path("ouyang-shang-2016")).inertia is None


@pytest.mark.parametrize("fields, message", [
    ({"mass": -1.0}, r"mass = -1\.0: must be positive"),
    ({"mass": 2.0, "inertia": [[1, 0.5, 0], [0.4, 1, 0], [0, 0, 1]]},
     r"inertia\[0\]\[1\] = 0\.5 but inertia\[1\]\[0\] = 0\.4: the inertia tensor must be symmetric"),
    ({"mass": 2.0, "inertia": [[1, 0, 0], [0, -1, 0], [0, 0, 1]]}, r"principal moment -1 is negative"),
    ({"mass": 2.0, "inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 3]]},
     r"principal moments \[1, 1, 3\] break the triangle inequality \(1 \+ 1 < 3\)"),
    ({"inertia": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}, r"an inertia needs a mass"),
    ({"mass": 2.0, "inertia": [[1, 0, 0], [0, 1, 0]]}, r"must be a 3 x 3 matrix"),
    ({"mass": 2.0, "inertia": [[1, 0, 0], [0, 1, "x"], [0, 0, 1]]}, r"inertia\[1\]\[2\] = 'x': not a number"),
])
def test_bad_inertia_is_an_error_naming_the_field_and_value(fields, message):
    with pytest.raises(RobotFileError, match=message):
        Robot.from_dict(with_inertia(**fields))


def test_planar_and_point_mass_inertia():
    base = Robot.load(taut.model_path("planar-5")).to_dict()
    robot = Robot.from_dict({**base, "mass": 1.0, "inertia": 0.25})
    assert robot.inertia == 0.25 and Robot.from_dict(robot.to_dict()) == robot
    with pytest.raises(RobotFileError, match=r"inertia = -0\.25: the moment of inertia about z"):
        Robot.from_dict({**base, "mass": 1.0, "inertia": -0.25})
    point = Robot.load(taut.model_path("point-mass-4")).to_dict()
    with pytest.raises(RobotFileError, match=r"a point mass \('point2'\) has no rotation, so no inertia"):
        Robot.from_dict({**point, "mass": 1.0, "inertia": 0.1})


def test_angular_motion_without_an_inertia_is_an_error():
    robot = Robot.load(taut.model_path("ipanema-1-iros-2016"))
    d = robot.to_dict()
    d.pop("inertia", None)
    robot = Robot.from_dict(d)
    with pytest.raises(ValueError, match=r"has a mass but no inertia"):
        robot.dynamic_wrench([0, 0, 1], np.eye(3), angular_acceleration=[0, 0, 1])
    # linear motion needs none
    np.testing.assert_allclose(robot.dynamic_wrench([0, 0, 1], np.eye(3), acceleration=[1, 0, 0]),
                               [25.0, 0, 25 * 9.81, 0, 0, 0], rtol=1e-15)


def test_shipped_inertias():
    ipanema = Robot.load(taut.model_path("ipanema-1"))
    np.testing.assert_array_equal(ipanema.inertia, 14.0 * np.eye(3))  # CASPR's IPAnema_1 bodies file
    block = Robot.load(taut.model_path("ouyang-shang-2016-dynamic"))
    m = block.mass  # an assumed solid aluminium block of 0.3 x 0.2 x 0.1 m: m/12·(b² + c²) ...
    assert m == pytest.approx(2700 * 0.3 * 0.2 * 0.1)
    np.testing.assert_allclose(np.diag(block.inertia), m / 12 * np.array([0.2**2 + 0.1**2, 0.3**2 + 0.1**2,
                                                                          0.3**2 + 0.2**2]), rtol=1e-12)


def test_bad_motion_input_names_the_argument():
    robot = Robot.load(taut.model_path("ipanema-1"))
    with pytest.raises(ValueError, match=r"angular_velocity must have shape \(3,\)"):
        robot.dynamic_wrench([0, 0, 1], np.eye(3), angular_velocity=[1, 2])
    with pytest.raises(ValueError, match=r"acceleration must have shape \(3,\) or \(2, 3\)"):
        robot.dynamic_wrench(np.zeros((2, 3)), None, acceleration=np.zeros((3, 3)))
    point = Robot.load(taut.model_path("point-mass-4"))
    with pytest.raises(ValueError, match=r"angular_acceleration must be None for a point mass"):
        point.dynamic_wrench([0.5, 0.5], None, angular_acceleration=1.0)

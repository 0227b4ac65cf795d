import numpy as np
import pytest

from vc_traci.control import train
from vc_traci.control.train import TrainArrays, TrainParams
from vc_traci.errors import ConfigError

M = 383_000.0


def test_table_one_defaults():
    t = TrainParams()
    assert (t.mass_kg, t.length_m, t.service_brake, t.emergency_brake) == (M, 100.0, 1.5, 1.8)
    assert (t.max_brake, t.max_traction) == (2.0, 2.0)


def test_davis_resistance_hand_values():
    arr = TrainArrays.stack([TrainParams()] * 3)
    r = train.resistance(np.array([0.0, 10.0, 20.0]), arr)
    # (0.01176 + 0.00077616 v + 1.6e-5 v^2) * 383000
    np.testing.assert_allclose(r, [4504.08, 8089.5728, 12900.6656], rtol=1e-12)


def test_force_limits_eq3():
    lo, hi = train.force_limits(TrainArrays.stack([TrainParams()]))
    assert lo[0] == -2.0 * M and hi[0] == 2.0 * M


def test_euler_step_is_semi_implicit_like_sumo():
    x, v, a = train.euler_step(np.array([5.0]), np.array([10.0]), np.array([1.0]), 0.1)
    assert v[0] == pytest.approx(10.1) and x[0] == pytest.approx(5.0 + 10.1 * 0.1)
    assert a[0] == pytest.approx(1.0)
    # No rolling backwards: the speed is clipped at 0, the realised acceleration says so.
    x, v, a = train.euler_step(np.array([0.0]), np.array([0.05]), np.array([-2.0]), 0.1)
    assert v[0] == 0.0 and x[0] == 0.0 and a[0] == pytest.approx(-0.5)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"mass_kg": 0.0}, "mass_kg"),
        ({"mass_kg": -1.0}, "mass_kg"),
        ({"length_m": 0.0}, "length_m"),
        ({"max_brake": 1.0}, "max_brake"),  # B < SB
        ({"emergency_brake": 1.0}, "emergency_brake"),  # EB < SB
        ({"davis_c1": -0.1}, "davis_c1"),
        ({"max_traction": float("nan")}, "max_traction"),
        ({"mass_kg": "heavy"}, "mass_kg"),
    ],
)
def test_invalid_parameters_name_the_field(kwargs, field):
    with pytest.raises(ConfigError) as err:
        TrainParams(**kwargs)
    assert err.value.field == field
    assert field in str(err.value)


def test_follower_service_brake_must_be_below_predecessor_emergency_brake():
    with pytest.raises(ConfigError, match="service_brake"):
        train.check_follower_pair(TrainParams(service_brake=1.8), TrainParams())
    train.check_follower_pair(TrainParams(), TrainParams())


def test_from_mapping_names_file_and_unknown_key():
    with pytest.raises(ConfigError, match=r"vc\.toml: trains\.mass: unknown train parameter"):
        TrainParams.from_mapping({"mass": 1.0}, source="vc.toml", prefix="trains.")
    with pytest.raises(ConfigError, match=r"vc\.toml: trains\.length_m: must be > 0"):
        TrainParams.from_mapping({"length_m": -3}, source="vc.toml", prefix="trains.")


@pytest.mark.parametrize(
    "field, value",
    [("mass_kg", 1e-300), ("mass_kg", 383.0e9), ("length_m", 1e6), ("service_brake", 1e5)],
)
def test_implausible_train_parameters_are_refused(field, value):
    """A unit slip or an exponent typo is refused with the field's name, not simulated."""
    from vc_traci.errors import ConfigError

    with pytest.raises(ConfigError) as err:
        TrainParams(**{field: value, "max_brake": 2.0})
    assert err.value.field == field


@pytest.mark.parametrize("field, value", [("d0_m", 1e11), ("eps_c_s", 1e-300)])
def test_implausible_controller_parameters_are_refused(field, value):
    from vc_traci.control.controller import ControllerParams
    from vc_traci.errors import ConfigError

    with pytest.raises(ConfigError) as err:
        ControllerParams(**{field: value})
    assert err.value.field == field

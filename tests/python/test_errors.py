"""Bad arguments raise before anything runs; a law's exception propagates and leaves no outputs."""
import math
import os

import pytest

import standoff
from conftest import NOMINAL_SPEED, folder_digest, hold_course


@pytest.mark.parametrize(
    "arguments, error, message",
    [
        (dict(seed=-1), ValueError, r"seed: -1 is not in"),
        (dict(seed=1.5), TypeError, r"seed: expected an int"),
        (dict(duration=0), ValueError, r"duration: 0 is not a positive"),
        (dict(duration=math.nan), ValueError, r"duration: nan"),
        (dict(duration="60"), TypeError, r"duration: expected seconds"),
        (dict(guidance=["pid"]), ValueError, r"guidance: 'pid' is not a built-in law"),
        (dict(guidance=["nmpc", "nmpc"]), ValueError, r"guidance: a law appears twice"),
        (dict(guidance=[], laws={}), ValueError, r"guidance: no law to fly"),
        (dict(uavs="2"), TypeError, r"uavs: expected an int"),
        (dict(uavs=1), standoff.InputError, r"uav.count"),
        (dict(net=3), TypeError, r"net: expected a path"),
        (dict(net=""), ValueError, r"net: the path is empty"),
        (dict(net="/no/such/net.xml"), standoff.InputError, r"/no/such/net.xml"),
        (dict(set=[("a", 1)]), TypeError, r"set: expected a dict"),
        (dict(set={"nmpc.horizon": math.inf}), ValueError, r"set\['nmpc.horizon'\]"),
        (dict(set={"nmpc.horizon": 0}), standoff.InputError, r"nmpc.horizon"),
        (dict(set={"no.such_key": 1}), standoff.InputError, r"no.such_key"),
        (dict(laws={"f": 3}), TypeError, r"laws\['f'\]: expected a callable"),
        (dict(laws={"nmpc": hold_course}), standoff.InputError, r"laws: 'nmpc' is the name of"),
        (dict(laws={"two words": hold_course}), standoff.InputError, r"not an identifier"),
        (dict(laws=[hold_course]), TypeError, r"laws: expected a dict"),
    ],
)
def test_bad_arguments_raise_naming_the_argument(arguments, error, message):
    with pytest.raises(error, match=message):
        standoff.run(**{"duration": 10, **arguments})
    if arguments == dict(guidance=[], laws={}):
        return  # ChaseEnv always flies one team, its own
    # ChaseEnv takes the same arguments and checks them the same way.
    with pytest.raises(error, match=message):
        standoff.ChaseEnv(**{"duration": 10, **arguments}).reset()


def test_input_errors_are_value_errors():
    assert issubclass(standoff.InputError, ValueError)
    assert issubclass(standoff.SimulationError, RuntimeError)
    assert issubclass(standoff.OutputError, OSError)


def test_a_refused_run_touches_no_out_folder(tmp_path):
    out = tmp_path / "never"
    with pytest.raises(standoff.InputError):
        standoff.run(duration=10, out=out, set={"nmpc.horizon": 0})
    assert not out.exists()


def test_a_law_that_raises_propagates_with_its_traceback_and_leaves_the_folder_as_it_was(tmp_path):
    out = tmp_path / "run"
    standoff.run(duration=10, guidance=["lvfg"], out=out)
    before = folder_digest(out)

    class Broken(Exception):
        pass

    def law(observation):
        if observation["t"] >= 5:
            raise Broken("the law gave up")
        return hold_course(observation)

    with pytest.raises(Broken, match="the law gave up") as raised:
        standoff.run(duration=10, guidance=["lvfg"], laws={"broken": law}, out=out)
    assert any(entry.name == "law" for entry in raised.traceback)
    assert folder_digest(out) == before
    assert not [name for name in os.listdir(out) if name.startswith(".standoff-staging")]


@pytest.mark.parametrize(
    "returned, error, message",
    [
        (None, TypeError, r"laws\['bad'\] \(UAV 0\) returned: expected a pair"),
        ((1.0,), ValueError, r"laws\['bad'\] \(UAV 0\) returned: expected a pair .* got 1"),
        ((math.nan, 0.0), ValueError, r"u_v is not finite"),
        ((NOMINAL_SPEED, "left"), TypeError, r"u_omega must be a real number, got str"),
    ],
)
def test_a_law_returning_a_bad_command_raises_naming_the_law(returned, error, message):
    with pytest.raises(error, match=message):
        standoff.run(duration=10, guidance=[], laws={"bad": lambda o: returned})


def test_numpy_commands_are_accepted():
    numpy = pytest.importorskip("numpy")
    summary = standoff.run(duration=10, guidance=[],
                           laws={"np": lambda o: numpy.array([NOMINAL_SPEED, 0.01])})
    assert summary["guidance"]["np"]["steps"] >= 0

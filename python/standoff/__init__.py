"""standoff from Python: run, step and extend the chase.

``standoff.run(...)`` runs one chase (the same as ``standoff run``) and returns its summary;
``laws`` adds Python guidance laws that fly on the same drive as the built-in ones.
``standoff.ChaseEnv(...)`` steps a chase one control period at a time for controllers and
learning agents. ``read_timeseries`` and ``read_summary`` load a run folder. See docs/python.md.
"""

import json
import math
import numbers
import os

from . import _core
from ._core import InputError, OutputError, SimulationError
from .readers import read_summary, read_timeseries

__all__ = [
    "run",
    "ChaseEnv",
    "read_timeseries",
    "read_summary",
    "InputError",
    "SimulationError",
    "OutputError",
]

_BUILTIN_LAWS = ("nmpc", "lvfg")


def _path(name, value):
    if value is None:
        return ""
    if isinstance(value, os.PathLike):
        value = os.fspath(value)
    if not isinstance(value, str):
        raise TypeError(f"{name}: expected a path (str or os.PathLike), got {type(value).__name__}")
    if not value:
        raise ValueError(f"{name}: the path is empty")
    return value


def _set_value(key, value):
    """One scenario override as the command line's --set takes it: key=<YAML value>."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Real):
        if not math.isfinite(value):
            raise ValueError(f"set['{key}']: {value} is not finite")
        return repr(float(value)) if isinstance(value, float) else str(int(value))
    if isinstance(value, str):
        # Quoted, so that YAML reads it as the string it is ("on" stays "on").
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_set_value(key, v) for v in value) + "]"
    raise TypeError(f"set['{key}']: expected a number, a bool, a string or a list, got "
                    f"{type(value).__name__}")


def _arguments(net, sumocfg, osm, trajectory, target, seed, duration, guidance, uavs, set,
               out, laws, env_team):
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"seed: expected an int, got {type(seed).__name__}")
    if not 0 <= seed < 2**64:
        raise ValueError(f"seed: {seed} is not in [0, 2^64)")
    if isinstance(duration, bool) or not isinstance(duration, numbers.Real):
        raise TypeError(f"duration: expected seconds as a number, got {type(duration).__name__}")
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration: {duration} is not a positive number of seconds")
    if isinstance(guidance, str):
        guidance = [guidance]
    if not isinstance(guidance, (list, tuple)):
        raise TypeError(f"guidance: expected a list of law names, got {type(guidance).__name__}")
    for name in guidance:
        if name not in _BUILTIN_LAWS:
            raise ValueError(f"guidance: {name!r} is not a built-in law (nmpc, lvfg)")
    if len(frozenset(guidance)) != len(guidance):
        raise ValueError("guidance: a law appears twice")
    if uavs is not None:
        if isinstance(uavs, bool) or not isinstance(uavs, numbers.Integral):
            raise TypeError(f"uavs: expected an int, got {type(uavs).__name__}")
        uavs = int(uavs)
    if not isinstance(set, dict):
        raise TypeError(f"set: expected a dict of scenario keys, got {type(set).__name__}")
    sets = []
    for key, value in set.items():
        if not isinstance(key, str):
            raise TypeError(f"set: the keys must be strings, got {type(key).__name__}")
        sets.append(f"{key}={_set_value(key, value)}")
    if not isinstance(laws, dict):
        raise TypeError(f"laws: expected a dict of name -> callable, got {type(laws).__name__}")
    for name, law in laws.items():
        if not isinstance(name, str):
            raise TypeError(f"laws: the names must be strings, got {type(name).__name__}")
        if not callable(law):
            raise TypeError(f"laws['{name}']: expected a callable, got {type(law).__name__}")
    if not guidance and not laws and not env_team:
        raise ValueError("guidance: no law to fly (give guidance or laws)")
    return dict(
        net=_path("net", net),
        sumocfg=_path("sumocfg", sumocfg),
        osm=_path("osm", osm),
        trajectory=_path("trajectory", trajectory),
        target="" if target is None else str(target),
        seed=int(seed),
        duration=float(duration),
        guidance=list(guidance),
        uavs=uavs,
        sets=sets,
        out=None if out is None else _path("out", out),
        laws=dict(laws),
        env_team=env_team,
    )


def run(net=None, sumocfg=None, osm=None, trajectory=None, target=None, seed=0, duration=600,
        guidance=("nmpc", "lvfg"), uavs=2, set={}, out=None, laws={}):
    """Runs one chase and returns its summary (summary.json's contents, as a dict).

    net / sumocfg / osm / trajectory / target are the command line's inputs (none: the bundled
    network). guidance lists the built-in laws to fly; laws maps a name to a Python callable
    ``law(observation) -> (u_v, u_omega)``, called for each UAV at each control step and flown
    on the same drive, placement, noise and hard limits as the built-in laws; it appears in the
    summary as ``guidance[name]``. set overrides scenario keys (``{"nmpc.horizon": 8}``). out
    writes the usual run folder there; without it the outputs are discarded. Bad arguments raise
    TypeError / ValueError (standoff.InputError for what the program's own checks refuse); an
    exception raised by a law propagates, and leaves no outputs behind.
    """
    chase = _core.Chase(**_arguments(net, sumocfg, osm, trajectory, target, seed, duration,
                                     guidance, uavs, set, out, laws, False))
    return json.loads(chase.run())


class ChaseEnv:
    """A chase stepped one control period at a time; the UAVs of team "env" fly your actions.

    Same keyword arguments as run(); the built-in laws in ``guidance`` and the ``laws`` fly
    beside team "env" on the same drive, for comparison (``guidance=[]`` flies none, so that a
    step costs only the simulation and the env team). ``reset()`` returns one observation per UAV (None for a UAV
    the scenario's fault has removed); ``step(actions)`` takes one (u_v, u_omega) per UAV and
    returns (observations, done, info); once done, ``summary()`` is the chase's summary, with
    the env team as ``summary()["guidance"]["env"]``. The chase ends after duration / Ts steps
    (or earlier, when the car arrives: info["end"]).
    """

    def __init__(self, net=None, sumocfg=None, osm=None, trajectory=None, target=None, seed=0,
                 duration=600, guidance=("nmpc", "lvfg"), uavs=2, set={}, out=None, laws={}):
        self._chase = _core.Chase(**_arguments(net, sumocfg, osm, trajectory, target, seed,
                                               duration, guidance, uavs, set, out, laws, True))
        self._summary = None

    @property
    def uav_count(self):
        """The number of UAVs in the env team (the length of observations and actions)."""
        return self._chase.uav_count

    @property
    def period(self):
        """The control period Ts in seconds (one step)."""
        return self._chase.period

    def reset(self, seed=None):
        """Starts the chase (again; with a new seed when given); returns the observations."""
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, numbers.Integral)):
            raise TypeError(f"seed: expected an int, got {type(seed).__name__}")
        self._summary = None
        return self._chase.reset(seed)

    def step(self, actions):
        """Flies one (u_v, u_omega) per UAV for one period; returns (observations, done, info)."""
        observations, done, info = self._chase.step(actions)
        return observations, done, info

    def summary(self):
        """The chase's summary (as standoff.run returns it) once step() has returned done."""
        if self._summary is None:
            text = self._chase.summary()
            if not text:
                raise RuntimeError("summary(): the chase has not ended yet")
            self._summary = json.loads(text)
        return self._summary

    def close(self):
        """Ends the chase now, without outputs (an out folder is left as it was)."""
        self._chase.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

"""standoff.ChaseEnv: the chase one control period at a time, team "env" flying the actions."""
import math

import pytest

import standoff
from conftest import NOMINAL_SPEED, folder_digest


def test_the_env_steps_to_done_in_duration_over_ts_steps():
    with standoff.ChaseEnv(duration=30, guidance=[], seed=4, set={"control.warmup_s": 5}) as env:
        assert env.uav_count == 2 and env.period == 0.5
        observations = env.reset()
        assert [o["slot"] for o in observations] == [0, 1]
        assert all(o["t"] == 0 for o in observations)
        steps, done = 0, False
        while not done:
            observations, done, info = env.step([(NOMINAL_SPEED, 0.0)] * env.uav_count)
            steps += 1
            assert info["step"] == steps and info["t"] == pytest.approx(steps * env.period)
            assert all(o["t"] == pytest.approx(info["t"]) for o in observations)
        assert steps == round(30 / 0.5)
        assert info["end"] == "duration"
        summary = env.summary()
        assert set(summary["guidance"]) == {"env"}
        assert summary["guidance"]["env"]["steps"] > 0
        with pytest.raises(RuntimeError, match="reset"):
            env.step([(NOMINAL_SPEED, 0.0)] * 2)


def test_the_env_flies_its_actions_beside_the_built_in_laws_on_the_same_drive(tmp_path):
    out = tmp_path / "run"
    with standoff.ChaseEnv(duration=20, guidance=["lvfg"], out=out, seed=2,
                           set={"control.warmup_s": 5}) as env:
        env.reset()
        done = False
        while not done:
            _, done, _ = env.step([(NOMINAL_SPEED - 5, 0.1), (NOMINAL_SPEED + 5, -0.1)])
    frame = standoff.read_timeseries(out)
    mine = frame[frame.guidance == "env"]
    lvfg = frame[frame.guidance == "lvfg"]
    assert list(mine.target_x) == list(lvfg.target_x)
    flown = mine[mine.t > 0]
    # The commands the aircraft flew are the actions (within the hard limits).
    assert set(flown[flown.uav == 0].u_omega) == {0.1}
    assert set(flown[flown.uav == 1].u_v) == {NOMINAL_SPEED + 5}
    assert standoff.read_summary(out)["guidance"].keys() == {"env", "lvfg"}


def test_commands_beyond_the_limits_are_saturated_and_counted(tmp_path):
    with standoff.ChaseEnv(duration=10, guidance=[], out=tmp_path / "run",
                           set={"control.warmup_s": 2}) as env:
        env.reset()
        done = False
        while not done:
            _, done, _ = env.step([(NOMINAL_SPEED, 5.0), (NOMINAL_SPEED, -5.0)])
        metrics = env.summary()["guidance"]["env"]
    frame = standoff.read_timeseries(tmp_path / "run")
    assert frame[frame.t > 0].u_omega.abs().max() == pytest.approx(0.2)  # uav.wmax
    assert metrics["limit_violation_frac"] == 1.0


def test_reset_repeats_the_chase_and_a_new_seed_changes_it():
    def episode(env, seed):
        observations = env.reset(seed)
        trace = [observations[0]["state"]]
        done = False
        while not done:
            observations, done, _ = env.step([(NOMINAL_SPEED, 0.05)] * 2)
            trace.append(observations[0]["track"] and observations[0]["track"]["x"])
        return trace, env.summary()["guidance"]["env"]["target_rmse_m"]

    with standoff.ChaseEnv(duration=15, guidance=[], set={"control.warmup_s": 5}) as env:
        first = episode(env, 3)
        again = episode(env, 3)
        other = episode(env, 4)
    assert first == again
    assert first != other


def test_a_bad_action_raises_naming_it_and_changes_nothing():
    with standoff.ChaseEnv(duration=10, guidance=[]) as env:
        env.reset()
        good = [(NOMINAL_SPEED, 0.0)] * 2
        with pytest.raises(ValueError, match=r"actions: expected 2 pairs .* got 3"):
            env.step(good + [(NOMINAL_SPEED, 0.0)])
        with pytest.raises(ValueError, match=r"actions\[1\]: u_omega is not finite"):
            env.step([(NOMINAL_SPEED, 0.0), (NOMINAL_SPEED, math.nan)])
        with pytest.raises(ValueError, match=r"actions\[0\]: u_v is not finite"):
            env.step([(math.inf, 0.0), (NOMINAL_SPEED, 0.0)])
        with pytest.raises(TypeError, match=r"actions\[0\]: u_v must be a real number, got str"):
            env.step([("40", 0.0), (NOMINAL_SPEED, 0.0)])
        with pytest.raises(TypeError, match=r"actions\[1\]: expected a pair"):
            env.step([(NOMINAL_SPEED, 0.0), 40.0])
        with pytest.raises(ValueError, match=r"actions\[0\]: expected a pair .* got 3 values"):
            env.step([(NOMINAL_SPEED, 0.0, 1.0), (NOMINAL_SPEED, 0.0)])
        with pytest.raises(TypeError, match=r"actions: expected a list"):
            env.step("go")
        # None of these stepped the chase.
        _, _, info = env.step(good)
        assert info["step"] == 1


def test_step_before_reset_raises():
    env = standoff.ChaseEnv(duration=10, guidance=[])
    with pytest.raises(RuntimeError, match=r"reset\(\) before step\(\)"):
        env.step([(NOMINAL_SPEED, 0.0)] * 2)
    with pytest.raises(RuntimeError, match="not ended"):
        env.summary()


def test_closing_an_env_midway_leaves_the_out_folder_as_it_was(tmp_path):
    out = tmp_path / "run"
    standoff.run(duration=10, guidance=["lvfg"], out=out)
    before = folder_digest(out)
    env = standoff.ChaseEnv(duration=10, guidance=[], out=out)
    env.reset()
    for _ in range(5):
        env.step([(NOMINAL_SPEED, 0.0)] * 2)
    env.close()
    assert folder_digest(out) == before


def test_only_one_chase_runs_at_a_time():
    first = standoff.ChaseEnv(duration=10, guidance=[])
    first.reset()
    second = standoff.ChaseEnv(duration=10, guidance=[])
    with pytest.raises(RuntimeError, match="another chase is running"):
        second.reset()
    first.close()
    second.reset()
    second.close()

"""standoff.run with Python laws: they fly the chase beside the built-in ones, on the same drive."""
import math
import pathlib
import sys

import numpy
import pytest

import standoff
from conftest import NOMINAL_SPEED

# The shipped example's law (examples/vector_field_law.py) is the Python law under test.
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples"))
from vector_field_law import VectorFieldLaw  # noqa: E402


def test_a_python_law_flies_a_240_s_chase_and_appears_in_the_summary(tmp_path):
    calls = []

    def law(observation):
        calls.append(observation["slot"])
        return field(observation)

    field = VectorFieldLaw()
    summary = standoff.run(duration=240, guidance=["nmpc"], laws={"field": law}, seed=5,
                           out=tmp_path / "run")
    assert set(summary["guidance"]) == {"nmpc", "field"}
    mine, nmpc = summary["guidance"]["field"], summary["guidance"]["nmpc"]
    assert set(mine) == set(nmpc)  # the same metrics
    assert mine["steps"] == nmpc["steps"]
    # Called once per UAV at each control step, t = 0 and t = 240 s included.
    assert len(calls) == 2 * (round(240 / 0.5) + 1)
    assert calls.count(0) == calls.count(1)
    # It tracks: the field holds the circle and the spacing about as well as the C++ LVFG does
    # (5-9 m, 3-6 deg on this network), far from a law that ignores the car (> 80 m).
    assert mine["mean_standoff_error_m"] < 15
    assert mine["mean_phase_error_deg"] < 15
    assert standoff.read_summary(tmp_path / "run") == summary


def test_a_python_law_sees_the_same_target_truth_placement_and_noise(short_run):
    summary, out = short_run
    frame = standoff.read_timeseries(out)
    lvfg = frame[frame.guidance == "lvfg"].reset_index(drop=True)
    hold = frame[frame.guidance == "hold"].reset_index(drop=True)
    assert len(lvfg) == len(hold) > 0
    for column in ("t", "uav", "target_x", "target_y", "target_vx", "target_vy"):
        numpy.testing.assert_array_equal(lvfg[column], hold[column])
    first = lvfg.t == 0
    # The same initial placement and, at t = 0, the same radar return (the same noise).
    for column in ("x", "y", "psi", "v", "range_m"):
        numpy.testing.assert_array_equal(lvfg[column][first], hold[column][first])
    # And the law did fly: "hold" never turns.
    assert (hold.u_v == NOMINAL_SPEED).all() and (hold.u_omega == 0).all()
    assert not (lvfg.u_omega == 0).all()


def test_the_observation_holds_state_fused_track_measurement_and_partners():
    seen = []

    def law(observation):
        seen.append(observation)
        return (NOMINAL_SPEED, 0.0)

    standoff.run(duration=20, guidance=[], laws={"look": law}, set={"control.warmup_s": 5})
    assert seen
    last = seen[-1]
    assert set(last) == {"t", "slot", "state", "track", "measurement", "partners", "wind"}
    assert last["wind"] == [0.0, 0.0]  # still air: the estimate is exactly zero
    assert len(last["state"]) == 5 and all(math.isfinite(s) for s in last["state"])
    track = last["track"]
    assert set(track) == {"x", "y", "vx", "vy", "cov"}
    cov = numpy.array(track["cov"])
    assert cov.shape == (4, 4)
    numpy.testing.assert_allclose(cov, cov.T, atol=1e-9)
    assert (numpy.linalg.eigvalsh(cov) > 0).all()
    # The times step by Ts and every slot is asked at every step.
    times = sorted({o["t"] for o in seen})
    assert times[0] == 0 and times[1] == pytest.approx(0.5)
    assert {o["slot"] for o in seen} == {0, 1}
    # A measurement, when there is one, is range and azimuth from this UAV to the car.
    measured = [o for o in seen if o["measurement"] is not None]
    assert measured
    for o in measured:
        assert set(o["measurement"]) == {"range", "azimuth"}
        assert o["measurement"]["range"] > 0
        assert -math.pi <= o["measurement"]["azimuth"] <= math.pi
    # The partner is the other UAV, heard with a link delay in steps.
    partners = last["partners"]
    assert [p["slot"] for p in partners] == [1 - last["slot"]]
    assert len(partners[0]["state"]) == 5 and partners[0]["age_steps"] >= 0


def test_the_measurement_agrees_with_the_true_geometry(short_run):
    summary, out = short_run
    frame = standoff.read_timeseries(out)
    hold = frame[(frame.guidance == "hold") & frame.range_m.notna()]
    truth = numpy.hypot(hold.x - hold.target_x, hold.y - hold.target_y)
    # 10 m range noise (the default MTIR); a bias or a swap of axes would be far larger.
    assert abs((hold.range_m - truth).mean()) < 5
    assert (hold.range_m - truth).abs().max() < 60


def test_one_seed_repeats_a_run_with_a_python_law():
    a = standoff.run(duration=30, guidance=["lvfg"], laws={"field": VectorFieldLaw()}, seed=9,
                     set={"control.warmup_s": 5})
    b = standoff.run(duration=30, guidance=["lvfg"], laws={"field": VectorFieldLaw()}, seed=9,
                     set={"control.warmup_s": 5})
    for law in ("lvfg", "field"):
        for key in ("mean_standoff_error_m", "target_rmse_m", "uw_consumption"):
            assert a["guidance"][law][key] == b["guidance"][law][key]


def test_a_law_in_wind_sees_the_estimate_of_its_own_wind_triangle():
    winds = []

    def law(observation):
        winds.append(observation["wind"])
        return (NOMINAL_SPEED, 0.0)

    # 8 m/s from 270 deg (the west): the air moves towards +x.
    standoff.run(duration=60, guidance=[], laws={"look": law},
                 set={"wind.speed_mps": 8, "wind.from_deg": 270, "control.warmup_s": 5})
    wx, wy = winds[-1]
    assert wx == pytest.approx(8.0, abs=1e-6) and wy == pytest.approx(0.0, abs=1e-6)

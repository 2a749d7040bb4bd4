"""standoff.read_summary / read_timeseries load a run folder, the CLI's as well as the API's."""
import json
import subprocess

import pytest

import standoff


def test_the_readers_load_a_run_folder(short_run):
    summary, out = short_run
    assert standoff.read_summary(out) == summary
    with open(out / "summary.json", encoding="utf-8") as f:
        assert json.load(f) == summary
    frame = standoff.read_timeseries(out)
    assert len(frame) == 2 * 2 * (round(60 / 0.5) + 1)  # 2 laws x 2 UAVs x steps
    assert set(frame.guidance) == {"lvfg", "hold"}
    assert frame.guidance.dtype == object and frame.solve_status.dtype == object
    assert frame.partner_age_steps.map(type).eq(str).all()
    for column in ("t", "x", "target_x", "est_x", "range_m", "standoff_error_m"):
        assert frame[column].dtype.kind == "f", column
    # No estimate before the first return, no range without one: NaN, never 0.
    assert frame.range_m.isna().any() == (frame.measured == 0).any()
    assert frame.loc[frame.measured == 0, "range_m"].isna().all()


def test_the_readers_name_what_is_missing(tmp_path):
    with pytest.raises(FileNotFoundError, match="summary.json"):
        standoff.read_summary(tmp_path)
    with pytest.raises(FileNotFoundError, match="timeseries.csv"):
        standoff.read_timeseries(tmp_path)


def test_the_readers_load_what_standoff_run_wrote(tmp_path, standoff_program):
    out = tmp_path / "cli"
    subprocess.run([standoff_program, "run", "--duration", "10", "--guidance", "lvfg",
                    "--no-progress", "--out", str(out)], check=True, capture_output=True)
    frame = standoff.read_timeseries(out)
    assert set(frame.guidance) == {"lvfg"}
    assert standoff.read_summary(out)["guidance"].keys() == {"lvfg"}

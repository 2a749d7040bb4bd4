"""Readers of a run folder (docs/contract.md): summary.json and timeseries.csv."""

import json
import os


def _run_file(run_dir, name):
    path = os.path.join(os.fspath(run_dir), name)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such file (is {os.fspath(run_dir)} a run folder?)")
    return path


def read_summary(run_dir):
    """summary.json of a run folder, as a dict (null metrics are None)."""
    with open(_run_file(run_dir, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def read_timeseries(run_dir):
    """timeseries.csv of a run folder as a pandas DataFrame, one row per UAV and control step.

    Empty cells (no estimate yet, no range measured) are NaN; ``guidance`` and
    ``solve_status`` stay strings, ``partner_age_steps`` too (its ``-;1;9`` lists).
    """
    import pandas

    return pandas.read_csv(
        _run_file(run_dir, "timeseries.csv"),
        dtype={"guidance": str, "solve_status": str, "partner_age_steps": str},
        keep_default_na=False,
        na_values=[""],
    )

"""Diagram.run against the command line: the same numbers, bit for bit."""

import json

import numpy as np
import pytest

import flotilla
from conftest import read_csv


def same_as_cli(cli, tmp_path, diagram, *cli_args, **run_args):
    out = tmp_path / "cli"
    cli("run", diagram, "--out", out, *cli_args)
    header, expected = read_csv(out / "signals.csv")
    result = flotilla.load(diagram).run(**run_args)
    assert result.columns == header
    assert result.data.shape == expected.shape
    # Bit for bit: the same doubles, not merely close ones.
    assert np.array_equal(result.data, expected)
    return result, out


def test_formation_equals_the_command_line_csv_bit_for_bit(cli, tmp_path, repo):
    result, out = same_as_cli(cli, tmp_path, repo / "diagrams/paper/formation.json",
                              "--t-final", "3", t_final=3)
    report = json.loads((out / "run.json").read_text())
    assert result.stats["steps"] == report["statistics"]["steps"]
    assert result.stats["rhs_evaluations"] == report["statistics"]["rhs_evaluations"]
    metrics = json.loads((out / "metrics.json").read_text())
    assert result.metrics == metrics


@pytest.mark.parametrize("name", ["mass_spring_damper", "thermostat", "discrete_pid_loop",
                                  "tank_lookup", "stick_slip"])
def test_examples_equal_the_command_line_csv_bit_for_bit(cli, tmp_path, repo, name):
    same_as_cli(cli, tmp_path, repo / f"diagrams/examples/{name}.json")


def test_events_equal_the_command_line_events_csv(cli, tmp_path, repo):
    result, out = same_as_cli(cli, tmp_path, repo / "diagrams/examples/bouncing_ball.json")
    lines = (out / "events.csv").read_text().splitlines()[1:]
    assert len(result.events) == len(lines) > 3
    for event, line in zip(result.events, lines):
        time, block, what = line.split(",", 2)
        assert event.time == float(time) and event.block == block and event.what == what


def test_out_writes_the_same_files_as_the_command_line(cli, tmp_path, repo):
    diagram = repo / "diagrams/examples/mass_spring_damper.json"
    cli("run", diagram, "--out", tmp_path / "cli")
    result = flotilla.load(diagram).run(out=tmp_path / "py")
    assert (tmp_path / "py/signals.csv").read_bytes() == (tmp_path / "cli/signals.csv").read_bytes()
    assert result.out == str(tmp_path / "py")
    report = json.loads((tmp_path / "py/run.json").read_text())
    assert report["status"] == "completed" and report == result.report


def test_signals_group_vector_columns_and_index_by_name(repo):
    d = flotilla.load_dict({
        "blocks": [{"name": "c", "type": "Constant", "params": {"value": [1.0, 2.0, 3.0]}},
                   {"name": "s", "type": "Integrator", "params": {"initial_condition": [0, 0, 0]}}],
        "connections": [{"from": "c.y", "to": "s.u"}],
        "log": {"v": "s.y", "first": "s.y[0]"},
        "solver": {"t_final": 2.0, "output_interval": 0.5}})
    r = d.run()
    assert r.columns == ["time", "v[0]", "v[1]", "v[2]", "first"]
    assert r.signals["v"].shape == (5, 3)
    # x(t) = c t exactly, to rounding: an integrator of a constant.
    np.testing.assert_allclose(r["v"], np.outer(r.time, [1.0, 2.0, 3.0]), rtol=1e-9, atol=1e-12)
    assert np.array_equal(r["first"], r["v[0]"])
    assert np.array_equal(r.time, [0.0, 0.5, 1.0, 1.5, 2.0])
    with pytest.raises(KeyError, match="no logged signal or column 'w'"):
        r["w"]
    assert not r.data.flags.writeable


def test_settings_override_the_diagram_and_are_checked(repo):
    d = flotilla.load(repo / "diagrams/examples/mass_spring_damper.json")
    r = d.run(t_final=1.0, output_interval=0.25, solver="rk4", rk4_step=0.01)
    assert r.end_time == 1.0 and len(r.time) == 5
    assert r.report["solver"]["method"] == "rk4"
    with pytest.raises(flotilla.DiagramError, match=r"run\(rtol=-1\)"):
        d.run(rtol=-1.0)
    with pytest.raises(flotilla.DiagramError, match="unknown|method"):
        d.run(solver="euler")
    with pytest.raises(flotilla.DiagramError, match="expected a number"):
        d.run(t_final="10")
    with pytest.raises(flotilla.DiagramError, match="expected a number"):
        d.run(t_final=True)


def test_runs_of_one_diagram_repeat_exactly(repo):
    d = flotilla.load(repo / "diagrams/examples/van_der_pol_stiff.json")
    a = d.run(t_final=50)
    b = d.run(t_final=50)
    assert np.array_equal(a.data, b.data)


def test_to_pandas_indexes_by_time(repo):
    pandas = pytest.importorskip("pandas")
    r = flotilla.load(repo / "diagrams/examples/mass_spring_damper.json").run()
    frame = r.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == r.columns[1:]
    assert np.array_equal(frame.index.to_numpy(), r.time)
    assert np.array_equal(frame.to_numpy(), r.data[:, 1:])


def test_solver_failure_raises_with_the_partial_result():
    # x' = x^2, x(0) = 1: x = 1 / (1 - t) leaves every bound at t = 1.
    blowup = {
        "blocks": [{"name": "x", "type": "Integrator", "params": {"initial_condition": 1.0}},
                   {"name": "square", "type": "Fcn", "params": {"expression": "u1^2"}}],
        "connections": [{"from": "x.y", "to": "square.u1"}, {"from": "square.y", "to": "x.u"}],
        "log": {"x": "x.y"},
        "solver": {"t_final": 2.0, "output_interval": 0.1}}
    with pytest.raises(flotilla.SolverError) as caught:
        flotilla.load_dict(blowup).run()
    partial = caught.value.result
    assert partial.status == "failed" and 0.9 < partial.end_time < 1.0 + 1e-9
    assert str(caught.value) == partial.message
    # The rows before the failure, each on x = 1 / (1 - t).
    assert len(partial.time) >= 9
    np.testing.assert_allclose(partial["x"][:9], 1.0 / (1.0 - partial.time[:9]), rtol=1e-4)

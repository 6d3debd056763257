"""Errors from Python: DiagramError (a ValueError) with the file, the JSON path and the
command line's text; bad arguments of every function."""

import json
import os

import pytest

import flotilla

BAD = sorted((p for p in (os.path.join(d, f) for d, _, fs in
                          os.walk(os.path.join(os.path.dirname(__file__), "..", "data", "bad"))
                          for f in fs) if p.endswith(".json")))


@pytest.mark.parametrize("path", BAD, ids=lambda p: os.path.relpath(p, os.path.dirname(p) + "/.."))
def test_every_bad_diagram_raises_the_command_lines_error(cli, path):
    checked = cli("check", path, check=False)
    if checked.returncode == 0:
        pytest.skip("fails only when run")  # a solver or run-time problem, tested elsewhere
    assert checked.returncode == 2
    with pytest.raises(flotilla.FlotillaError) as caught:
        flotilla.load(path)
    # The same text as `flotilla: error: ...` on the command line's standard error.
    assert checked.stderr == f"flotilla: error: {caught.value}\n"
    if isinstance(caught.value, flotilla.DiagramError) and caught.value.file is not None:
        assert str(caught.value).startswith(caught.value.file)


def test_diagram_error_is_a_value_error_with_file_and_pointer(tmp_path):
    path = tmp_path / "gain.json"
    path.write_text(json.dumps({
        "blocks": [{"name": "k", "type": "Gain", "params": {"gain": "twelve"}}],
        "log": {"y": "k.y"}}))
    with pytest.raises(ValueError) as caught:
        flotilla.load(path)
    e = caught.value
    assert isinstance(e, flotilla.DiagramError)
    assert e.file == str(path)
    assert e.pointer == "/blocks/0/params/gain"
    assert str(e).startswith(f"{path}: /blocks/0/params/gain: ")


def test_load_dict_errors_are_located_at_the_dicts_place(tmp_path):
    with pytest.raises(flotilla.DiagramError) as caught:
        flotilla.load_dict({"blocks": [{"name": "a", "type": "NoSuchBlock"}]}, base_dir=tmp_path)
    assert caught.value.file == str(tmp_path / "<dict>.json")
    assert caught.value.pointer == "/blocks/0/type"
    assert "NoSuchBlock" in str(caught.value)


@pytest.mark.parametrize("bad, message", [
    ({"blocks": "none"}, "/blocks"),
    ({"blocks": [], "unknown_key": 1}, "unknown_key"),
    ({"blocks": [{"name": "c", "type": "Constant", "params": {"value": 1}}],
      "connections": [{"from": "c.y", "to": "nowhere.u"}]}, "nowhere"),
    ({"blocks": [{"name": "c", "type": "Constant", "params": {"value": 1}}],
      "log": {"y": "c.z"}}, "c.z"),
    ({"blocks": [{"name": "s", "type": "Sum", "params": {"signs": "+-"}}],
      "connections": [{"from": "s.y", "to": "s.u1"}, {"from": "s.y", "to": "s.u2"}]},
     "algebraic loop"),
])
def test_load_dict_refuses_what_a_file_would(bad, message):
    with pytest.raises(flotilla.DiagramError, match=message):
        flotilla.load_dict(bad)


def test_arguments_of_the_wrong_kind_are_refused(repo, tmp_path):
    diagram = repo / "diagrams/examples/mass_spring_damper.json"
    with pytest.raises(flotilla.DiagramError, match="no parameter 'nope'"):
        flotilla.load(diagram, params={"nope": 1})
    with pytest.raises(flotilla.DiagramError, match="not JSON"):
        flotilla.load(diagram, params={"m": float("nan")})
    with pytest.raises(flotilla.DiagramError, match="not JSON"):
        flotilla.load(diagram, params={"m": object()})
    with pytest.raises(flotilla.DiagramError, match="not JSON"):
        flotilla.load_dict({"blocks": [], "x": float("inf")})
    with pytest.raises(TypeError):
        flotilla.load(diagram, params=[1, 2])
    with pytest.raises(TypeError):
        flotilla.load_dict("not a dict")
    with pytest.raises(flotilla.DiagramError, match="max_blocks"):
        flotilla.load(diagram, max_blocks=0)
    with pytest.raises(flotilla.DiagramError, match="more than 2 blocks"):
        flotilla.load(diagram, max_blocks=2)
    with pytest.raises(flotilla.DiagramError):
        flotilla.load(tmp_path / "missing.json")
    with pytest.raises(flotilla.DiagramError, match="not a regular file|directory"):
        flotilla.load(tmp_path)
    with pytest.raises(flotilla.DiagramError, match="no solver setting 'tolerance'"):
        flotilla.load(diagram)._handle.run({"tolerance": 1.0}, None)
    with pytest.raises(TypeError):
        flotilla.load(diagram).run(tolerance=1.0)


def test_out_that_cannot_be_a_folder_is_refused_before_running(repo, tmp_path):
    a_file = tmp_path / "file"
    a_file.write_text("x")
    d = flotilla.load(repo / "diagrams/examples/mass_spring_damper.json")
    with pytest.raises(flotilla.FlotillaError, match="the path is a regular file"):
        d.run(out=a_file)
    assert a_file.read_text() == "x"


def test_a_huge_run_is_refused_before_it_starts(repo):
    d = flotilla.load(repo / "diagrams/examples/mass_spring_damper.json")
    with pytest.raises(flotilla.DiagramError, match=r"run\(output_interval=1e-12\)"):
        d.run(output_interval=1e-12)


def test_plugins_that_are_not_plugins_are_refused(tmp_path):
    not_a_library = tmp_path / "libfake.so"
    not_a_library.write_text("not ELF")
    with pytest.raises(flotilla.DiagramError) as caught:
        flotilla.load_plugin(not_a_library)
    assert caught.value.file == str(not_a_library)
    with pytest.raises(flotilla.DiagramError):
        flotilla.load_plugin(tmp_path / "missing.so")


def test_numpy_numbers_are_numbers_and_bools_are_not(repo):
    import numpy as np
    d = flotilla.load(repo / "diagrams/examples/mass_spring_damper.json")
    assert d.run(t_final=np.int64(2), rtol=np.float32(1e-6)).end_time == 2.0
    with pytest.raises(flotilla.DiagramError, match="expected a number, got bool_"):
        d.run(t_final=np.bool_(True))
    with pytest.raises(flotilla.DiagramError, match="expected a string, got int"):
        d.run(solver=3)


def test_unknown_variants_and_parameters_are_named_as_the_keywords_given(repo):
    # Python's keywords, not the command line's options.
    msd = repo / "diagrams/examples/mass_spring_damper.json"
    with pytest.raises(flotilla.DiagramError,
                       match=r"variants=\{'nope': 'x'\}: the diagram has no variant 'nope'"):
        flotilla.load(msd, variants={"nope": "x"})
    with pytest.raises(flotilla.DiagramError,
                       match=r"/variants/force: variants=\{'force': 'x'\}: no choice 'x'"):
        flotilla.load(msd, variants={"force": "x"})
    with pytest.raises(flotilla.DiagramError,
                       match=r"params=\{'zeta': \.\.\.\}: the diagram has no parameter 'zeta'"):
        flotilla.load(msd, params={"zeta": 1})

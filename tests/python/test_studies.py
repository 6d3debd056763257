"""compare and sweep from Python against `flotilla compare` and `flotilla sweep`."""

import json

import numpy as np
import pytest

import flotilla
from conftest import read_csv


def test_compare_equals_the_command_lines_comparison(cli, repo, tmp_path):
    path = repo / "diagrams/paper/formation.json"
    cli("compare", path, "--variant", "adaptation=pndsc,ndsc", "--t-final", "2", "--no-figures",
        "--out", tmp_path / "cli")
    expected = json.loads((tmp_path / "cli/comparison.json").read_text())
    c = flotilla.compare(path, variant="adaptation", t_final=2)
    assert c.choices == ["pndsc", "ndsc"] and c.completed
    for choice in c.choices:
        header, data = read_csv(tmp_path / "cli" / choice / "signals.csv")
        assert c.runs[choice].columns == header
        assert np.array_equal(c.runs[choice].data, data)
        metrics = json.loads((tmp_path / "cli" / choice / "metrics.json").read_text())
        assert c.metrics[choice] == metrics
    assert expected  # comparison.json is written and not empty
    # The table: one row per scalar, the ratio of the two choices.
    rows = [i for i, (m, e) in enumerate(zip(c.table["metric"], c.table["element"]))
            if m == "wdot_L2"]
    assert len(rows) == 5  # one per vessel
    for k, i in enumerate(rows):
        a = c.metrics["pndsc"]["wdot_L2"][k]
        b = c.metrics["ndsc"]["wdot_L2"][k]
        assert c.table["pndsc"][i] == a and c.table["ndsc"][i] == b
        assert c.table["ratio"][i] == pytest.approx(b / a, rel=1e-15)
    frame = pytest.importorskip("pandas").DataFrame(c.table)
    assert frame.equals(c.to_pandas())


def test_compare_with_out_writes_what_the_command_line_writes(cli, repo, tmp_path):
    path = repo / "diagrams/paper/formation.json"
    cli("compare", path, "--variant", "adaptation=pndsc,ndsc", "--t-final", "1", "--no-figures",
        "--out", tmp_path / "cli")
    c = flotilla.compare(path, choices=["pndsc", "ndsc"], t_final=1, figures=False,
                         out=tmp_path / "py")
    for name in ("pndsc/signals.csv", "ndsc/signals.csv", "ndsc/metrics.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()

    def without_timings(text):  # the runs' rows end in their wall time
        return [line for line in text.splitlines() if "| completed |" not in line]

    assert without_timings((tmp_path / "py/comparison.md").read_text()) == without_timings(
        (tmp_path / "cli/comparison.md").read_text())
    assert c.table_path == str(tmp_path / "py/comparison.md")
    assert c.runs["ndsc"].report["status"] == "completed"
    header, data = read_csv(tmp_path / "py/ndsc/signals.csv")
    assert np.array_equal(c.runs["ndsc"].data, data)
    assert "z1_1" in c.runs["ndsc"].signals or len(c.runs["ndsc"].signals) > 10


def test_compare_refuses_unknown_variants_and_choices(repo):
    path = repo / "diagrams/paper/formation.json"
    with pytest.raises(flotilla.DiagramError, match="no variant 'colour'"):
        flotilla.compare(path, variant="colour")
    with pytest.raises(flotilla.DiagramError, match="fast"):
        flotilla.compare(path, choices=["pndsc", "fast"], t_final=0.1)


def sweep_spec():
    return {"diagram": "diagrams/paper/formation.json",
            "variants": {"adaptation": ["pndsc", "ndsc"]},
            "parameters": {"Gamma": [1000, 10000]},
            "seeds": {"parameter": "seed", "count": 2, "first": 1},
            "solver": {"t_final": 0.5},
            "metrics": ["wdot_L2", "z1_final"]}


def test_sweep_of_a_dict_equals_the_command_lines_sweep(cli, repo, tmp_path):
    spec_file = tmp_path / "sweep.json"
    spec = sweep_spec()
    spec["diagram"] = str(repo / spec["diagram"])
    spec_file.write_text(json.dumps(spec))
    cli("sweep", spec_file, "--quiet", "--out", tmp_path / "cli")
    s = flotilla.sweep(sweep_spec(), base_dir=repo, out=tmp_path / "py")
    assert s.complete and len(s.cases["case"]) == 8
    assert s.cases_csv == (tmp_path / "cli/cases.csv").read_text()
    assert (tmp_path / "py/cases.csv").read_text() == (tmp_path / "cli/cases.csv").read_text()
    expected = json.loads((tmp_path / "cli/summary.json").read_text())
    assert s.summary["sweep"] == str(repo / "<dict>.json")  # where the dict is taken to be
    del s.summary["sweep"], expected["sweep"]
    assert s.summary == expected
    # The table's columns: cases.csv's, as arrays.
    assert list(s.cases["adaptation"]) == ["pndsc"] * 4 + ["ndsc"] * 4
    assert list(s.cases["Gamma"]) == [1000, 1000, 10000, 10000] * 2
    assert list(s.cases["seed"]) == [1, 2] * 4
    assert set(s.cases["status"]) == {"completed"}
    pandas = pytest.importorskip("pandas")
    frame = s.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and frame.shape == (8, len(s.cases))
    assert list(frame["seed"]) == [1, 2] * 4
    header, data = read_csv_rows(tmp_path / "cli/cases.csv")
    column = header.index("wdot_L2[vessel 1]") if "wdot_L2[vessel 1]" in header else None
    if column is not None:
        assert np.array_equal(s.cases["wdot_L2[vessel 1]"], [float(r[column]) for r in data])


def read_csv_rows(path):
    import csv
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_sweep_from_its_file(repo, tmp_path):
    spec_file = tmp_path / "sweep.json"
    spec = sweep_spec()
    spec["diagram"] = str(repo / spec["diagram"])
    del spec["variants"], spec["parameters"]
    spec_file.write_text(json.dumps(spec))
    s = flotilla.sweep(spec_file, seeds=3, t_final=0.2)
    assert s.case_count == 3 and list(s.cases["seed"]) == [1, 2, 3]
    assert s.out is None


def test_sweep_errors_name_the_sweep(tmp_path):
    with pytest.raises(flotilla.DiagramError) as caught:
        flotilla.sweep({"diagram": "missing.json", "seeds": {"count": 0}}, base_dir=tmp_path)
    assert caught.value.file == str(tmp_path / "<dict>.json")
    assert caught.value.pointer == "/seeds/count"


def test_blocks_lists_the_catalog_as_the_command_line(cli):
    catalog = flotilla.blocks()
    listed = [line.split("  [")[0] for line in cli("blocks").stdout.splitlines()
              if line and not line.startswith(" ")]
    assert sorted(catalog) == sorted(listed)
    gain = catalog["Gain"]
    assert gain["plugin"] is None
    assert [p["name"] for p in gain["inputs"]] == ["u"]
    assert any(p["name"] == "gain" for p in gain["params"])


def test_compare_needs_two_different_choices(repo):
    path = repo / "diagrams/paper/formation.json"
    with pytest.raises(flotilla.DiagramError, match="at least two choices"):
        flotilla.compare(path, choices=["pndsc"])
    with pytest.raises(flotilla.DiagramError, match="'ndsc' is given twice"):
        flotilla.compare(path, choices=["ndsc", "ndsc"])


def test_sweep_arguments_are_checked(repo):
    import numpy as np
    spec = sweep_spec()
    with pytest.raises(flotilla.DiagramError, match=r"seeds=0"):
        flotilla.sweep(spec, base_dir=repo, seeds=0)
    with pytest.raises(flotilla.DiagramError, match="max_blocks"):
        flotilla.sweep(spec, base_dir=repo, max_blocks=0)
    # NumPy values in a sweep dict are the numbers they hold.
    spec = {"diagram": "diagrams/paper/formation.json",
            "parameters": {"Gamma": np.array([1000.0, 2000.0])},
            "solver": {"t_final": np.float64(0.2)}, "metrics": ["z1_final"]}
    s = flotilla.sweep(spec, base_dir=repo)
    assert list(s.cases["Gamma"]) == [1000.0, 2000.0] and s.complete
    with pytest.raises(flotilla.DiagramError, match="not JSON"):
        flotilla.sweep({"diagram": "x.json", "solver": {"t_final": float("nan")}})

"""load_dict: a diagram made in a script equals the same diagram from a file."""

import json
import math

import numpy as np

import flotilla


def test_the_formation_as_a_dict_equals_its_file(repo):
    path = repo / "diagrams/paper/formation.json"
    as_dict = json.loads(path.read_text())
    from_file = flotilla.load(path).run(t_final=2)
    # Its subsystems are found relative to base_dir, as they are relative to the file.
    from_dict = flotilla.load_dict(as_dict, base_dir=path.parent).run(t_final=2)
    assert from_dict.columns == from_file.columns
    assert np.array_equal(from_dict.data, from_file.data)
    assert from_dict.metrics == from_file.metrics


def test_a_generated_chain_of_instances_runs(repo):
    # n first-order lags in series, made in a loop: x_k' = (x_{k-1} - x_k) / tau.
    n, tau = 4, 0.5
    blocks = [{"name": "u", "type": "Constant", "params": {"value": 1.0}}]
    connections = []
    for k in range(1, n + 1):
        blocks.append({"name": f"lag{k}", "type": "TransferFunction",
                       "params": {"numerator": [1.0], "denominator": [tau, 1.0]}})
        source = "u.y" if k == 1 else f"lag{k - 1}.y"
        connections.append({"from": source, "to": f"lag{k}.u"})
    d = flotilla.load_dict({"blocks": blocks, "connections": connections,
                            "log": {"x": f"lag{n}.y"},
                            "solver": {"t_final": 4.0, "output_interval": 0.5,
                                       "rtol": 1e-10, "atol": 1e-12}})
    r = d.run()
    # The step response of n equal lags: 1 - exp(-s) sum_{j<n} s^j / j!, s = t / tau.
    s = r.time / tau
    expected = 1.0 - np.exp(-s) * sum(s**j / math.factorial(j) for j in range(n))
    np.testing.assert_allclose(r["x"], expected, atol=1e-8)
    assert [b["name"] for b in d.blocks] == ["u"] + [f"lag{k}" for k in range(1, n + 1)]


def test_with_params_and_with_variants_derive_new_diagrams(repo):
    path = repo / "diagrams/paper/formation.json"
    d = flotilla.load(path)
    assert d.variants["vessel1/adaptation"]["choice"] == "pndsc"
    assert d.variants["vessel5/adaptation"]["choices"] == ["pndsc", "ndsc"]
    ndsc = d.with_variants(adaptation="ndsc")  # by name: every vessel's
    assert {v["choice"] for v in ndsc.variants.values() if v["name"] == "adaptation"} == {"ndsc"}
    assert d.variants["vessel1/adaptation"]["choice"] == "pndsc"  # unchanged
    seeded = d.with_params(seed=7)
    assert seeded.parameters["seed"] == 7 and d.parameters["seed"] != 7
    # The same as loading with those values.
    again = flotilla.load(path, variants={"adaptation": "ndsc"}, params={"seed": 7})
    both = ndsc.with_params({"seed": 7})
    assert np.array_equal(both.run(t_final=0.5).data, again.run(t_final=0.5).data)


def test_inspection_matches_the_command_lines_check(repo, cli):
    path = repo / "diagrams/paper/formation.json"
    d = flotilla.load(path)
    checked = cli("check", path).stdout
    assert f"{len(d.blocks)} blocks" in checked
    kinds = {b["type"] for b in d.blocks}
    assert "Integrator" in kinds or len(kinds) > 5
    assert d.size["continuous_states"] == sum(b["continuous_states"] for b in d.blocks)
    assert d.solver["method"] == "bdf"
    assert "wdot_L2" in d.metrics
    # The vessels' conditions of Theorems 1 and 2, as `flotilla check` prints them.
    assert d.conditions["vessel3/kappa_i12"]["holds"] is False
    assert d.conditions["vessel3/kappa_i12"]["value"] == 13.8 - 1.0 - 676.0 / 2.0
    assert d.conditions["vessel3/kappa_i11"]["holds"] is True
    assert "vessel3/kappa_i12" in checked and "FAILS" in checked
    some = d.blocks[0]
    assert {"name", "type", "origin", "inputs", "outputs", "sample_time"} <= set(some)

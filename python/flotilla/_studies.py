"""Comparisons of a variant's choices and sweeps of parameters and seeds."""

import json
import math
import os

import numpy as np

from . import _flotilla
from ._diagram import (_json_default, _max_blocks, _params_text, _raise_what_a_handler_raised,
                       _variants_text, load)
from ._errors import DiagramError, RunInterrupted, SolverError
from ._result import Result, _optional_pandas


def _flatten(name, value, labels):
    """(row label, number) per scalar of a metric, as comparison.md's rows."""
    if not isinstance(value, list):
        return [(name, "", value)]
    rows = []
    for i, entry in enumerate(value):
        label = labels[i] if i < len(labels) else str(i + 1)
        if isinstance(entry, list):
            rows += [(name, f"{label} [{j}]", x) for j, x in enumerate(entry)]
        else:
            rows.append((name, label, entry))
    return rows


def _number(value):
    return float(value) if isinstance(value, (int, float)) and value is not None else math.nan


class Comparison:
    """The runs of one diagram for each choice of a variant (flotilla.compare).

    Attributes:
        variant: the variant compared; choices: its choices, in order.
        runs: choice -> Result.
        metrics: choice -> the run's metrics.
        table: the metrics side by side as a dict of arrays: "metric", "element" (the row
            of a list metric: its label), one array per choice and, for two choices,
            "ratio" (second / first), as comparison.md has them.
        completed: whether every run completed.
        out: the directory written (compare(out=...)), else None; table_path and
            figure_paths there.
    """

    def __init__(self, variant, choices, runs, labels, out=None, table_path=None,
                 figure_paths=()):
        self.variant = variant
        self.choices = list(choices)
        self.runs = runs
        self.metrics = {c: runs[c].metrics for c in self.choices if c in runs}
        self.out = out
        self.table_path = table_path
        self.figure_paths = list(figure_paths)
        self.completed = all(c in runs and runs[c].completed for c in self.choices)
        self.table = self._table(labels)

    def _table(self, labels):
        first = self.metrics.get(self.choices[0], {})
        rows = []
        for name in labels:
            rows += [(n, element) for n, element, _ in _flatten(name, first.get(name),
                                                                labels[name])]
        table = {"metric": np.array([r[0] for r in rows], dtype=object),
                 "element": np.array([r[1] for r in rows], dtype=object)}
        for choice in self.choices:
            values = {}
            for name in labels:
                for n, element, x in _flatten(name, self.metrics.get(choice, {}).get(name),
                                              labels[name]):
                    values[(n, element)] = _number(x)
            table[choice] = np.array([values.get(r, math.nan) for r in rows], dtype=float)
        if len(self.choices) == 2:
            a, b = table[self.choices[0]], table[self.choices[1]]
            with np.errstate(divide="ignore", invalid="ignore"):
                table["ratio"] = np.where(a != 0, b / np.where(a != 0, a, 1), math.nan)
        return table

    def to_pandas(self):
        """The table as a pandas DataFrame. Needs pandas."""
        return _optional_pandas().DataFrame(self.table)

    def __repr__(self):
        return f"<flotilla.Comparison {self.variant} = {', '.join(self.choices)}>"


def _overrides(t_final, solver, rtol, atol, output_interval):
    values = dict(t_final=t_final, solver=solver, rtol=rtol, atol=atol,
                  output_interval=output_interval)
    return {k: v for k, v in values.items() if v is not None}


def compare(path, variant="adaptation", choices=None, variants=None, params=None, out=None,
            figures=True, t_final=None, solver=None, rtol=None, atol=None,
            output_interval=None, max_blocks=None):
    """Runs a diagram once per choice of a variant and compares the metrics, as
    `flotilla compare --variant adaptation=pndsc,ndsc` does.

    Args:
        path: the diagram file.
        variant: the variant compared (its name or path).
        choices: the choices to run, in order; None: all of the variant's choices.
        variants, params: the other variants' choices and parameter values (the same for
            every run).
        out: a directory to also write what `flotilla compare --out DIR` writes
            (DIR/<choice>/, comparison.md, comparison.json and, with figures, the figures).
        figures: draw the diagram's figures into out/figures (gnuplot).
        t_final, solver, rtol, atol, output_interval: solver overrides for every run.
        max_blocks: as for load().

    Returns:
        Comparison: the runs (Results), metrics and their table. A run that fails does not
        raise: its Result says so (``Comparison.completed`` is False).

    Raises:
        DiagramError: an unknown variant or choice, a bad setting (before anything runs).
        RunInterrupted: Ctrl-C; ``.result`` holds the Comparison of what ran.
    """
    path = os.fspath(path)
    fixed = dict(variants or {})
    first = load(path, variants=fixed, params=params, max_blocks=max_blocks)
    matches = [v for p, v in first.variants.items() if variant in (p, v["name"])]
    if not matches:
        raise DiagramError(f"compare: the diagram has no variant '{variant}' (its variants: "
                           f"{', '.join(first.variants) or 'none'})", first.file)
    if choices is None:
        choices = matches[0]["choices"]
    choices = [str(c) for c in choices]
    if len(choices) < 2:
        raise DiagramError(f"compare: variant {variant} needs at least two choices to compare "
                           f"(got {', '.join(choices) or 'none'})", first.file)
    for choice in choices:
        if choices.count(choice) > 1:
            raise DiagramError(f"compare: the choice '{choice}' is given twice (each choice is "
                               "run once)", first.file)
    overrides = _overrides(t_final, solver, rtol, atol, output_interval)
    labels = first._metric_labels
    diagrams = {c: first.with_variants({variant: c}) for c in choices}  # all load first
    if out is not None:
        out = os.fspath(out)
        raw = _flotilla.compare_into(path, variant, choices, _variants_text(fixed),
                                     _params_text(params), overrides, out, figures,
                                     _max_blocks(max_blocks))
        runs = {}
        for choice, run in raw["runs"].items():
            folder = os.path.join(out, choice)
            report_file = os.path.join(folder, "run.json")
            if run["status"] not in ("completed", "stopped"):
                report_file += ".partial"
            with open(report_file, encoding="utf-8") as f:
                report = json.load(f)
            run["log"] = diagrams[choice]._log_widths
            runs[choice] = Result(run, report=report, out=folder)
        comparison = Comparison(variant, choices, runs, labels, out, raw["table"], raw["figures"])
        _raise_what_a_handler_raised(raw, "compare", comparison)
        return comparison
    runs = {}
    for choice in choices:
        try:
            runs[choice] = diagrams[choice].run(**overrides)
        except SolverError as e:
            runs[choice] = e.result
        except RunInterrupted as e:
            runs[choice] = e.result
            raise RunInterrupted("compare interrupted",
                                 Comparison(variant, choices, runs, labels)) from None
    return Comparison(variant, choices, runs, labels)


class Sweep:
    """The cases of a sweep and their results (flotilla.sweep).

    Attributes:
        cases: one entry per case, as a dict of arrays (cases.csv's columns): "case",
            each variant, each swept parameter, the seed, "status", each metric (NaN where
            a case has none), "message", "steps", "wall_seconds".
        summary: per group of cases that differ only in the seed: count, mean, standard
            deviation, minimum and maximum of each metric (summary.json).
        summary_markdown: summary.md's text; cases_csv: cases.csv's text.
        complete: whether every case ran (False after Ctrl-C).
        out: the directory written (sweep(out=...)), else None.
    """

    def __init__(self, raw, out):
        self.out = out
        self.complete = raw["complete"]
        self.case_count = raw["case_count"]
        self.summary = json.loads(raw["summary"])
        self.summary_markdown = raw["summary_md"]
        self.cases_csv = raw["cases_csv"]
        self.cases = self._cases_table(raw)

    @staticmethod
    def _cases_table(raw):
        cases = raw["cases"]
        metrics = []
        for c in cases:
            metrics += [m for m in c["metrics"] if m not in metrics]
        table = {"case": np.array([c["index"] for c in cases], dtype=int)}
        for name in raw["variants"]:
            table[name] = np.array([c["variants"][name] for c in cases], dtype=object)
        for name in raw["parameters"]:
            values = [json.loads(c["parameters"][name]) for c in cases]
            numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
            table[name] = np.array(values, dtype=float if numeric else object)
        if raw["seed_parameter"] is not None:
            table[raw["seed_parameter"]] = np.array([c["seed"] for c in cases], dtype=int)
        table["status"] = np.array(["completed" if c["completed"] else "failed" for c in cases],
                                   dtype=object)
        for m in metrics:
            table[m] = np.array([c["metrics"].get(m, math.nan) if c["completed"] else math.nan
                                 for c in cases], dtype=float)
        table["message"] = np.array([c["message"] for c in cases], dtype=object)
        table["steps"] = np.array([c["steps"] for c in cases], dtype=int)
        table["wall_seconds"] = np.array([c["wall_seconds"] for c in cases], dtype=float)
        return table

    def to_pandas(self):
        """The cases as a pandas DataFrame. Needs pandas."""
        return _optional_pandas().DataFrame(self.cases)

    def __repr__(self):
        return (f"<flotilla.Sweep {len(self.cases['case'])} of {self.case_count} cases"
                f"{'' if self.complete else ' (interrupted)'}>")


def sweep(path_or_dict, base_dir=".", t_final=None, seeds=None, out=None, max_blocks=None):
    """Runs the cases of a sweep file (docs/sweeps.md), as `flotilla sweep` does.

    Args:
        path_or_dict: the sweep file, or its JSON as a dict (its "diagram" then relative
            to base_dir).
        t_final: the final time of every case (`--t-final`); seeds: the number of seeds
            (`--seeds`).
        out: a directory to also write cases.csv, summary.json, summary.md and sweep.json.
        max_blocks: as for load().

    Returns:
        Sweep: the cases table (dict of NumPy arrays) and the summary. A case that fails
        does not raise: its status and message say why.

    Raises:
        DiagramError: a bad sweep file or diagram (before any case runs).
        RunInterrupted: Ctrl-C; ``.result`` holds the Sweep of the cases done.
    """
    text = None
    if isinstance(path_or_dict, dict):
        try:
            text = json.dumps(path_or_dict, allow_nan=False, default=_json_default)
        except (TypeError, ValueError) as e:
            raise DiagramError(f"sweep: the sweep is not JSON: {e}") from None
        path = os.path.join(os.fspath(base_dir), "<dict>.json")
    else:
        path = os.fspath(path_or_dict)
    out_dir = None if out is None else os.fspath(out)
    try:
        raw = _flotilla.sweep(path, text, None if t_final is None else float(t_final),
                              None if seeds is None else int(seeds), out_dir,
                              _max_blocks(max_blocks))
    except DiagramError as e:
        # The sweep file's own errors name it at the start of their text.
        if e.file is None and str(e).startswith(path + ": "):
            e.file = path
            rest = str(e)[len(path) + 2:]
            if rest.startswith("/") and ": " in rest:
                e.pointer = rest.split(": ", 1)[0]
        raise
    result = Sweep(raw, out_dir)
    _raise_what_a_handler_raised(raw, "sweep", result)
    return result


def blocks():
    """The block catalog: type name -> {"category", "summary", "plugin" (its file, or
    None), "inputs", "outputs" (name, width, doc), "params" (name, type, required,
    default, doc)}, as `flotilla blocks` lists it (plugins loaded so far included)."""
    return {b["name"]: {k: v for k, v in b.items() if k != "name"}
            for b in json.loads(_flotilla.catalog())}

#!/usr/bin/python3
"""Validates the diagram files against schema/diagram.schema.json.

Usage: validate_diagrams.py REPO_ROOT [FLOTILLA_BINARY]

1. The schema is a valid draft-07 schema.
2. Every *.json under REPO_ROOT/diagrams (recursively) validates against it.
3. Documents written here are judged as expected: a few valid ones are accepted and
   deliberately wrong ones are rejected (so that a schema that accepts anything fails),
   for every section (blocks of each library, subsystems, variants, log, solver, metrics,
   figures, $include); the files they include (DATA_FILES) are written next to them.
4. With FLOTILLA_BINARY (CTest passes it):
   - the schema's block "type" enum is the set of types `flotilla blocks` prints, and the
     schema's parameters of each type (names, and which are required) are the ones it prints,
     so a new block type or parameter without a schema entry fails this test;
   - `flotilla check` agrees with the schema on the documents of 3: it loads the valid
     ones and rejects the wrong ones.

Prints every file and case with OK or the error; exits 1 on any failure.
Needs Debian's python3-jsonschema (scripts/setup.sh installs it), hence /usr/bin/python3.
"""
import copy
import json
import os
import re
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("error: the Python module jsonschema is missing (Debian package python3-jsonschema; "
          "scripts/setup.sh installs it); run this script with /usr/bin/python3")
    sys.exit(1)

failures = []


def report(label, ok, detail=""):
    print(f"{label}: {'OK' if ok else 'FAIL'}{(' (' + detail + ')') if detail else ''}")
    if not ok:
        failures.append(label)


def where(error):
    return "/" + "/".join(str(p) for p in error.absolute_path)


def first_error(validator, document):
    """The most relevant validation error, or None if the document is valid. When it is
    one alternative of an anyOf/oneOf (a value or an expression, ...), the whole anyOf is
    returned with a message listing what each alternative expected."""
    error = jsonschema.exceptions.best_match(validator.iter_errors(document))
    if error is None:
        return None
    if error.parent is not None and error.parent.validator in ("anyOf", "oneOf"):
        error = error.parent
    if error.validator in ("anyOf", "oneOf") and error.context:
        reasons = []
        for e in error.context:
            if e.message not in reasons:
                reasons.append(e.message)
        error.message = " or ".join(reasons)
    return error


# ---------------------------------------------------------------------------------------
# Documents judged by the schema (and, with the binary, by the loader).

CLOCK = {"name": "c", "type": "Clock"}


def diagram(*blocks, **sections):
    doc = {"blocks": list(blocks) if blocks else [copy.deepcopy(CLOCK)]}
    doc.update(sections)
    return doc


# A subsystem file for the cases below, written next to them as sub.json.
SUBSYSTEM = {
    "$schema": "../schema/diagram.schema.json",
    "description": "y = g * u, or y = -g * u with the variant sign=negative",
    "parameters": {"g": None, "offset": "=0 * g"},
    "blocks": [
        {"name": "u", "type": "Inport", "params": {"width": 2}},
        {"name": "gain", "type": "Gain", "params": {"gain": "=g", "width": 2}},
        {"name": "y", "type": "Outport", "params": {"width": 2}},
    ],
    "variants": {
        "sign": {
            "default": "positive",
            "choices": {
                "positive": {"connections": [{"from": "u", "to": "gain"}]},
                "negative": {
                    "blocks": [{"name": "minus", "type": "Gain", "params": {"gain": -1, "width": 2}}],
                    "connections": [{"from": "u", "to": "minus"}, {"from": "minus.y", "to": "gain.u"}],
                },
            },
        }
    },
    "connections": [{"from": "gain.y", "to": "y"}],
    "log": {"ignored": "gain.y"},
    "solver": {"t_final": 1},
}

# Data files for {"$include"}, written next to the cases as well.
MODEL = {
    "description": "CyberShip II, as in models/cybership2.json",
    "M": [[25.8, 0.0, 0.0], [0.0, 33.8, 1.0948], [0.0, 1.0948, 2.76]],
    "coriolis": {"m11": 25.8, "m22": 33.8, "m23": 1.0948},
    "damping": {"d11": [0.72, 1.33, 5.87], "d22": [0.8896, 36.5, 0.805],
                "d23": [7.25, 0.845, 3.45], "d32": [0.0313, 3.96, 0.130],
                "d33": [1.90, -0.080, 0.75]},
}
DATA_FILES = {
    "sub.json": SUBSYSTEM,
    "model.json": MODEL,
    "data.json": {"gain": 2, "K": [[1, 0], [0, 3]], "window": {"last": 0.5}},
    "metric.json": {"op": "max_abs", "column": "y", "description": "from metric.json"},
    "K.json": [[1, 0], [0, 3]],
}

LOGGED = {"t": "c", "y": "g.y", "v": "v.y"}  # the columns the metrics and figures cases read


def logged(**sections):
    """A diagram with the columns t, y (= 2 t) and v[0], v[1] (= [t, -t]) logged."""
    return diagram(CLOCK, {"name": "g", "type": "Gain", "params": {"gain": 2}},
                   {"name": "v", "type": "Gain", "params": {"gain": [[1], [-1]]}},
                   connections=[{"from": "c", "to": ["g", "v"]}], log=dict(LOGGED), **sections)


PANEL = {"series": [{"choice": "a", "x": "time", "y": "t"}]}

# (label, document, whether `flotilla check` can load it on its own)
VALID = [
    ("minimal diagram", {"blocks": []}, True),
    # Not loadable here: the plugin is the out-of-tree example's (examples/custom_block).
    ("a plugin's block type in a file that names plugins",
     {"plugins": ["libship_blocks.so"],
      "blocks": [{"name": "ship", "type": "NomotoShip", "params": {"K": 0.5, "T": 10}}],
      "variants": {"v": {"default": "a", "choices": {"a": {"blocks": [
          {"name": "other", "type": "NomotoShip", "params": {"K": 1, "T": 1}}]}}}}}, False),
    ("a clock", diagram(), True),
    ("expressions everywhere", {
        "$schema": "../schema/diagram.schema.json",
        "name": "expressions",
        "description": "expressions in parameters, block parameters and the solver",
        "comment": "a comment",
        "parameters": {"k": 2, "x0": [1.0, "=k/4"], "K": [[1, 0], [0, "=k"]], "T": 0.1,
                       "signs": "+-", "method": "rk4", "tf": "=10*T", "filter": True},
        "blocks": [
            {"name": "src", "type": "Constant", "params": {"value": "=x0"}},
            {"name": "mat", "type": "Gain", "params": {"gain": "=K"}},
            {"name": "diff", "type": "Sum", "params": {"signs": "=signs", "width": "=k"}},
            {"name": "hold", "type": "ZeroOrderHold",
             "params": {"sample_time": ["=T", "=T/2"], "width": 2}},
            {"name": "f", "type": "FirstOrderFilter",
             "params": {"time_constant": "=T", "width": 2, "start_at_input": "=filter"}},
            {"name": "pick", "type": "Selector", "params": {"indices": [1, "=k-2"], "width": 2}},
        ],
        "connections": [
            {"from": "src", "to": ["mat", "diff.u1"], "comment": "fan-out"},
            {"from": "mat.y", "to": "diff.u2"},
            {"from": "diff", "to": "hold"},
            {"from": "hold", "to": "f"},
            {"from": "f", "to": "pick"},
        ],
        "log": {"x": "src.y", "x1": "src.y[1]", "d": "diff.y[0:2]", "p": "pick"},
        "solver": {"method": "=method", "rk4_step": "=T/100", "t_final": "=tf",
                   "output_interval": "=T", "max_steps": "=1000*k", "comment": "rk4 cross-check"},
    }, True),
    ("subsystem instances", {
        "parameters": {"g": 3},
        "blocks": [
            {"name": "src", "type": "Sine", "params": {"amplitude": [1, 2], "frequency": "=g"}},
            {"name": "a", "subsystem": "sub.json", "params": {"g": "=2*g"},
             "description": "with the file's default variant"},
            {"name": "b", "subsystem": "sub.json", "params": {"g": 1, "offset": 5},
             "variants": {"sign": "negative"}},
        ],
        "connections": [{"from": "src", "to": ["a.u", "b"]}],
        "log": {"a": "a.y", "b": "b", "inner": "a/gain.y[1]", "port": "b/y.y[0:1]"},
        "variants": {"mode": {"description": "unused here", "default": "one",
                              "choices": {"one": {}, "two": {"description": "also empty"}}}},
    }, True),
    ("the subsystem file", SUBSYSTEM, False),
    ("metrics and figures", {
        **logged(
            metrics={
                "t_final": {"op": "final", "column": "t", "description": "the last time"},
                "y_max": {"op": "max", "column": "y"},
                "y_min_late": {"op": "min", "column": "y", "from": "=T", "to": 1},
                "v_max_abs": {"op": "max_abs", "column": ["v[0]", "v[1]"],
                              "description": "one value per column of the group"},
                "means": {"op": "mean", "columns": ["t", "y", ["v[0]", "v[1]"]],
                          "labels": ["t", "y", "v"]},
                "rms_last": {"op": "rms", "column": "y", "last": "=T"},
                "tv": {"op": "total_variation", "columns": [["v[0]", "v[1]"], "t"]},
                "error": {"op": "rms_error", "column": ["y", "t"]},
                "errors": {"op": "rms_error", "columns": [["y", "t"], ["v[0]", "t"]],
                           "labels": ["y", "v0"], "last": 0},
                "norm": {"op": "=norm_op", "columns": [["v[0]", "v[1]"]]},
            },
            figures={
                "gain": [
                    {"name": "fig-1_time", "title": "Signals", "size": [800, "=height"],
                     "layout": [2, 1], "description": "two panels",
                     "panels": [
                         {"title": "t and y", "xlabel": "t [s]", "ylabel": "=ylabel",
                          "xrange": [0, "=2*T"], "yrange": [-3, 3], "key": "left top",
                          "choice": "low",
                          "series": [{"x": "time", "y": "t"},
                                     {"x": "time", "y": "y", "choice": "high",
                                      "title": "y", "style": "dashed", "width": 2,
                                      "offset": "=T"}]},
                         {"aspect": "equal", "key": "off",
                          "series": [{"choice": "low", "x": "v[0]", "y": "v[1]",
                                      "style": "points"}]}]},
                ],
            }),
        "parameters": {"T": 0.5, "norm_op": "rms_norm", "ylabel": "y [1]", "height": 600},
        "variants": {"gain": {"default": "low", "choices": {"low": {}, "high": {}}}},
        "solver": {"t_final": 1, "output_interval": 0.25},
    }, True),
    ("$include and field access", {
        "parameters": {"data": {"$include": "data.json"}, "K": "=data.K",
                       "last": "=data.window.last"},
        "blocks": [
            {"name": "c", "type": "Clock"},
            {"name": "src", "type": "Constant", "params": {"value": [1, "=data.gain"]}},
            {"name": "g", "type": "Gain", "params": {"gain": {"$include": "K.json"}}},
            {"name": "h", "type": "Gain", "params": {"gain": "=K[1][1] * data.gain", "width": 2}},
        ],
        "connections": [{"from": "src", "to": "g"}, {"from": "g", "to": "h"}],
        "log": {"y": "h.y[0]", "t": "c"},
        "solver": {"t_final": "=data.gain"},
        "metrics": {"peak": {"$include": "metric.json"},
                    "late": {"op": "mean", "column": "t", "last": "=last"}},
    }, True),
    ("switching blocks: zero crossings, modes and a stop", diagram(
        CLOCK,
        {"name": "half", "type": "Constant", "params": {"value": 0.5}},
        {"name": "sw", "type": "Switch", "params": {"criteria": "u2 > threshold", "threshold": 0.5}},
        {"name": "nz", "type": "Switch", "params": {"criteria": "u2 ~= 0"}},
        {"name": "mp", "type": "MultiportSwitch", "params": {"inputs": 2}},
        {"name": "r", "type": "Relay", "params": {"on_switch_value": 1, "off_switch_value": -1,
                                                  "on_output_value": "=2", "off_output_value": 0}},
        {"name": "gt", "type": "RelationalOperator", "params": {"operator": ">="}},
        {"name": "not", "type": "LogicalOperator", "params": {"operator": "NOT"}},
        {"name": "or", "type": "LogicalOperator", "params": {"operator": "OR", "inputs": 2}},
        {"name": "hit", "type": "HitCrossing", "params": {"offset": 2, "direction": "rising"}},
        {"name": "stop", "type": "Stop"},
        {"name": "x", "type": "Integrator"},
        connections=[
            {"from": "c", "to": ["sw.u1", "sw.u2", "nz.u1", "nz.u2", "mp.control", "mp.u1",
                                 "r.u", "gt.u1", "hit.u", "x.u"]},
            {"from": "half", "to": ["sw.u3", "nz.u3", "mp.u2", "gt.u2"]},
            {"from": "gt", "to": ["not.u1", "or.u1"]},
            {"from": "not", "to": "or.u2"},
            {"from": "hit", "to": "stop"},
        ],
        log={"sw": "sw.y", "mp": "mp.y", "r": "r.y", "or": "or.y"},
        solver={"t_final": 3}), True),
    ("marine, control and neural blocks with a vessel model", {
        "parameters": {"model": {"$include": "model.json"}, "P2": [1, "=-1/2", 0],
                       "P": [[0, 0, 0], "=P2"]},
        "blocks": [
            {"name": "leader", "type": "LeaderTrajectory", "params": {"radius": 4, "rate": -0.1}},
            {"name": "zero", "type": "Constant", "params": {"value": [0, 0, 0]}},
            {"name": "disturbance", "type": "GaussMarkov",
             "params": {"time_constant": 10, "initial_condition": [0.1, 0, "=1/10"]}},
            {"name": "kinetics", "type": "Kinetics3Dof",
             "params": {"model": "=model", "initial_condition": 0}},
            {"name": "kinetics2", "type": "Kinetics3Dof",
             "params": {"model": {"M": "=model.M",
                                  "coriolis": {"m11": "=model.coriolis.m11", "m22": 33.8,
                                               "m23": "=model.M[1][2]"},
                                  "damping": "=model.damping"}}},
            {"name": "kinetics3", "type": "Kinetics3Dof",
             "params": {"model": {"$include": "model.json"}, "initial_condition": [0.1, 0, 0]}},
            {"name": "kinematics", "type": "Kinematics3Dof",
             "params": {"initial_condition": [1, "=-1/2", 0]}},
            {"name": "pair", "type": "Mux", "params": {"widths": [3, 3]}},
            {"name": "metrics", "type": "FormationMetrics", "params": {"offsets": "=P"}},
            {"name": "f_norm", "type": "Norm", "params": {"width": 3}},
            {"name": "surface", "type": "SurfaceError",
             "params": {"a": [], "a0": 1, "offset": "=P2"}},
            {"name": "surface2", "type": "SurfaceError",
             "params": {"a": [1], "a0": 0, "offset": [0, 0, 0], "neighbor_offsets": ["=P2"]}},
            {"name": "feedforward", "type": "NeighborFeedforward", "params": {"a": [], "a0": 1}},
            {"name": "virtual", "type": "VirtualLaw", "params": {"k1": 2, "a_d": 1}},
            {"name": "filter", "type": "DscFilter", "params": {"gamma": 0.02}},
            {"name": "basis", "type": "RadialBasis",
             "params": {"dimension": 3, "grid": [-1, 0, 1], "width": 1, "bias": True}},
            {"name": "weights", "type": "AdaptiveWeights",
             "params": {"gamma": 1e4, "leakage": 0.001, "basis_size": "=1 + 3^3", "width": 3}},
            {"name": "law", "type": "KineticLaw",
             "params": {"k2": [119, 169, 13.8], "M": "=model.M"}},
            {"name": "predictor", "type": "StatePredictor",
             "params": {"M": "=model.M", "h": [516, 676, 55.2], "k2": [119, 169, 13.8]}},
        ],
        "connections": [
            {"from": "zero", "to": ["disturbance.w", "kinetics2.tau", "kinetics2.tau_w",
                                    "kinetics3.tau", "kinetics3.tau_w"]},
            {"from": "disturbance.b", "to": "kinetics.tau_w"},
            {"from": "law.tau", "to": ["kinetics.tau", "predictor.tau"]},
            {"from": "kinetics.nu", "to": ["kinematics.nu", "basis.x", "law.nu", "predictor.nu"]},
            {"from": "kinematics.eta", "to": ["kinetics.eta", "kinetics2.eta", "kinetics3.eta",
                                              "pair.u1", "surface.eta", "surface2.eta",
                                              "feedforward.eta"]},
            {"from": "leader.eta0", "to": ["pair.u2", "metrics.eta0", "surface.eta0",
                                           "surface2.eta0", "surface2.neighbors"]},
            {"from": "pair.y", "to": "metrics.eta"},
            {"from": "kinetics.f", "to": "f_norm.u"},
            {"from": "leader.eta0_dot", "to": "feedforward.eta0_dot"},
            {"from": "surface.z1", "to": "virtual.z1"},
            {"from": "feedforward.v", "to": "virtual.feedforward"},
            {"from": "virtual.alpha", "to": "filter.alpha"},
            {"from": "filter.nu_r", "to": "law.nu_r"},
            {"from": "filter.nu_r_dot", "to": "law.nu_r_dot"},
            {"from": "basis.phi", "to": "weights.phi"},
            {"from": "weights.estimate", "to": ["law.estimate", "predictor.estimate"]},
            {"from": "predictor.nu_tilde", "to": "weights.e"},
        ],
        "log": {"eF": "metrics.formation_error", "f": "f_norm"},
        "metrics": {"eF_final": {"op": "final", "column": "eF"}},
    }, True),
    ("hybrid blocks: a bouncing ball of two integrators, a backlash, a rate limiter", {
        "blocks": [
            {"name": "g", "type": "Constant", "params": {"value": -9.81}},
            {"name": "v", "type": "Integrator", "params": {"reset": "falling"}},
            {"name": "h", "type": "Integrator",
             "params": {"initial_condition": 10, "lower_limit": -1, "upper_limit": [20]}},
            {"name": "bounce", "type": "Gain", "params": {"gain": -0.8}},
            {"name": "play", "type": "Backlash", "params": {"deadband_width": 0.5, "initial_output": 0}},
            {"name": "slew", "type": "RateLimiter",
             "params": {"rising_slew_rate": 2, "falling_slew_rate": -1}},
        ],
        "connections": [
            {"from": "g.y", "to": "v.u"},
            {"from": "v.y", "to": ["h.u", "bounce.u", "play.u"]},
            {"from": "h.y", "to": "v.reset"},
            {"from": "bounce.y", "to": "v.value"},
            {"from": "play.y", "to": "slew.u"},
        ],
    }, True),
    ("math and lookup blocks: functions, a matrix product, tables, a terminator", {
        "blocks": [
            {"name": "t", "type": "Clock"},
            {"name": "ratio", "type": "Product", "params": {"ops": "*/"}},
            {"name": "e", "type": "MathFunction", "params": {"function": "exp"}},
            {"name": "m", "type": "MathFunction", "params": {"function": "mod", "width": 1}},
            {"name": "a", "type": "Trigonometry", "params": {"function": "atan2"}},
            {"name": "c2", "type": "Constant", "params": {"value": [0.5, 0.5]}},
            {"name": "b", "type": "Bias", "params": {"bias": [1, 2]}},
            {"name": "d", "type": "DotProduct", "params": {"width": 2}},
            {"name": "mm", "type": "MatrixMultiply", "params": {"rows": 1, "inner": 2}},
            {"name": "f", "type": "LookupTable1D",
             "params": {"breakpoints": [0, 1, 2], "table": [0, 1, "=2*2"],
                        "interpolation": "cubic_spline", "extrapolation": "clip"}},
            {"name": "g", "type": "LookupTable2D",
             "params": {"breakpoints_1": [0, 1], "breakpoints_2": [0, 1], "table": [[0, 1], [1, 2]],
                        "interpolation": "nearest"}},
            {"name": "end", "type": "Terminator", "params": {"width": 1}},
        ],
        "connections": [
            {"from": "t.y", "to": ["ratio.u1", "e.u", "m.u1", "a.u1", "f.u", "g.u1"]},
            {"from": "e.y", "to": ["ratio.u2", "m.u2", "a.u2", "g.u2"]},
            {"from": "ratio.y", "to": "end.u"},
            {"from": "b.y", "to": ["d.u1", "d.u2", "mm.u1", "mm.u2"]},
            {"from": "c2.y", "to": "b.u"},
        ],
        "log": {"m": "m.y", "a": "a.y", "d": "d.y", "mm": "mm.y", "f": "f.y", "g": "g.y"},
    }, True),
    ("discrete linear blocks: a PID loop through a transfer function, a filter, an integrator, a delay", {
        "blocks": [
            {"name": "r", "type": "Constant", "params": {"value": 1}},
            {"name": "e", "type": "Sum", "params": {"signs": "+-"}},
            {"name": "pid", "type": "DiscretePID",
             "params": {"sample_time": 0.1, "form": "ideal", "P": 2, "I": 1, "D": 0.1, "N": 10,
                        "integrator_method": "trapezoidal", "filter_method": "backward_euler",
                        "upper_saturation_limit": 3, "lower_saturation_limit": -3,
                        "anti_windup_method": "back_calculation", "Kb": 1}},
            {"name": "plant", "type": "DiscreteTransferFunction",
             "params": {"numerator": [0.5], "denominator": [1, -0.5], "sample_time": 0.1}},
            {"name": "fir", "type": "DiscreteFilter",
             "params": {"numerator": [0.5, 0.5], "sample_time": [0.1, 0.05]}},
            {"name": "sum", "type": "DiscreteIntegrator",
             "params": {"sample_time": 0.1, "integrator_method": "backward_euler", "gain_value": 2,
                        "upper_saturation_limit": 10}},
            {"name": "late", "type": "Delay", "params": {"sample_time": 0.1, "delay_length": 3}},
        ],
        "connections": [
            {"from": "r.y", "to": "e.u1"},
            {"from": "plant.y", "to": ["e.u2", "fir.u", "late.u"]},
            {"from": "e.y", "to": "pid.u"},
            {"from": "pid.y", "to": "plant.u"},
            {"from": "fir.y", "to": "sum.u"},
        ],
    }, True),
]

WRONG = [
    ("unknown top-level key", diagram(solvr={"t_final": 1})),
    ("no blocks", {"name": "nothing"}),
    ("blocks not an array", {"blocks": {"c": CLOCK}}),
    ("parameters not an object", diagram(parameters=[1, 2])),
    ("block without type or subsystem", diagram({"name": "c"})),
    ("block with type and subsystem", diagram({"name": "c", "type": "Clock", "subsystem": "sub.json"})),
    ("unknown block type", diagram({"name": "c", "type": "Clok"})),
    ("unknown block type in a variant's choice, without plugins",
     {"blocks": [], "variants": {"v": {"default": "a", "choices": {"a": {"blocks": [
         {"name": "c", "type": "Clok"}]}}}}}),
    ("plugins not an array", {"plugins": "libx.so", "blocks": []}),
    ("an empty plugin name", {"plugins": [""], "blocks": []}),
    ("a plugin name not a string", {"plugins": [3], "blocks": []}),
    ("block name starting with a digit", diagram({"name": "1c", "type": "Clock"})),
    ("block name with a dot", diagram({"name": "c.d", "type": "Clock"})),
    ("unknown key in a block", diagram({"name": "c", "type": "Clock", "parameters": {}})),
    ("params not an object", diagram({"name": "c", "type": "Constant", "params": [1]})),
    ("unknown parameter of a type", diagram({"name": "c", "type": "Clock", "params": {"rate": 1}})),
    ("missing required parameter", diagram({"name": "s", "type": "Step", "params": {"final": 2}})),
    ("number as a plain string", diagram({"name": "s", "type": "Step", "params": {"step_time": "1"}})),
    ("unknown Inport parameter", diagram({"name": "p", "type": "Inport", "params": {"size": 2}})),
    ("Outport width 0", diagram({"name": "p", "type": "Outport", "params": {"width": 0}})),
    ("negative sample time", diagram({"name": "z", "type": "ZeroOrderHold", "params": {"sample_time": -0.1}})),
    ("sample time of three numbers",
     diagram({"name": "z", "type": "UnitDelay", "params": {"sample_time": [0.1, 0, 1]}})),
    ("Switch criteria not Simulink's", diagram({"name": "s", "type": "Switch", "params": {"criteria": "u2 < 0"}})),
    ("RelationalOperator operator unknown",
     diagram({"name": "r", "type": "RelationalOperator", "params": {"operator": "<>"}})),
    ("LogicalOperator operator in lower case",
     diagram({"name": "l", "type": "LogicalOperator", "params": {"operator": "and"}})),
    ("HitCrossing direction unknown",
     diagram({"name": "h", "type": "HitCrossing", "params": {"direction": "up"}})),
    ("MultiportSwitch with one data input",
     diagram({"name": "m", "type": "MultiportSwitch", "params": {"inputs": 1}})),
    ("Relay with a parameter of another block", diagram({"name": "r", "type": "Relay", "params": {"threshold": 1}})),
    ("bad Sum signs", diagram({"name": "s", "type": "Sum", "params": {"signs": "+*"}})),
    ("bad Product ops", diagram({"name": "p", "type": "Product", "params": {"ops": "*+"}})),
    ("unknown MathFunction function", diagram({"name": "m", "type": "MathFunction", "params": {"function": "sin"}})),
    ("unknown Trigonometry function", diagram({"name": "t", "type": "Trigonometry", "params": {"function": "sec"}})),
    ("MatrixMultiply without inner", diagram({"name": "m", "type": "MatrixMultiply", "params": {"rows": 2}})),
    ("LookupTable1D without a table", diagram({"name": "f", "type": "LookupTable1D", "params": {"breakpoints": [0, 1]}})),
    ("LookupTable1D interpolation not a choice",
     diagram({"name": "f", "type": "LookupTable1D",
              "params": {"breakpoints": [0, 1], "table": [0, 1], "interpolation": "cubic"}})),
    ("LookupTable2D with a spline",
     diagram({"name": "g", "type": "LookupTable2D",
              "params": {"breakpoints_1": [0, 1], "breakpoints_2": [0, 1], "table": [[0, 1], [1, 2]],
                         "interpolation": "cubic_spline"}})),
    ("Terminator with an output width", diagram({"name": "e", "type": "Terminator", "params": {"widths": [1]}})),
    ("Gain matrix with a width", diagram({"name": "g", "type": "Gain", "params": {"gain": [[1]], "width": 1}})),
    ("filter starting at its input with an initial condition",
     diagram({"name": "f", "type": "FirstOrderFilter",
              "params": {"time_constant": 1, "start_at_input": True, "initial_condition": 0}})),
    ("variants on a leaf block", diagram({"name": "c", "type": "Clock", "variants": {"v": "a"}})),
    ("non-string variant binding",
     diagram({"name": "s", "subsystem": "sub.json", "params": {"g": 1}, "variants": {"sign": 1}})),
    ("connection to an empty array",
     diagram(CLOCK, {"name": "g", "type": "Gain", "params": {"gain": 2}}, connections=[{"from": "c", "to": []}])),
    ("connection without to", diagram(connections=[{"from": "c.y"}])),
    ("unknown key in a connection",
     diagram(CLOCK, {"name": "g", "type": "Gain", "params": {"gain": 2}},
             connections=[{"from": "c.y", "to": "g.u", "via": "bus"}])),
    ("slice in a connection",
     diagram(CLOCK, {"name": "g", "type": "Gain", "params": {"gain": 2}},
             connections=[{"from": "c.y[0]", "to": "g.u"}])),
    ("variant without choices", diagram(variants={"v": {"default": "a"}})),
    ("variant with no choice", diagram(variants={"v": {"default": "a", "choices": {}}})),
    ("unknown key in a variant", diagram(variants={"v": {"default": "a", "choices": {"a": {}}, "doc": ""}})),
    ("unknown key in a choice",
     diagram(variants={"v": {"default": "a", "choices": {"a": {"blocks": [], "links": []}}}})),
    ("log reference not a string", diagram(log={"t": 1})),
    ("log not an object", diagram(log=["c.y"])),
    ("unknown solver key", diagram(solver={"tfinal": 1})),
    ("unknown solver method", diagram(solver={"method": "euler"})),
    ("unknown linear solver", diagram(solver={"linear_solver": "lu"})),
    ("rk4 with a Krylov linear solver", diagram(solver={"method": "rk4", "linear_solver": "krylov"})),
    ("tolerance as a plain string", diagram(solver={"rtol": "1e-6"})),
    ("zero tolerance", diagram(solver={"atol": 0})),
    ("negative output interval", diagram(solver={"output_interval": -0.1})),
    ("non-integer max_steps", diagram(solver={"max_steps": 1.5})),
    ("$include with another key", diagram(parameters={"d": {"$include": "data.json", "x": 1}})),
    ("$include of a number", diagram(parameters={"d": {"$include": 3}})),
    ("$include in a block parameter with another key",
     diagram({"name": "k", "type": "Constant", "params": {"value": {"$include": "K.json", "a": 1}}})),
    # New block types.
    ("Kinetics3Dof without a model", diagram({"name": "k", "type": "Kinetics3Dof"})),
    ("vessel model without damping",
     diagram({"name": "k", "type": "Kinetics3Dof",
              "params": {"model": {"M": MODEL["M"], "coriolis": MODEL["coriolis"]}}})),
    ("vessel model with an unknown key",
     diagram({"name": "k", "type": "Kinetics3Dof", "params": {"model": {**MODEL, "mass": 23.8}}})),
    ("Kinematics3Dof initial condition of two numbers",
     diagram({"name": "k", "type": "Kinematics3Dof", "params": {"initial_condition": [1, 2]}})),
    ("KineticLaw with a 2x2 inertia matrix",
     diagram({"name": "k", "type": "KineticLaw", "params": {"k2": 1, "M": [[1, 0], [0, 1]]}})),
    ("VirtualLaw with a zero gain",
     diagram({"name": "v", "type": "VirtualLaw", "params": {"k1": [2, 0, 2], "a_d": 1}})),
    ("SurfaceError with a neighbour but no neighbor_offsets",
     diagram({"name": "s", "type": "SurfaceError", "params": {"a": [1], "a0": 0, "offset": 0}})),
    ("SurfaceError without neighbours but with neighbor_offsets",
     diagram({"name": "s", "type": "SurfaceError",
              "params": {"a": [], "a0": 1, "offset": 0, "neighbor_offsets": [[0, 0, 0]]}})),
    ("FormationMetrics offsets of two columns",
     diagram({"name": "f", "type": "FormationMetrics", "params": {"offsets": [[0, 0], [1, 0]]}})),
    ("LeaderTrajectory with a negative radius",
     diagram({"name": "l", "type": "LeaderTrajectory", "params": {"radius": -1}})),
    ("RadialBasis of width 0", diagram({"name": "r", "type": "RadialBasis", "params": {"width": 0}})),
    ("Integrator reset of an unknown direction",
     diagram({"name": "x", "type": "Integrator", "params": {"reset": "sideways"}})),
    ("Backlash with a negative dead band",
     diagram({"name": "b", "type": "Backlash", "params": {"deadband_width": -1}})),
    ("RateLimiter with a negative rising slew rate",
     diagram({"name": "r", "type": "RateLimiter", "params": {"rising_slew_rate": [1, -1]}})),
    ("DiscretePID with an unknown integrator method",
     diagram({"name": "p", "type": "DiscretePID", "params": {"sample_time": 0.1, "integrator_method": "euler"}})),
    ("DiscretePID with N = 0",
     diagram({"name": "p", "type": "DiscretePID", "params": {"sample_time": 0.1, "N": 0}})),
    ("DiscreteTransferFunction without a denominator",
     diagram({"name": "h", "type": "DiscreteTransferFunction", "params": {"numerator": [1], "sample_time": 0.1}})),
    ("DiscreteFilter with an empty numerator",
     diagram({"name": "f", "type": "DiscreteFilter", "params": {"numerator": [], "sample_time": 0.1}})),
    ("Delay of a negative length",
     diagram({"name": "d", "type": "Delay", "params": {"sample_time": 0.1, "delay_length": -1}})),
    ("DiscreteIntegrator without a sample time",
     diagram({"name": "i", "type": "DiscreteIntegrator", "params": {"gain_value": 1}})),
    ("AdaptiveWeights without basis_size",
     diagram({"name": "w", "type": "AdaptiveWeights", "params": {"gamma": 1, "leakage": 0}})),
    # metrics
    ("metrics not an object", logged(metrics=[{"op": "max", "column": "t"}])),
    ("unknown metric operation", logged(metrics={"m": {"op": "median", "column": "t"}})),
    ("metric without op", logged(metrics={"m": {"column": "t"}})),
    ("metric with column and columns", logged(metrics={"m": {"op": "max", "column": "t", "columns": ["t"]}})),
    ("metric without column or columns", logged(metrics={"m": {"op": "max"}})),
    ("unknown key in a metric", logged(metrics={"m": {"op": "max", "column": "t", "window": 1}})),
    ("empty column name", logged(metrics={"m": {"op": "max", "column": ""}})),
    ("empty columns", logged(metrics={"m": {"op": "max", "columns": []}})),
    ("empty group of columns", logged(metrics={"m": {"op": "max", "column": []}})),
    ("rms_error of one column", logged(metrics={"m": {"op": "rms_error", "column": "t"}})),
    ("rms_error of three columns", logged(metrics={"m": {"op": "rms_error", "columns": [["t", "y", "t"]]}})),
    ("rms_norm of single columns", logged(metrics={"m": {"op": "rms_norm", "columns": ["t", "y"]}})),
    ("last with from", logged(metrics={"m": {"op": "max", "column": "t", "last": 1, "from": 0}})),
    ("negative last", logged(metrics={"m": {"op": "max", "column": "t", "last": -1}})),
    ("window time as a plain string", logged(metrics={"m": {"op": "max", "column": "t", "to": "1"}})),
    ("labels without columns", logged(metrics={"m": {"op": "max", "column": "t", "labels": ["t"]}})),
    ("labels not strings", logged(metrics={"m": {"op": "max", "columns": ["t"], "labels": [1]}})),
    ("metric description not a string",
     logged(metrics={"m": {"op": "max", "column": "t", "description": 1}})),
    # figures
    ("figures not an object", logged(figures=[{"name": "f", "panels": [PANEL]}])),
    ("figure list not an array", logged(figures={"v": {"name": "f", "panels": [PANEL]}})),
    ("figure without name", logged(figures={"v": [{"panels": [PANEL]}]})),
    ("figure name with a space", logged(figures={"v": [{"name": "my figure", "panels": [PANEL]}]})),
    ("figure without panels", logged(figures={"v": [{"name": "f"}]})),
    ("figure with no panel", logged(figures={"v": [{"name": "f", "panels": []}]})),
    ("unknown key in a figure", logged(figures={"v": [{"name": "f", "panels": [PANEL], "dpi": 96}]})),
    ("figure size with a zero", logged(figures={"v": [{"name": "f", "size": [0, 700], "panels": [PANEL]}]})),
    ("figure layout of three numbers",
     logged(figures={"v": [{"name": "f", "layout": [1, 2, 3], "panels": [PANEL]}]})),
    ("panel without series", logged(figures={"v": [{"name": "f", "panels": [{"title": "t"}]}]})),
    ("panel with no series", logged(figures={"v": [{"name": "f", "panels": [{"series": []}]}]})),
    ("unknown key in a panel",
     logged(figures={"v": [{"name": "f", "panels": [{**PANEL, "grid": True}]}]})),
    ("range of one number", logged(figures={"v": [{"name": "f", "panels": [{**PANEL, "xrange": [0]}]}]})),
    ("range as a plain string", logged(figures={"v": [{"name": "f", "panels": [{**PANEL, "yrange": "0:1"}]}]})),
    ("series without y",
     logged(figures={"v": [{"name": "f", "panels": [{"series": [{"choice": "a", "x": "time"}]}]}]})),
    ("series without a choice",
     logged(figures={"v": [{"name": "f", "panels": [{"series": [{"x": "time", "y": "t"}]}]}]})),
    ("unknown series style",
     logged(figures={"v": [{"name": "f", "panels": [
         {"choice": "a", "series": [{"x": "time", "y": "t", "style": "dashdot"}]}]}]})),
    ("series offset as a plain string",
     logged(figures={"v": [{"name": "f", "panels": [
         {"choice": "a", "series": [{"x": "time", "y": "t", "offset": "1"}]}]}]})),
    ("unknown key in a series",
     logged(figures={"v": [{"name": "f", "panels": [
         {"choice": "a", "series": [{"x": "time", "y": "t", "color": "red"}]}]}]})),
]


def check_documents(validator):
    for label, doc, _ in VALID:
        error = first_error(validator, doc)
        report(f"valid document: {label}", error is None,
               "" if error is None else f"rejected at {where(error)}: {error.message}")
    for label, doc in WRONG:
        error = first_error(validator, doc)
        report(f"wrong document: {label}", error is not None,
               "accepted" if error is None else f"rejected at {where(error)}: {error.message[:160]}")


# ---------------------------------------------------------------------------------------
# Agreement with the binary.

def parse_block_listing(text):
    """{type: {param: required}} from `flotilla blocks`."""
    types = {}
    current = None
    for line in text.splitlines():
        m = re.match(r"^(\S+)  \[", line)
        if m:
            current = types.setdefault(m.group(1), {})
            continue
        m = re.match(r"^    param (\S+) : (.*)$", line)
        if m and current is not None:
            head = m.group(2).split("  ")[0]
            current[m.group(1)] = head.endswith("(required)")
    return types


def check_block_types(schema, binary):
    run = subprocess.run([binary, "blocks"], capture_output=True, text=True)
    if run.returncode != 0:
        report("flotilla blocks", False, f"exit status {run.returncode}: {run.stderr.strip()}")
        return
    listed = parse_block_listing(run.stdout)
    if not listed:
        report("flotilla blocks", False, "no block types found in its output")
        return
    definitions = schema.get("definitions", {})
    block = definitions.get("block", {})
    enum = definitions.get("builtinBlockType", {}).get("enum")
    if not isinstance(enum, list):
        report("schema block types = `flotilla blocks` types", False,
               "the schema has no definitions/builtinBlockType/enum")
        return
    missing = sorted(set(listed) - set(enum))
    extra = sorted(set(enum) - set(listed))
    report("schema block types = `flotilla blocks` types", not missing and not extra,
           "; ".join(filter(None, [
               missing and "not in the schema: " + ", ".join(missing),
               extra and "not a block type: " + ", ".join(extra)])))
    params = definitions.get("blockParams", {})
    conditional = {c["if"]["properties"]["type"].get("const")
                   for c in block.get("allOf", [])
                   if "type" in c.get("if", {}).get("properties", {})}
    for name in sorted(listed):
        entry = params.get(name)
        if entry is None or name not in conditional:
            report(f"schema parameters of {name}", False,
                   "no definitions/blockParams entry" if entry is None else "no if/then on its type")
            continue
        got = set(entry.get("properties", {}))
        want = set(listed[name])
        got_required = set(entry.get("required", []))
        want_required = {p for p, required in listed[name].items() if required}
        problems = []
        if got != want:
            problems.append(f"names {sorted(got)} but flotilla has {sorted(want)}")
        if got_required != want_required:
            problems.append(f"required {sorted(got_required)} but flotilla requires {sorted(want_required)}")
        if entry.get("additionalProperties") is not False:
            problems.append("unknown parameters are not rejected")
        report(f"schema parameters of {name}", not problems, "; ".join(problems))


def check_loader_agrees(binary):
    with tempfile.TemporaryDirectory(prefix="flotilla-schema-") as tmp:
        for name, content in DATA_FILES.items():
            with open(os.path.join(tmp, name), "w") as f:
                json.dump(content, f)
        cases = [(label, doc, True) for label, doc, loadable in VALID if loadable]
        cases += [(label, doc, False) for label, doc in WRONG]
        for i, (label, doc, should_load) in enumerate(cases):
            path = os.path.join(tmp, f"case{i}.json")
            with open(path, "w") as f:
                json.dump(doc, f)
            run = subprocess.run([binary, "check", path], capture_output=True, text=True)
            loaded = run.returncode == 0
            message = (run.stderr.strip().splitlines() or [""])[-1]
            if should_load:
                report(f"flotilla check loads: {label}", loaded, "" if loaded else message)
            else:
                report(f"flotilla check rejects: {label}", not loaded,
                       "it loaded the file" if loaded else message.replace(tmp + os.sep, ""))


# ---------------------------------------------------------------------------------------

def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__)
        return 2
    root = os.path.abspath(argv[1])
    binary = argv[2] if len(argv) == 3 else None
    schema_path = os.path.join(root, "schema", "diagram.schema.json")
    with open(schema_path) as f:
        schema = json.load(f)
    try:
        jsonschema.Draft7Validator.check_schema(schema)
        report("schema/diagram.schema.json is a valid draft-07 schema", True)
    except jsonschema.exceptions.SchemaError as e:
        report("schema/diagram.schema.json is a valid draft-07 schema", False, e.message)
        return 1
    validator = jsonschema.Draft7Validator(schema)

    # Sweep files (in a "studies" folder) follow schema/sweep.schema.json, diagrams the other.
    with open(os.path.join(root, "schema", "sweep.schema.json")) as f:
        sweep_schema = json.load(f)
    jsonschema.Draft7Validator.check_schema(sweep_schema)
    sweep_validator = jsonschema.Draft7Validator(sweep_schema)
    files = []
    # The diagrams, and those of the out-of-tree example (examples/*/diagrams).
    for top in ["diagrams"] + [os.path.join("examples", e, "diagrams")
                               for e in sorted(os.listdir(os.path.join(root, "examples")))]:
        for directory, _, names in os.walk(os.path.join(root, top)):
            files += [os.path.join(directory, n) for n in names if n.endswith(".json")]
    report("diagram files found under diagrams/", bool(files), f"{len(files)} files")
    for path in sorted(files):
        label = os.path.relpath(path, root)
        try:
            with open(path) as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            report(label, False, f"not readable JSON: {e}")
            continue
        is_sweep = f"{os.sep}studies{os.sep}" in path
        error = first_error(sweep_validator if is_sweep else validator, doc)
        report(label + (" (sweep)" if is_sweep else ""), error is None,
               "" if error is None else f"at {where(error)}: {error.message}")
    for label, doc in [("a sweep without a diagram", {"variants": {"a": ["x"]}}),
                       ("a sweep range with count and step", {"diagram": "d.json", "parameters": {"k": {"from": 0, "to": 1, "count": 2, "step": 0.5}}}),
                       ("a sweep with seeds.count 0", {"diagram": "d.json", "seeds": {"count": 0}})]:
        report(f"rejects {label}", first_error(sweep_validator, doc) is not None)

    check_documents(validator)
    if binary is not None and not os.access(binary, os.X_OK):
        report(f"flotilla binary {binary}", False, "not an executable file")
    elif binary is not None:
        check_block_types(schema, binary)
        check_loader_agrees(binary)
    else:
        print("note: no flotilla binary given; block types and the loader are not compared")

    print(f"\n{len(failures)} failure(s)" if failures else "\nall checks passed")
    for label in failures:
        print(f"  FAILED: {label}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

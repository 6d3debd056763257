#!/usr/bin/python3
"""Validates the diagram files against schema/diagram.schema.json.

Usage: validate_diagrams.py REPO_ROOT [FLOTILLA_BINARY]

1. The schema is a valid draft-07 schema.
2. Every *.json under REPO_ROOT/diagrams (recursively) validates against it.
3. Documents written here are judged as expected: a few valid ones are accepted and
   deliberately wrong ones are rejected (so that a schema that accepts anything fails).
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

# (label, document, whether `flotilla check` can load it on its own)
VALID = [
    ("minimal diagram", {"blocks": []}, True),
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
]

WRONG = [
    ("unknown top-level key", diagram(solvr={"t_final": 1})),
    ("no blocks", {"name": "nothing"}),
    ("blocks not an array", {"blocks": {"c": CLOCK}}),
    ("parameters not an object", diagram(parameters=[1, 2])),
    ("block without type or subsystem", diagram({"name": "c"})),
    ("block with type and subsystem", diagram({"name": "c", "type": "Clock", "subsystem": "sub.json"})),
    ("unknown block type", diagram({"name": "c", "type": "Clok"})),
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
    ("bad Sum signs", diagram({"name": "s", "type": "Sum", "params": {"signs": "+*"}})),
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
    enum = block.get("properties", {}).get("type", {}).get("enum")
    if not isinstance(enum, list):
        report("schema block types = `flotilla blocks` types", False,
               "the schema has no definitions/block/properties/type/enum")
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
        with open(os.path.join(tmp, "sub.json"), "w") as f:
            json.dump(SUBSYSTEM, f)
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

    files = []
    for directory, _, names in os.walk(os.path.join(root, "diagrams")):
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
        error = first_error(validator, doc)
        report(label, error is None, "" if error is None else f"at {where(error)}: {error.message}")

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

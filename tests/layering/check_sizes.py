#!/usr/bin/env python3
"""Checks that the engine's sources stay small: no file over MAX_FILE_LINES lines and no
function over MAX_FUNCTION_LINES lines (from its signature to its closing brace; lambdas
and local classes count as part of the function they are written in).

    python3 tests/layering/check_sizes.py REPO_DIR [FOLDER ...]

FOLDER defaults to framework and generators. Exits 1 naming every file and function over
a limit. The parser reads clang-formatted C++ (the repository's .clang-format): it tracks
braces outside comments, strings and character literals, and takes a brace opened at
namespace or class scope after a parameter list for a function body.
"""
import pathlib
import re
import sys

MAX_FILE_LINES = 450
MAX_FUNCTION_LINES = 80

SIGNATURE_END = re.compile(
    r"\)\s*(const\s*)?(&&?\s*)?(noexcept\s*)?(override\s*|final\s*)*(->\s*[\w:<>,\s\*&]+)?$")


def code_only(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            open_paren = text.find("(", i)
            delimiter = text[i + 2:open_paren]
            j = text.find(")" + delimiter + '"', open_paren)
            j = n if j < 0 else j + len(delimiter) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """Yields (name, first line, last line) of every function defined at namespace or
    class scope."""
    lines = code_only(path.read_text()).split("\n")
    lines = ["" if line.lstrip().startswith("#") else line for line in lines]
    scopes = []  # "scope" (namespace, class, enum, initialiser) or ("function", name, line)
    header, header_line = "", None
    for number, line in enumerate(lines, start=1):
        for c in line:
            in_function = any(isinstance(s, tuple) for s in scopes)
            if c == "{":
                if in_function:
                    scopes.append("block")
                    continue
                h = " ".join(header.split())
                if re.search(r"\b(namespace|class|struct|union|enum)\b", h) and "(" not in h:
                    scopes.append("scope")
                elif SIGNATURE_END.search(h):
                    name = re.findall(r"([\w:~<>]+)\s*\(", h)
                    scopes.append(("function", name[0] if name else h[:40], header_line))
                else:
                    scopes.append("initialiser")
                    continue  # a braced initialiser: the header goes on
                header, header_line = "", None
            elif c == "}":
                scope = scopes.pop() if scopes else "scope"
                if isinstance(scope, tuple):
                    yield scope[1], scope[2], number
                if scope != "initialiser" and not in_function or isinstance(scope, tuple):
                    header, header_line = "", None
            elif c == ";" and not in_function:
                header, header_line = "", None
            elif not in_function:
                if header_line is None and not c.isspace():
                    header_line = number
                header += c
        if not any(isinstance(s, tuple) for s in scopes):
            header += " "


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    root = pathlib.Path(sys.argv[1])
    folders = sys.argv[2:] or ["framework", "generators"]
    problems, files, count, longest = [], 0, 0, (0, "")
    for folder in folders:
        sources = sorted(p for p in (root / folder).rglob("*") if p.suffix in (".cpp", ".hpp"))
        if not sources:
            problems.append(f"{folder}: no C++ sources (is {root} the repository?)")
        for path in sources:
            files += 1
            relative = path.relative_to(root)
            n = path.read_text().count("\n")
            if n > MAX_FILE_LINES:
                problems.append(f"{relative}: {n} lines (at most {MAX_FILE_LINES})")
            for name, first, last in functions(path):
                count += 1
                length = last - first + 1
                longest = max(longest, (length, f"{relative}:{first} {name}"))
                if length > MAX_FUNCTION_LINES:
                    problems.append(f"{relative}:{first}: function {name} is {length} lines "
                                    f"(at most {MAX_FUNCTION_LINES})")
    for p in problems:
        print(p)
    print(f"check_sizes: {files} files, {count} functions; longest {longest[0]} lines "
          f"({longest[1]}); {len(problems)} over the limits")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

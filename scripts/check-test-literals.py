#!/usr/bin/env python3
"""Lists the untraced many-digit literals of the unit tests (tests/**/*.cc)
and fails when there is one; the convention it checks is written in
docs/conventions.md ("Where an expected value comes from"). e2e.test_literals
runs it on the whole tree.

  check-test-literals.py [--assertions] [--list] [FILE...]

A literal is "many-digit" when it is a floating-point number with 7 or more
significant digits (0.15295618930797455, 2.02787993e7; not 0.333333, 1e-12,
1000000.0, nor an integer). Checked are the literals of the whole code of
the test files (assertions, inputs, tables, constants: an expected value
moved out of its assertion is still checked); --assertions checks only those
of the EXPECT_* and ASSERT_* macros (the whole call over as many lines as it
takes). --list lists the traced ones too. Comments and strings are not code.

A literal is traced when the statement it is in (or the comment lines just
above it) carries one of
  // source: scripts/NAME.py:LINE KEY  a worksheet: the script is run, and it
                                       must print `KEY VALUE` with VALUE equal
                                       to the literal to the digits written;
                                       line LINE of the script names KEY;
  // source: TEXT                      a published source (the ORC text and
                                       its table or equation, a standard, a
                                       CSV of ../shared/data), named in TEXT;
  // regression: TEXT                  a value pinned from a previous run of
                                       our own code: TEXT says why the
                                       tolerance is what it is and how the
                                       value is regenerated.
The expected value that is computed in the test from the equation has no
many-digit literal to trace.

Exit 0 when every checked literal is traced, 1 when one is not (each listed
as FILE:LINE: LITERAL), 2 on bad usage.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
MIN_DIGITS = 7
ASSERTION = re.compile(r"\b(EXPECT|ASSERT)_[A-Z_]+\s*\(")
NUMBER = re.compile(r"(?<![\w.])((?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?)[fFlL]?(?![\w.])")
TAG = re.compile(r"//\s*(source|regression):\s*(.*)")
WORKSHEET = re.compile(r"(scripts/[\w./-]+\.py):(\d+)\s+([\w.-]+)")


def significant_digits(text):
    """Digits of the mantissa from the first non-zero to the last non-zero."""
    if not re.search(r"[.eE]", text):
        return 0  # an integer: a count or a size, not a measured value
    mantissa = re.split(r"[eE]", text)[0].replace(".", "")
    return len(mantissa.strip("0"))


def blank_comments_and_strings(source):
    """The source with comments, strings and characters replaced by spaces
    (newlines kept), so that offsets and line numbers stay those of the file."""
    out = list(source)
    i, n = 0, len(source)
    while i < n:
        c = source[i]
        if source.startswith("//", i):
            j = source.find("\n", i)
            j = n if j < 0 else j
        elif source.startswith("/*", i):
            j = source.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif source.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', source[i:])
            end = source.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
        elif c in "\"'":
            j = i + 1
            while j < n and source[j] != c:
                j += 2 if source[j] == "\\" else 1
            j += 1
        else:
            i += 1
            continue
        for k in range(i, min(j, n)):
            if out[k] != "\n":
                out[k] = " "
        i = j
    return "".join(out)


def statement_span(code, start):
    """[start, end) of the statement that begins at start: up to the ';' that
    closes it at parenthesis depth 0."""
    depth, i = 0, start
    while i < len(code):
        c = code[i]
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
            if depth < 0:
                return start, i
        elif c == ";" and depth == 0:
            return start, i + 1
        i += 1
    return start, i


def line_of(source, offset):
    return source.count("\n", 0, offset) + 1


def tags_for(lines, first, last):
    """The trace tags on lines first..last (1-based) and on the comment lines
    directly above first."""
    found = []
    k = first - 1
    while k >= 1 and lines[k - 1].lstrip().startswith("//"):
        k -= 1
    for number in range(k + 1, last + 1):
        m = TAG.search(lines[number - 1])
        if m:
            found.append((m.group(1), m.group(2).strip(), number))
    return found


class Worksheets:
    """Runs each cited worksheet once and keeps the values it prints."""

    def __init__(self):
        self.values = {}

    def printed(self, script):
        if script not in self.values:
            path = os.path.join(ROOT, script)
            try:
                run = subprocess.run([sys.executable, path], capture_output=True, text=True,
                                     cwd=ROOT, timeout=300)
            except (OSError, subprocess.TimeoutExpired) as e:
                self.values[script] = f"cannot run: {e}"
                return self.values[script]
            if run.returncode != 0:
                self.values[script] = f"exit {run.returncode}: {run.stderr.strip()[-300:]}"
                return self.values[script]
            table = {}
            for row in run.stdout.splitlines():
                parts = row.split()
                if len(parts) == 2:
                    table[parts[0]] = parts[1]
            self.values[script] = table
        return self.values[script]


def agrees(literal, printed):
    """printed rounds to literal at the digits literal was written with."""
    try:
        a, b = float(literal), float(printed)
    except ValueError:
        return False
    digits = significant_digits(literal)
    return abs(a - b) <= 0.5 * 10 ** (1 - digits) * max(abs(a), abs(b)) * 1.0001


def check_worksheet(tag_text, literal, sheets):
    """An empty string when the worksheet cited in tag_text prints literal,
    otherwise what is wrong."""
    m = WORKSHEET.search(tag_text)
    if not m:
        return ""  # a published source, named in words
    script, line, key = m.group(1), int(m.group(2)), m.group(3)
    path = os.path.join(ROOT, script)
    if not os.path.isfile(path):
        return f"{script} does not exist"
    lines = open(path, encoding="utf-8").read().splitlines()
    if line > len(lines) or key not in lines[line - 1]:
        return f"{script}:{line} does not name {key}"
    table = sheets.printed(script)
    if isinstance(table, str):
        return f"{script}: {table}"
    if key not in table:
        return f"{script} prints no {key}"
    if not agrees(literal, table[key]):
        return f"{script} prints {key} {table[key]}"
    return ""


def literals(path, everywhere):
    """(line, literal, tags) of the many-digit literals of the file's
    assertions (of its whole code with everywhere)."""
    source = open(path, encoding="utf-8").read()
    code = blank_comments_and_strings(source)
    lines = source.splitlines()
    if everywhere:
        # Every statement-like stretch: from after the last ; { or } to the next ;.
        spans = []
        start = 0
        for i, c in enumerate(code):
            if c in ";{}":
                spans.append((start, i + 1))
                start = i + 1
    else:
        spans = [statement_span(code, m.start()) for m in ASSERTION.finditer(code)]
    seen = set()
    for start, end in spans:
        # Tags count from the statement's first line of code, not from the
        # blank lines before it.
        body = code[start:end]
        first = line_of(source, start + len(body) - len(body.lstrip()))
        last = line_of(source, end)
        for m in NUMBER.finditer(code, start, end):
            if significant_digits(m.group(1)) < MIN_DIGITS or m.start() in seen:
                continue
            seen.add(m.start())
            yield line_of(source, m.start()), m.group(1), tags_for(lines, first, last)


def main(argv):
    everywhere = "--assertions" not in argv
    listing = "--list" in argv
    files = [a for a in argv if not a.startswith("--")]
    if any(a.startswith("--") and a not in ("--assertions", "--list") for a in argv):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    if not files:
        for folder, _, names in sorted(os.walk(os.path.join(ROOT, "tests"))):
            files += [os.path.join(folder, n) for n in sorted(names) if n.endswith(".cc")]
    sheets = Worksheets()
    untraced, traced = [], 0
    for path in files:
        shown = os.path.relpath(path, ROOT)
        for line, literal, tags in literals(path, everywhere):
            problem, by = "no // source: or // regression: comment", None
            for kind, text, _ in tags:
                if not text:
                    problem = f"an empty // {kind}: comment"
                    continue
                problem = check_worksheet(text, literal, sheets) if kind == "source" else ""
                if not problem:
                    by = kind
                    break
            if problem:
                untraced.append(f"{shown}:{line}: {literal}: {problem}")
            else:
                traced += 1
                if listing:
                    print(f"{shown}:{line}: {literal}: traced ({by})")
    for row in untraced:
        print(row)
    print(f"check-test-literals: {len(untraced)} untraced, {traced} traced many-digit literals"
          f" in {'the code' if everywhere else 'the assertions'} of {len(files)} files",
          file=sys.stderr)
    return 1 if untraced else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

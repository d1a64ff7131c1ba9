"""Reads lib/rules/orc-2026.txtpb (protobuf text format) into nested dicts
for the worksheets, without the protobuf package: every field is a list of
its values (a message is a dict), in the order written.

  from rules_txtpb import load
  rules = load()                        # the compiled-in rules file
  net = rules["hydro"][0]["rr_network"][0]
  one(net, "fn_min")                    # a singular field's value
"""
import os
import re

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
RULES = os.path.join(ROOT, "lib", "rules", "orc-2026.txtpb")
TOKEN = re.compile(r'\s+|#[^\n]*|"(?:[^"\\]|\\.)*"|[{}\[\]:,;<>]|[^\s{}\[\]:,;<>"#]+')


def _tokens(text):
    for m in TOKEN.finditer(text):
        t = m.group(0)
        if not t.strip() or t.startswith("#"):
            continue
        yield t


def _scalar(t):
    if t.startswith('"'):
        return bytes(t[1:-1], "utf-8").decode("unicode_escape")
    if t in ("true", "false"):
        return t == "true"
    try:
        return int(t)
    except ValueError:
        pass
    try:
        return float(t)
    except ValueError:
        return t  # an enum value's name


def _message(tokens, pos, close):
    out = {}
    while pos < len(tokens) and tokens[pos] != close:
        name = tokens[pos]
        pos += 1
        if tokens[pos] == ":":
            pos += 1
        values = out.setdefault(name, [])
        if tokens[pos] in ("{", "<"):
            sub, pos = _message(tokens, pos + 1, "}" if tokens[pos] == "{" else ">")
            values.append(sub)
            pos += 1
        elif tokens[pos] == "[":
            pos += 1
            while tokens[pos] != "]":
                if tokens[pos] in ("{", "<"):
                    sub, pos = _message(tokens, pos + 1, "}" if tokens[pos] == "{" else ">")
                    values.append(sub)
                    pos += 1
                else:
                    values.append(_scalar(tokens[pos]))
                    pos += 1
                if tokens[pos] == ",":
                    pos += 1
            pos += 1
        else:
            values.append(_scalar(tokens[pos]))
            pos += 1
        if pos < len(tokens) and tokens[pos] in (",", ";"):
            pos += 1
    return out, pos


def load(path=RULES):
    tokens = list(_tokens(open(path, encoding="utf-8").read()))
    message, _ = _message(tokens, 0, None)
    return message


def one(message, field):
    """The single value of a singular field (an error when absent or repeated)."""
    values = message[field]
    assert len(values) == 1, f"{field}: {len(values)} values"
    return values[0]

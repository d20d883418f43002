"""The registry of operations (rbhd/io/operations.hpp, docs/architecture.md §4) as the module and the
command line expose it: every op is a method of rbhd.Model with the registry's positional arguments and
a docstring made of the registry's text, every method is an op, and `rbhd --help` lists every op
with its description."""
import os
import re
import subprocess

import rbhd

from conftest import ROOT

OPS = rbhd.operations()


def test_the_registry_lists_the_protocols_ops():
    names = [op["name"] for op in OPS]
    assert len(names) == len(set(names))
    assert {"check", "modes", "transitions", "achievable", "domain", "flow", "reset", "guard", "simulate", "compare"} <= set(names)
    for op in OPS:
        assert op["summary"] and op["answer"] and op["example"].startswith("rbhd " + op["name"] + " ")
        fields = [f["name"] for f in op["fields"]]
        assert len(fields) == len(set(fields))
        assert all(p["field"] in fields for p in op["positional"])


def test_every_op_is_a_method_with_the_registrys_signature_and_docstring():
    for op in OPS:
        method = getattr(rbhd.Model, op["name"])
        doc = method.__doc__
        signature = doc.splitlines()[0]
        # pybind11 writes the signature first: name(self: rbhd.Model, mode: handle, ..., **kwargs) -> object
        args = re.match(r"^%s\(self: rbhd\.Model(.*)\*\*kwargs\) -> object$" % op["name"], signature)
        assert args, signature
        assert re.findall(r"(\w+): handle", args.group(1)) == [p["name"] for p in op["positional"]]
        assert op["summary"] in doc
        assert "Returns " + op["answer"] + "." in doc
        for f in op["fields"]:
            assert "  %s (%s): %s\n" % (f["name"], f["type"], f["help"]) in doc, (op["name"], f["name"])
        assert "  scalar (text): " in doc


def test_every_method_is_an_op():
    methods = {m for m in dir(rbhd.Model) if not m.startswith("_") and callable(getattr(rbhd.Model, m))}
    assert methods == {op["name"] for op in OPS}


def test_positional_arguments_fill_their_fields(chapter):
    # reset's frm is the field "from"; by keyword as well as by position.
    a = chapter.reset(frm=["1"], to=["4"], q=[-1, 1], qd=[-5, 0], scalar="rational")
    assert a == chapter.reset(["1"], ["4"], [-1, 1], [-5, 0], scalar="rational")
    assert a["qd"] == [-1, -2]


def test_the_command_line_lists_every_op_with_its_description():
    exe = os.environ.get("RBHD", str(ROOT / "build" / "rbhd"))
    listing = subprocess.run([exe, "--help"], capture_output=True, text=True, check=True).stdout
    for op in OPS:
        first, example = (op["summary"], "e.g. " + op["example"])
        assert re.search(r"\n  %s +%s\n +%s\n" % (re.escape(op["name"]), re.escape(first), re.escape(example)), listing), op["name"]
        own = subprocess.run([exe, op["name"], "--help"], capture_output=True, text=True)
        assert own.returncode == 0 and ("Usage: " in own.stdout), op["name"]

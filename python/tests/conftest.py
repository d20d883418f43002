"""Shared fixtures of the Python module's tests: the chapter's model, a running `rbhd query` on the same
model file (the JSON-lines answers the module must agree with), and the chapter's states.

Run from the build tree (ctest sets these):
    PYTHONPATH=build/python RBHD=build/rbhd RBHD_MODELS=examples/models python3 -m pytest python/tests
"""
import json
import os
import subprocess
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import settings

import rbhd

# Seeded and small: the suite runs in CI under a tight time budget (seconds in all).
settings.register_profile("rbhd", max_examples=40, deadline=None, derandomize=True, print_blob=True)
settings.load_profile("rbhd")

ROOT = Path(__file__).resolve().parents[2]
MODELS = Path(os.environ.get("RBHD_MODELS", ROOT / "examples" / "models"))
GOLDEN = ROOT / "tests" / "golden"
CHAPTER = str(MODELS / "chapter.json")


class Query:
    """`rbhd query MODEL` kept running: one request line in, its answer line out."""

    def __init__(self, model, params=()):
        exe = os.environ.get("RBHD", str(ROOT / "build" / "rbhd"))
        args = [exe, "query", model] + [f"--param={k}={v}" for k, v in params]
        self.process = subprocess.Popen(args, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)

    def __call__(self, request):
        self.process.stdin.write(json.dumps(request, default=str) + "\n")  # Fraction → "p/q"
        self.process.stdin.flush()
        return json.loads(self.process.stdout.readline())

    def close(self):
        self.process.stdin.close()
        self.process.wait(timeout=10)


@pytest.fixture(scope="session")
def chapter():
    return rbhd.Model(CHAPTER)


@pytest.fixture(scope="session")
def query():
    q = Query(CHAPTER)
    yield q
    q.close()


def call(model, request):
    """The module's method for a JSON-lines request: positional fields, then the rest as keywords."""
    r = dict(request)
    op = r.pop("op")
    if op in ("domain", "flow", "guard", "simulate"):
        return getattr(model, op)(r.pop("mode"), r.pop("q"), r.pop("qd"), **r)
    if op == "reset":
        return model.reset(r.pop("from"), r.pop("to"), r.pop("q"), r.pop("qd"), **r)
    return getattr(model, op)(**r)


def as_json(value):
    """A module answer in the JSON-lines form: Fractions as "p/q", numpy arrays as lists."""
    if isinstance(value, Fraction):
        return str(value)
    if isinstance(value, dict):
        return {k: as_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [as_json(v) for v in value]
    if hasattr(value, "tolist"):
        return as_json(value.tolist())
    return value


def answer(model, request):
    """The module's answer to `request` as `rbhd query` writes it (without "ok"), errors included."""
    try:
        return as_json(call(model, request))
    except rbhd.Error as e:
        return {"error": {"code": e.code, "message": str(e)}}


def expected(query, request):
    a = query(request)
    a.pop("ok")
    return a


def golden_json(name):
    a = json.loads((GOLDEN / name).read_text())
    a.pop("ok", None)
    return a

"""Property-based fuzzing of what clients send (docs/design.md §8 ``pgagen build``, §9 the
service): the spec loader turns any TOML-ish value into a spec or its one-line SpecError, and
schemathesis drives every endpoint of the OpenAPI schema against a live ``pgagen serve``: no
5xx from any endpoint, every answer documented in the schema (status, media type, body)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from pgagen.frontend.spec import SCHEMA, LibrarySpec, SpecError, parse_spec

#: the words a spec is made of: its tables, keys and typical values, so that the examples
#: reach the checks behind the first unknown key
WORDS = sorted({k for t in SCHEMA.values() for k in t} | set(SCHEMA) | {
    "motor", "point", "line", "plane", "multivector", "rotor", "direction", "M:motor",
    "P:point", "a:point", "b:line", "M:normalized", "P:unit", "unit", "normalized", "M >> P",
    "a & b", "gp", "wedge", "join", "norm", "hodge", "pga3d", "x", "c", "rust", "glsl",
    "python", "cmake", "double", "float", "klein", "../out", "/tmp/x", "~", "0.1.0"})
#: any character, lone surrogates and controls included (more often than uniformly)
CHARS = st.one_of(st.sampled_from(["\ud800", "\udfff", "\x00", "\n", '"', "]", "*"]),
                  st.characters(exclude_categories=()))
TEXT = st.one_of(st.sampled_from(WORDS), st.text(CHARS, max_size=12))
SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-3, 12),
                    st.integers(-2 ** 70, 2 ** 70), st.floats(), TEXT)
VALUES = st.recursive(SCALARS, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(TEXT, inner, max_size=4)), max_leaves=10)


def _table(name: str) -> st.SearchStrategy:
    """A table of ``name`` with some of its keys (any values, often the right kind)."""
    keys = SCHEMA[name]
    value = st.one_of(VALUES, st.lists(st.sampled_from(WORDS), max_size=3),
                      st.integers(1, 8), st.sampled_from(WORDS))
    return st.fixed_dictionaries({}, optional={k: value for k in keys}).flatmap(
        lambda d: st.dictionaries(TEXT, VALUES, max_size=1).map(lambda extra: {**d, **extra})
        if d and len(d) % 3 == 0 else st.just(d))


SPECS = st.one_of(
    st.fixed_dictionaries({}, optional={
        "library": st.one_of(_table("library"), VALUES),
        **{t: st.one_of(st.lists(_table(t), max_size=3), VALUES)
           for t in ("kernel", "products", "sandwiches", "unary")}}),
    st.dictionaries(TEXT, VALUES, max_size=4), VALUES, st.text(CHARS, max_size=200))


def _one_line(err: BaseException) -> str:
    msg = str(err)
    assert msg and "\n" not in msg.strip("\n") and "Traceback" not in msg
    return msg


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(SPECS)
def test_spec_loader_gives_a_spec_or_its_one_line_error(data):
    try:
        spec = parse_spec(data, "fuzz.toml")
    except SpecError as err:
        msg = _one_line(err)
        assert msg.startswith("fuzz.toml") or "file name" in msg
        msg.encode("utf-8")                   # printable on any terminal or reply
        return
    assert isinstance(spec, LibrarySpec)
    assert 1 <= spec.dim <= 8 and spec.name.isidentifier()
    for k, _ in spec.kernels:
        assert k.dim == spec.dim and k.name.isidentifier()
    try:
        spec.out_dir()
    except SpecError as err:
        _one_line(err)


@settings(max_examples=200, deadline=None)
@given(st.text(CHARS, max_size=60))
def test_spec_file_names_never_escape_the_error(name):
    try:
        parse_spec({"library": {"name": "x", "dim": 3}}, name or "x.toml")
    except SpecError as err:
        _one_line(err).encode("utf-8")


# -- schemathesis against the service ---------------------------------------------------------

schemathesis = pytest.importorskip("schemathesis", reason="schemathesis is not installed: "
                                   "pip install -e '.[test]'")
pytest.importorskip("fastapi", reason="the serve extra is not installed")

from schemathesis.checks import not_a_server_error  # noqa: E402
from schemathesis.specs.openapi.checks import (content_type_conformance,  # noqa: E402
                                               response_schema_conformance,
                                               status_code_conformance)

from pgagen.serve import launch  # noqa: E402
from pgagen.serve.app import ServeConfig, create_app  # noqa: E402

SCHEMA_API = schemathesis.openapi.from_dict(create_app(ServeConfig(workers=1, warm=False))
                                            .openapi())
CHECKS = [not_a_server_error, status_code_conformance, content_type_conformance,
          response_schema_conformance]


schemathesis.serializer.alias("application/toml", "text/plain")   # a TOML body is its text


@pytest.fixture(scope="module")
def server():
    """Small budgets: a generated request can be heavy (a general product in dim 8)."""
    proc, base = launch.start("--workers", "2", "--timeout", "5", "--max-terms", "20000",
                              "--read-timeout", "10")
    yield base
    launch.stop(proc)


@SCHEMA_API.parametrize()
@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                 HealthCheck.function_scoped_fixture])
def test_no_endpoint_answers_5xx_or_off_schema(case, server):
    case.call_and_validate(base_url=server, checks=CHECKS)

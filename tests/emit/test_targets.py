"""The target registry (docs/design.md §7): a language is one target class.  A toy target,
defined here and nowhere in pgagen, is plugged into the registry; the library it builds runs
and matches the reference evaluator on random inputs, and its manifest passes the verifier's
manifest check."""

from __future__ import annotations

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from pgagen.core.targets import FILE_SUFFIXES, LANGUAGES, RESERVED, TITLES, VARIANTS
from pgagen.emit.abi import field_name, kernel_out_key
from pgagen.emit.forms.base import Form, FormPrint
from pgagen.emit.forms.registry import FORMS
from pgagen.emit.forms.soa import form_kind
from pgagen.emit.lanes import LanePrinter
from pgagen.emit.library import render_library
from pgagen.emit.targets.base import INDENT, Printer, Target
from pgagen.emit.targets.registry import TARGETS, register
from pgagen.frontend.spec import KernelSpec
from pgagen.optimize.kernel import compile_kernel
from pgagen.reference.evaluator import evaluate_named
from pgagen.verify.driver import RUNNERS
from pgagen.verify.manifest import check_manifest


class ToyPrinter(Printer):
    """Python over SimpleNamespace inputs, results as dicts: enough to run here."""

    lang = "toy"
    functions = {n: f"math.{n}" for n in ("sqrt", "sin", "cos", "acos", "atan2", "atan")} | \
        {"abs": "abs"}

    def let(self, name, value, assign):
        """One assignment."""
        return f"{name} = {value}"

    def if_statement(self, st):
        """A Python if/else."""
        return ([f"if {self.condition(st.cond)}:"] + self.block(st.then, set())
                + ["else:"] + self.block(st.other, set()))


class ToyTarget(Target):
    """One file ``<prefix>_toy.py`` with one function per kernel; nothing else."""

    language = "toy"
    printer = ToyPrinter

    def result(self, k, lines, values, unused, abi, scalar):
        """A dict of the output fields (a bare value for a scalar)."""
        if k.out_kind == "scalar":
            return lines + [f"return {values[0]}"]
        pairs = ", ".join(f"{field_name(b.name)!r}: {v}" for b, v in zip(k.out_fields, values))
        return lines + [f"return {{{pairs}}}"]

    def kernel_row(self, k, abi, scalar, row):
        """The function's parameters and body."""
        inputs = list(k.ctx.inputs.values())
        return {"toy_params": ", ".join(i.name for i in inputs),
                "toy_body": self.body(k, "double", abi, self.param_names(inputs))}

    def render(self, em):
        """The one file, no template."""
        em.file_names["toy"] = f"{em.abi.prefix}_toy.py"
        text = ["import math", ""]
        for r in em.rows:
            text += [f"def {r['name']}({r['toy_params']}):"] + [INDENT + x for x in r["toy_body"]]
        em.files[em.file_names["toy"]] = "\n".join(text) + "\n"

    def kernel_symbols(self, k, row, abi, file_names):
        """The file and the function."""
        return {"file": file_names["toy"], "function": k.spec.name,
                "output_type": kernel_out_key(k)}

    def batch_symbols(self, bk, abi, file_names):
        """No batch loops."""
        return {}

    def print_pairs(self, em):
        """The toy form: ``<k>_pairs(As, Bs)``, the kernel over two lists, appended."""
        text = "".join(f"\ndef {n}_pairs(As, Bs):\n{INDENT}return [{n}(a, b) for a, b in "
                       "zip(As, Bs)]\n" for n in em.form_rows["pairs"])
        return FormPrint(text=text, symbols={(n, "pairs"): {"toy": f"{n}_pairs",
                                                            "executes": "one call per pair"}
                                             for n in em.form_rows["pairs"]})


class PairsForm(Form):
    """A toy form, defined here and nowhere in pgagen: the products of two versors over two
    lists."""

    name = "pairs"

    def rows(self, em):
        """The kernels that are products of two versors."""
        return [k.spec.name for k in em.kernels if form_kind(k) == "product"]


KERNELS = [("gp_motors", "A * B", [("A", "motor"), ("B", "motor")]),
           ("join_points", "P & Q", [("P", "point"), ("Q", "point")]),
           ("line_norm", "norm(L)", [("L", "line")])]


@pytest.fixture(scope="module")
def toy_library(tmp_path_factory):
    """The toy target registered for the module's tests, and the library it built."""
    mp = pytest.MonkeyPatch()
    mp.setitem(TARGETS, "toy", ToyTarget())
    mp.setitem(FORMS, "pairs", PairsForm())
    try:
        kernels = [compile_kernel(KernelSpec(n, e, 3, ins)) for n, e, ins in KERNELS]
        files = render_library(kernels, "toyl", ["toy"], "double", "test")
    finally:
        mp.undo()
    folder = tmp_path_factory.mktemp("toy")
    for name, text in files.items():
        (folder / name).write_text(text)
    return kernels, files, folder


def test_the_core_languages_are_registered_in_order():
    """Every language of the core list has a target, in the list's order, whose printer's
    reserved words are the core table."""
    assert list(TARGETS) == list(LANGUAGES)
    for name, target in TARGETS.items():
        assert target.language == name
        assert target.printer.reserved == RESERVED[name]


def test_every_output_variant_has_a_file_and_a_verify_runner():
    """Each language of the core list has a title, reserved words and output variants, each
    variant a file name and a verify runner registered under its language."""
    variants = [v for lang in LANGUAGES for v in VARIANTS[lang]]
    assert set(TITLES) == set(RESERVED) == set(VARIANTS) == set(LANGUAGES)
    assert set(variants) <= set(FILE_SUFFIXES)
    assert sorted(RUNNERS) == sorted(variants)
    for lang in LANGUAGES:
        assert {RUNNERS[v].language for v in VARIANTS[lang]} == {lang}


def test_a_plugged_in_target_writes_only_its_files(toy_library):
    """The toy language gets its one file, KERNELS.md and the manifest, with its symbols."""
    _, files, _ = toy_library
    assert sorted(files) == ["KERNELS.md", "manifest.json", "toyl_toy.py"]
    manifest = json.loads(files["manifest.json"])
    assert manifest["files"] == {"toy": "toyl_toy.py", "all": sorted(files)}
    assert [sorted(k["symbols"]) for k in manifest["kernels"]] == [["toy"]] * len(KERNELS)
    assert "toy" not in TARGETS and "pairs" not in FORMS     # the registries are as they were


def test_a_plugged_in_form_is_printed_by_the_target_that_has_it(toy_library):
    """The toy form reaches the manifest for the one product of two versors (and no core
    form, which the toy target does not print), and its function gives the kernel's values
    pair by pair."""
    kernels, files, _ = toy_library
    manifest = json.loads(files["manifest.json"])
    assert manifest["forms"] == [{"name": "gp_motors", "forms": {"pairs": {
        "toy": "gp_motors_pairs", "executes": "one call per pair"}}}]
    scope: dict = {}
    exec(compile(files["toyl_toy.py"], "toyl_toy.py", "exec"), scope)   # noqa: S102
    rng = np.random.default_rng(21)
    k = kernels[0]
    blades = [b.name for b in k.out_fields]
    values = [{i.name: {b: float(rng.normal()) for b in i.blades} for i in k.ctx.inputs.values()}
              for _ in range(3)]
    args = [[SimpleNamespace(**{field_name(b): x for b, x in v[n].items()}) for v in values]
            for n in k.ctx.inputs]
    for got, v in zip(scope["gp_motors_pairs"](*args), values):
        want = evaluate_named(k.spec.expr, 3, v, blades)
        assert np.allclose([got[field_name(b)] for b in blades], want, rtol=1e-12, atol=1e-12)


def test_the_lane_forms_targets_name_their_lane_printers():
    """The targets that print lane programs own their lane printer (a Visitor of the lane
    IR); the others have none."""
    printers = {name: t.lane_printer for name, t in TARGETS.items()}
    assert {n for n, p in printers.items() if p is not None} == {"c", "glsl", "rust", "wgsl"}
    assert all(issubclass(p, LanePrinter) for p in printers.values() if p is not None)


def test_a_plugged_in_target_passes_the_manifest_check(toy_library):
    """The verifier's manifest check accepts the toy symbols (a file in the folder)."""
    _, files, folder = toy_library
    check_manifest(json.loads(files["manifest.json"]), folder)


def test_a_plugged_in_target_computes_the_reference_values(toy_library):
    """Each toy function on random inputs equals the reference evaluator's result."""
    kernels, files, _ = toy_library
    scope: dict = {}
    exec(compile(files["toyl_toy.py"], "toyl_toy.py", "exec"), scope)   # noqa: S102
    rng = np.random.default_rng(20)
    for k in kernels:
        fn = scope[k.spec.name]
        for _ in range(5):
            values = {i.name: {b: float(rng.normal()) for b in i.blades}
                      for i in k.ctx.inputs.values()}
            args = [SimpleNamespace(**{field_name(b): v for b, v in values[n].items()})
                    for n in k.ctx.inputs]
            got = fn(*args)
            blades = [b.name for b in k.out_fields]
            want = evaluate_named(k.spec.expr, 3, values, blades)
            got = [got] if k.out_kind == "scalar" else [got[field_name(b)] for b in blades]
            assert np.allclose(got, want, rtol=1e-12, atol=1e-12), (k.spec.name, got, want)
            assert all(math.isfinite(g) for g in got)

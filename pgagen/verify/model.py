"""Verify stage: the manifest's data model for verification (algebra, inputs, kernels, batch
entries, report rows), read from ``manifest.json`` alone (docs/design.md §7).
"""

from __future__ import annotations

import contextvars
import math
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np



#: (rtol, atol) per precision
TOLERANCES = {"double": (1e-9, 1e-9), "float": (2e-4, 2e-4)}


DEFAULT_SAMPLES = 64


LARGE = 1e3


TINY = 1e-3


class VerifyRow(NamedTuple):
    """One report row: a kernel in one language or GLSL variant."""

    kernel: str
    lang: str
    max_abs_err: float
    max_rel_err: float
    ok: bool
    message: str
    tolerance: float = math.nan     # rtol of the row's precision (atol is the same)


@dataclass
class VerifyReport:
    """The rows of one verify run and their pass/fail summary."""

    rows: list[VerifyRow] = field(default_factory=list)

    @property
    def passed(self) -> int:
        """Number of rows that passed."""
        return sum(1 for r in self.rows if r.ok)

    @property
    def failed(self) -> int:
        """Number of rows that failed."""
        return sum(1 for r in self.rows if not r.ok)

    @property
    def ok(self) -> bool:
        """True iff something ran and nothing failed."""
        return self.failed == 0 and self.passed > 0

    def row(self, kernel: str, lang: str) -> VerifyRow:
        """The row of ``kernel`` in ``lang`` (KeyError if absent)."""
        for r in self.rows:
            if r.kernel == kernel and r.lang == lang:
                return r
        raise KeyError((kernel, lang))

    def format(self) -> str:
        """The report as a text table, led by the relative error and the tolerance it is
        held to, closed by the rule and ``N passed, M failed`` (docs/design.md §14)."""
        head = ("kernel", "lang", "max_rel_err", "tolerance", "result", "max_abs_err", "note")
        body = [(r.kernel, r.lang, _fmt_err(r.max_rel_err), _fmt_err(r.tolerance),
                 "ok" if r.ok else "FAIL", _fmt_err(r.max_abs_err), r.message)
                for r in self.rows]
        widths = [max(len(str(x[i])) for x in [head] + body) for i in range(6)]
        lines = []
        for x in [head] + body:
            cells = [str(x[i]).ljust(widths[i]) for i in range(6)] + [x[6]]
            lines.append("  ".join(cells).rstrip())
        lines.append("a blade passes when |got - want| <= tolerance * (1 + s), s = max(1, "
                     "the sample's largest |want|); max_rel_err: the largest |got - want| / s")
        lines.append(f"{self.passed} passed, {self.failed} failed")
        return "\n".join(lines)


def _fmt_err(x: float) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.2e}"


class VerifyError(ValueError):
    """The folder or its manifest cannot be verified at all (exit status 2)."""


def blade_indices(blade: str) -> list[int]:
    """The basis vector indices of a blade name (``"e021"`` -> [0, 2, 1], ``"1"`` -> [])."""
    if blade == "1":
        return []
    if not (blade.startswith("e") and blade[1:].isdigit()):
        raise VerifyError(f"not a blade name: {blade!r}")
    return [int(c) for c in blade[1:]]


def blade_grade(blade: str) -> int:
    """The grade of a blade name."""
    return len(blade_indices(blade))


#: the ideal blades listed by the manifest being sampled (``algebra.ideal_blades``, written for
#: profiles whose degenerate vector is not e0, e.g. Lengyel's); None: the blades with e0
IDEAL_BLADES: contextvars.ContextVar = contextvars.ContextVar("pgagen_verify_ideal", default=None)


def is_ideal(blade: str) -> bool:
    """Whether a blade is ideal (contains the degenerate vector) in the manifest being sampled."""
    ideal = IDEAL_BLADES.get()
    if ideal is not None:
        return blade in ideal
    return 0 in blade_indices(blade)


@dataclass
class AlgebraInfo:
    """The manifest's algebra: dimension, basis and field names, profile, ideal blades."""

    dim: int
    basis: list[str]
    field_names: list[str]
    profile: str | None = None
    signature: list[int] | None = None
    #: index of the basis vector that squares to 0 (docs/design.md: e0); only passed on to the
    #: reference, the sampler's "ideal" blades are those containing index 0
    degenerate: int = 0
    #: manifest ``ideal_blades`` / ``motor_generator_grade`` (profiles such as Lengyel's,
    #: whose kinds are complements): the sampler's ideal blades and the grade of exp(B)
    ideal: frozenset | None = None
    generator_grade: int = 2

    @classmethod
    def from_manifest(cls, alg: Any) -> "AlgebraInfo":
        """Read the manifest's ``algebra`` object (or the whole manifest)."""
        if isinstance(alg, AlgebraInfo):
            return alg
        if "algebra" in alg and isinstance(alg["algebra"], dict):
            alg = alg["algebra"]
        try:
            dim = int(alg["dim"])
            basis = list(alg["basis"])
        except (KeyError, TypeError, ValueError) as exc:
            raise VerifyError(f"manifest algebra needs 'dim' and 'basis' ({exc})") from None
        names = alg.get("field_names") or ["s" if b == "1" else b for b in basis]
        if len(names) != len(basis):
            raise VerifyError("manifest algebra.field_names and basis differ in length")
        ideal = alg.get("ideal_blades")
        return cls(dim, basis, list(names), alg.get("profile"), alg.get("signature"),
                   int(alg.get("degenerate", 0) or 0),
                   frozenset(ideal) if ideal is not None else None,
                   int(alg.get("motor_generator_grade", 2)))

    def field(self, blade: str) -> str:
        """The struct field name of a blade."""
        try:
            return self.field_names[self.basis.index(blade)]
        except ValueError:
            raise VerifyError(f"blade {blade!r} is not in algebra.basis {self.basis}") from None

    def blades_of_grade(self, k: int) -> list[str]:
        """The basis blades of grade ``k``, in storage order."""
        return [b for b in self.basis if blade_grade(b) == k]


@dataclass
class CheckedInput:
    """One kernel input: its kind, the blades it reads, its struct fields, its assumptions."""

    name: str
    kind: str | None
    blades: list[str]
    fields: list[str]
    assumptions: set[str]


def inputs_of(kernel: dict, kinds: dict | None = None) -> list[CheckedInput]:
    """The inputs of a manifest kernel (fields from the manifest's ``kinds`` where absent)."""
    assumptions = kernel.get("assumptions") or {}
    out = []
    for spec in kernel.get("inputs", []):
        blades = list(spec["blades"])
        fields = spec.get("fields")
        if fields is None and kinds and spec.get("kind") in kinds:
            fields = kinds[spec["kind"]]
        fields = list(fields) if fields is not None else list(blades)
        missing = [b for b in blades if b not in fields]
        if missing:
            raise VerifyError(f"kernel {kernel.get('name')}: input {spec['name']} reads "
                              f"{missing} which are not in its fields {fields}")
        assume = assumptions.get(spec["name"], [])
        if isinstance(assume, str):
            assume = [assume]
        out.append(CheckedInput(spec["name"], spec.get("kind"), blades, fields, set(assume)))
    return out


def output_of(kernel: dict) -> tuple[list[str], list[str], str | None]:
    """(blades, fields, kind) of a manifest kernel's output."""
    out = kernel.get("output") or {}
    blades = list(out.get("blades", []))
    fields = list(out.get("fields") or blades)
    missing = [b for b in blades if b not in fields]
    if missing:
        raise VerifyError(f"kernel {kernel.get('name')}: output blades {missing} are not in "
                          f"output.fields {fields}")
    return blades, fields, out.get("kind")


def plain(kind: str | None) -> bool:
    """A scalar is a plain number in every language (the one ABI), not a struct."""
    return kind == "scalar"


def member(kind: str | None, alg: "AlgebraInfo", blade: str) -> str:
    """'.field' of a struct kind, '' for a plain scalar."""
    return "" if plain(kind) else f".{alg.field(blade)}"


def fill_inputs(k: "CheckedKernel", alg: "AlgebraInfo", types: list[str], var: str, src: str,
                indent: str = "        ") -> tuple[list[str], str]:
    """C-like lines declaring the kernel's inputs ``<var>0, <var>1, …`` of ``types`` and
    filling their fields from consecutive ``src[col]`` (C and GLSL harnesses); returns the
    lines and the call's argument list."""
    lines, col = [], 0
    for a, (t, inp) in enumerate(zip(types, k.inputs)):
        lines.append(f"{indent}{t} {var}{a};")
        for b in inp.fields:
            lines.append(f"{indent}{var}{a}{member(inp.kind, alg, b)} = {src}[{col}];")
            col += 1
    return lines, ", ".join(f"{var}{a}" for a in range(len(k.inputs)))


@dataclass(eq=False)
class CheckedKernel:
    """One manifest kernel with its samples and the reference results per precision."""

    index: int
    name: str
    expr: str
    raw: dict
    inputs: list[CheckedInput]
    out_blades: list[str]
    out_fields: list[str]
    n: int = 0
    labels: list[str] = field(default_factory=list)
    values: dict = field(default_factory=dict)
    want: dict = field(default_factory=dict)       # precision -> (len(basis), n)
    valid: dict = field(default_factory=dict)      # precision -> bool (n,)
    ref_error: str | None = None
    batch: "Batch | None" = None
    forms: dict = field(default_factory=dict)      # form -> its manifest "forms" entry

    @property
    def out_kind(self) -> str | None:
        """The output's kind in the manifest (None when not given)."""
        return (self.raw.get("output") or {}).get("kind")

    @property
    def in_stride(self) -> int:
        """Scalars per sample over all inputs' fields."""
        return sum(len(i.fields) for i in self.inputs)

    def packed_inputs(self) -> np.ndarray:
        """(n, in_stride) float64: per sample every input's fields in order."""
        cols = [self.values[i.name][b] for i in self.inputs for b in i.fields]
        if not cols:
            return np.zeros((self.n, 0))
        return np.stack(cols, axis=1)


@dataclass(eq=False)
class Batch:
    """A manifest "batch" entry: the batch form of the kernel of the same name, checked on
    that kernel's samples and reference results (rows named ``<kernel>_batch``)."""

    raw: dict
    setup: list[int]        # indices into kernel.inputs, in setup_inputs order
    element: list[int]      # indices into kernel.inputs, in element_inputs order

    def sym(self, lang: str) -> dict | None:
        """The batch entry's symbols for ``lang`` (None if absent)."""
        return (self.raw.get("symbols") or {}).get(lang)


def attach_batches(manifest: dict, kernels: list[CheckedKernel]) -> list[VerifyRow]:
    """Attach every manifest batch entry to its kernel; rows for unusable entries."""
    by_name = {k.name: k for k in kernels}
    bad = []
    for i, raw in enumerate(manifest.get("batch") or []):
        name = raw.get("name") if isinstance(raw, dict) else None
        k = by_name.get(name)
        row_name = f"{name}_batch"
        if k is None:
            bad.append(VerifyRow(row_name, "-", math.nan, math.nan, False,
                                 f"batch entry #{i}: no kernel named {name!r}"))
            continue
        names = [inp.name for inp in k.inputs]
        setup, element = raw.get("setup_inputs") or [], raw.get("element_inputs") or []
        if sorted(setup + element) != sorted(names) or not element:
            bad.append(VerifyRow(row_name, "-", math.nan, math.nan, False,
                                 f"batch setup_inputs {setup} + element_inputs {element} do "
                                 f"not split the kernel's inputs {names}"))
            continue
        k.batch = Batch(raw, [names.index(n) for n in setup],
                         [names.index(n) for n in element])
    return bad


def batch_row(row: VerifyRow, k: CheckedKernel) -> VerifyRow:
    """The row renamed to the kernel's batch form, ``<kernel>_batch``."""
    return row._replace(kernel=f"{k.name}_batch")


def batch_inputs(k: CheckedKernel, which: list[int], dtype) -> np.ndarray:
    """(sum of fields, n) -> contiguous blocks: input a's (n, fields) array after another."""
    blocks = [np.stack([k.values[k.inputs[a].name][b] for b in k.inputs[a].fields], axis=1)
              for a in which]
    return np.ascontiguousarray(np.concatenate([b.ravel() for b in blocks]), dtype=dtype)


def fail_row(k: CheckedKernel, lang: str, message: str) -> VerifyRow:
    """A failing row of kernel ``k`` in ``lang`` with no error figures."""
    return VerifyRow(k.name, lang, math.nan, math.nan, False, message)


def batch_sym(k: CheckedKernel, lang: str, keys) -> dict | None:
    """The batch symbols of ``lang`` if they hold every key of ``keys``, else None."""
    sym = k.batch.sym(lang) if k.batch else None
    return sym if sym and all(x in sym for x in keys) else None


def input_cols(k: CheckedKernel) -> list[int]:
    """The first column of each input in the packed sample rows."""
    cols, c = [], 0
    for inp in k.inputs:
        cols.append(c)
        c += len(inp.fields)
    return cols


def precision(manifest: dict) -> str:
    """The manifest's scalar type as "float" or "double"."""
    s = str(manifest.get("scalar", "double")).lower()
    return "float" if s in ("float", "f32", "single") else "double"


def attach_forms(manifest: dict, kernels: list[CheckedKernel]) -> list[VerifyRow]:
    """Attach the manifest's "forms" entries (the vectorizing forms: SoA, SIMD, vec4) to
    their kernels; rows for entries naming no kernel."""
    by_name = {k.name: k for k in kernels}
    bad = []
    for entry in manifest.get("forms") or []:
        k = by_name.get(entry.get("name"))
        if k is None:
            bad.append(VerifyRow(f"{entry.get('name')}_forms", "-", math.nan, math.nan, False,
                                 f"forms entry: no kernel named {entry.get('name')!r}"))
            continue
        k.forms = dict(entry.get("forms") or {})
    return bad

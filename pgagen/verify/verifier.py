"""`pgagen verify DIR`: run every emitted kernel in every language against the reference.

The folder is described by its ``manifest.json`` (DESIGN.md §7).  For every kernel and every
emitted language (and GLSL variant) the verifier

1. draws random inputs that honour the kernel's kinds and assumptions
   (:func:`sample_inputs`), including hard cases (see below);
2. evaluates the kernel's expression on them with the reference evaluator
   :func:`pgagen.reference.evaluator.evaluate_named` (numpy, shares no code with the derivation),
   asking for *every* basis blade, so a kernel that drops a nonzero blade fails too;
3. runs the emitted code on the same inputs:

   * **C** - a wrapper ``.c`` that ``#include``\\ s the header, built with
     ``gcc -std=c99 -Wall -Wextra -Wpedantic -Werror -shared -fPIC`` and called through
     :mod:`ctypes`; the header alone is first compiled with the same strict flags, and the
     struct layouts are checked to be arrays of their fields in manifest order;
   * **Rust** - the file is compiled on its own (``rustc --crate-type rlib``), then a
     ``cdylib`` wrapper crate that includes it (``#[path = ...] mod kernels;``) exports
     ``extern "C"`` loops over the samples, called through :mod:`ctypes`; layouts are
     checked with ``offset_of!``;
   * **GLSL** - each variant (``glsl`` float #version 430, ``glsl_double`` double #version
     430, ``glsl_es`` float #version 310 es) is checked with ``glslangValidator``, both alone
     and inside the generated harness shader (:func:`_glsl_harness`: every kernel of the
     variant in one compute shader); then exactly that harness runs under moderngl
     (standalone EGL, OpenGL 4.3) as ONE shader and ONE dispatch per variant: invocation
     (x, y) evaluates kernel y on sample x.  The ES variant is validated as ES 310 and run
     as #version 430 (desktop GL has no ES context here).  Should the driver reject the
     shader, halves are compiled, down to single kernels, to name the failing ones;
   * **Python** - the module is imported by file path and called both with numpy arrays
     (all samples at once) and with plain floats (the first samples).

   * **batch forms** (the manifest's ``"batch"`` list) are checked on the samples and
     reference results of the kernel of the same name, as rows ``<kernel>_batch``: Python
     ``<k>_batch`` on arrays; C ``<prefix>_<k>_batch`` and Rust ``<k>_batch`` through
     extra functions of the same wrapper builds (per sample i: the batch with sample i's
     setup inputs over all n elements, keeping output i); GLSL: the ``.comp`` file under
     moderngl, one dispatch per sample, with the uniform setup struct from the Python
     module's ``<k>_setup`` (else the C wrapper's), float tolerance.

4. compares, per sample, every basis blade:

       |got - want| <= atol + rtol * scale,    scale = max(1, max |want| over that sample)

   Tolerances: double (C/Rust with ``"scalar": "double"``, GLSL double, Python)
   ``rtol = atol = 1e-9``; float (C float, Rust f32, GLSL float and ES) ``rtol = atol =
   2e-4``.  Float code is compared against the reference evaluated on the inputs rounded to
   float.  The reported relative error is ``|got - want| / scale``.

Samples on which the reference raises or returns nan/inf (e.g. division by a zero element)
are skipped and counted; a kernel whose samples are all skipped fails.  Hard cases among the
samples: zero inputs (only where the expression does not divide by that input), ideal
elements (direction = point of weight 0, vanishing plane e0) for general inputs, the
identity and pure translations for normalized motors, and all inputs large (1e3) or tiny
(1e-3) - for normalized/unit inputs only their ideal (e0) part is scaled, which keeps them
normalized.

The report is a table kernel x language with the largest errors, closed by the line
``N passed, M failed`` (one pass/fail per kernel x language or GLSL variant).  A missing
toolchain (gcc, rustc, glslangValidator, moderngl or an EGL OpenGL 4.3 context) is a
failure that names it, never a skip.  :func:`main_verify` returns 0 iff everything passed,
1 if something failed and 2 if the folder or the options are unusable.

Speed.  gcc, rustc and glslangValidator run as separate processes in worker threads
(:data:`TOOL_WORKERS`), all started before the samples are drawn; meanwhile the main thread
samples, evaluates the reference once per kernel and precision (shared by every language),
runs the GLSL harnesses and the Python module, and last calls the C and Rust libraries.
``timings=`` of :func:`verify_dir` (and bench/bench_verify.py) reports the phases.

Mesa llvmpipe and big shaders (Mesa 22.3.6, LLVM 15; gallivm's NIR backend).  An earlier
harness put all kernels in one ``main`` behind ``switch (pgv_kernel)`` (a uniform), each
case reading its inputs from and writing its outputs to the SSBOs itself.  On llvmpipe that
failed in two independent ways:

1. *Wrong results past ~78 kernels* (NaN = outputs never written, or another kernel's
   values), with ``switch`` and with an ``if / else if`` chain alike.  gallivm executes all
   control flow as SIMD masks and keeps the condition masks on a stack of
   ``LP_MAX_TGSI_NESTING`` = 80 entries (lp_bld_limits.h); ``lp_exec_mask_cond_push``
   silently ignores conditions nested deeper than that.  A switch (lowered to nested
   conditionals) or an else-if chain nests one level per kernel, so from case ~78 on the
   kernels' masks are wrong.  Measured on the 235-kernel pga3d library in one shader:
   157 kernels fail, exactly those at position >= 78 in the switch or else-if chain.
2. *Compile time superlinear in the number of SSBO accesses*: gallivm emits every SSBO
   load/store as a loop over the SIMD lanes with per-lane branches (bounds and exec mask),
   i.e. several basic blocks per access, and LLVM's passes (coroutine frame building,
   dominator trees, ...) grow faster than linearly in them.  Flat ``if``-blocks with their
   own SSBO accesses: 32 kernels 2.7 s, 64 kernels 10 s of JIT; all 235 in the switch
   harness: 2 minutes, even with GALLIVM_PERF=nopt.  Chunks of 8 kernels (the previous
   workaround) stayed correct and kept each JIT small, but made 30 shaders per variant,
   each re-parsing the whole 83 KB library (~45 ms): ~11 s per variant on pga3d (chunk
   size 1: 20 s, 2: 14 s, 4: 10 s, 8: 11 s, 32: 19 s), ~32 s of a 40 s cold run.

The harness now (a) reads each sample's inputs once into a local array of the largest
input stride and writes a local output array once, outside the kernels, so the shader has
a fixed number of SSBO accesses however many kernels it holds, and (b) selects the kernel
with a flat sequence of top-level ``if (pgv_k == y)`` blocks (nesting depth 1, no else, no
switch).  The whole pga3d library is then one shader per variant: ~0.3 s front end plus
~0.6 s JIT and run, all 235 kernels correct.  (The same harness with a ``switch`` or an
else-if chain still fails from position 78 on, as in 1.)  Timings are with Mesa's shader
disk cache off (MESA_SHADER_CACHE_DISABLE=true); a warm cache skips the JIT.
"""

from __future__ import annotations

import argparse
import ast
import concurrent.futures
import contextlib
import contextvars
import ctypes
import importlib.util
import inspect
import itertools
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import warnings
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, NamedTuple

import numpy as np

#: (rtol, atol) per precision
TOLERANCES = {"double": (1e-9, 1e-9), "float": (2e-4, 2e-4)}
DEFAULT_SAMPLES = 64
#: languages accepted by --lang; "glsl" selects every GLSL variant
LANGS = ("c", "rust", "glsl", "python")
GLSL_VARIANTS = ("glsl", "glsl_double", "glsl_es")
#: how many samples the Python module is also called on with plain floats
PYTHON_SCALAR_CALLS = 3
LARGE = 1e3
TINY = 1e-3
#: worker threads for the toolchain commands (gcc, rustc, glslangValidator run at once)
TOOL_WORKERS = 4
#: the order in which the builds are started (longest first) and the runs are done
#: (in-process runs first, while gcc and rustc are still busy)
_START_ORDER = ("rust", "c", "glsl", "glsl_double", "glsl_es", "python")
_RUN_ORDER = ("glsl", "glsl_double", "glsl_es", "python", "c", "rust")
#: the phases :func:`verify_dir` times (``timings``): seconds summed per phase; the tool
#: phases run in worker threads and overlap the others
PHASES = ("sampling", "reference", "gcc", "rustc", "glslangValidator", "GL context",
          "GL compile", "GL run", "python run", "c run", "rust run")
#: per-command time limit for compilers (seconds)
TOOL_TIMEOUT = 300

C_STRICT_FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"]


# ---------------------------------------------------------------------------------------
# report
# ---------------------------------------------------------------------------------------
class VerifyRow(NamedTuple):
    kernel: str
    lang: str
    max_abs_err: float
    max_rel_err: float
    ok: bool
    message: str


@dataclass
class VerifyReport:
    rows: list[VerifyRow] = field(default_factory=list)

    @property
    def passed(self) -> int:
        return sum(1 for r in self.rows if r.ok)

    @property
    def failed(self) -> int:
        return sum(1 for r in self.rows if not r.ok)

    @property
    def ok(self) -> bool:
        return self.failed == 0 and self.passed > 0

    def row(self, kernel: str, lang: str) -> VerifyRow:
        for r in self.rows:
            if r.kernel == kernel and r.lang == lang:
                return r
        raise KeyError((kernel, lang))

    def format(self) -> str:
        head = ("kernel", "lang", "max_abs_err", "max_rel_err", "result", "note")
        body = [(r.kernel, r.lang, _fmt_err(r.max_abs_err), _fmt_err(r.max_rel_err),
                 "ok" if r.ok else "FAIL", r.message) for r in self.rows]
        widths = [max(len(str(x[i])) for x in [head] + body) for i in range(5)]
        lines = []
        for x in [head] + body:
            cells = [str(x[i]).ljust(widths[i]) for i in range(5)] + [x[5]]
            lines.append("  ".join(cells).rstrip())
        lines.append(f"{self.passed} passed, {self.failed} failed")
        return "\n".join(lines)


def _fmt_err(x: float) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.2e}"


class VerifyError(ValueError):
    """The folder or its manifest cannot be verified at all (exit status 2)."""


# ---------------------------------------------------------------------------------------
# blades, algebra and kernels from the manifest
# ---------------------------------------------------------------------------------------
def _indices(blade: str) -> list[int]:
    if blade == "1":
        return []
    if not (blade.startswith("e") and blade[1:].isdigit()):
        raise VerifyError(f"not a blade name: {blade!r}")
    return [int(c) for c in blade[1:]]


def _grade(blade: str) -> int:
    return len(_indices(blade))


#: the ideal blades listed by the manifest being sampled (``algebra.ideal_blades``, written for
#: profiles whose degenerate vector is not e0, e.g. Lengyel's); None: the blades with e0
_IDEAL: contextvars.ContextVar = contextvars.ContextVar("pgagen_verify_ideal", default=None)


def _is_ideal(blade: str) -> bool:
    ideal = _IDEAL.get()
    if ideal is not None:
        return blade in ideal
    return 0 in _indices(blade)


@dataclass
class AlgebraInfo:
    dim: int
    basis: list[str]
    field_names: list[str]
    profile: str | None = None
    signature: list[int] | None = None
    #: index of the basis vector that squares to 0 (DESIGN.md: e0); only passed on to the
    #: reference, the sampler's "ideal" blades are those containing index 0
    degenerate: int = 0
    #: manifest ``ideal_blades`` / ``motor_generator_grade`` (profiles such as Lengyel's,
    #: whose kinds are complements): the sampler's ideal blades and the grade of exp(B)
    ideal: frozenset | None = None
    generator_grade: int = 2

    @classmethod
    def from_manifest(cls, alg: Any) -> "AlgebraInfo":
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
        try:
            return self.field_names[self.basis.index(blade)]
        except ValueError:
            raise VerifyError(f"blade {blade!r} is not in algebra.basis {self.basis}") from None

    def blades_of_grade(self, k: int) -> list[str]:
        return [b for b in self.basis if _grade(b) == k]


@dataclass
class _Input:
    name: str
    kind: str | None
    blades: list[str]
    fields: list[str]
    assumptions: set[str]


def _inputs_of(kernel: dict, kinds: dict | None = None) -> list[_Input]:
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
        out.append(_Input(spec["name"], spec.get("kind"), blades, fields, set(assume)))
    return out


def _output_of(kernel: dict) -> tuple[list[str], list[str], str | None]:
    out = kernel.get("output") or {}
    blades = list(out.get("blades", []))
    fields = list(out.get("fields") or blades)
    missing = [b for b in blades if b not in fields]
    if missing:
        raise VerifyError(f"kernel {kernel.get('name')}: output blades {missing} are not in "
                          f"output.fields {fields}")
    return blades, fields, out.get("kind")


# ---------------------------------------------------------------------------------------
# the expression: which inputs does it divide by?
# ---------------------------------------------------------------------------------------
_DIVIDE_ALL = {"inverse", "normalize", "log", "sqrt"}
_DIVIDE_FIRST = {"sandwich", "reflect"}
_DIVIDE_SECOND = {"div", "proj", "rej"}


def divided_inputs(expr: str, names: list[str]) -> set[str]:
    """Inputs the expression divides by (inverse, sandwich versor, normalize, ...).

    Zero and ideal samples are not drawn for them.  An expression that Python's ``ast``
    cannot read counts as dividing by every input (conservative)."""
    try:
        tree = ast.parse(expr.strip(), mode="eval")
    except SyntaxError:
        return set(names)

    def names_in(node: ast.AST) -> set[str]:
        return {n.id for n in ast.walk(node) if isinstance(n, ast.Name)}

    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.BinOp):
            if isinstance(node.op, ast.Div):
                out |= names_in(node.right)
            elif isinstance(node.op, ast.RShift):
                out |= names_in(node.left)
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            fn, args = node.func.id, node.args
            if fn in _DIVIDE_ALL:
                for a in args:
                    out |= names_in(a)
            elif fn in _DIVIDE_FIRST and args:
                out |= names_in(args[0])
            elif fn in _DIVIDE_SECOND and len(args) > 1:
                out |= names_in(args[1])
    return out & set(names)


# ---------------------------------------------------------------------------------------
# reference evaluator access
# ---------------------------------------------------------------------------------------
def _load_reference():
    from pgagen.reference import evaluator as reference  # noqa: PLC0415  (written separately; import lazily)

    return reference


_REF_PARAMS: dict = {}  # evaluate_named -> the names of its parameters


def _ref_params(fn) -> frozenset:
    try:
        return _REF_PARAMS[fn]
    except (KeyError, TypeError):
        pass
    try:
        params = frozenset(inspect.signature(fn).parameters)
    except (TypeError, ValueError):
        params = frozenset()
    try:
        _REF_PARAMS[fn] = params
    except TypeError:
        pass
    return params


def _ref_eval(ref, expr: str, alg: AlgebraInfo, inputs: dict, out_blades: list[str],
              n: int) -> np.ndarray:
    fn = ref.evaluate_named
    kwargs = {}
    params = _ref_params(fn)
    if "profile" in params and alg.profile:
        kwargs["profile"] = alg.profile
    if "degenerate" in params and alg.degenerate:
        kwargs["degenerate"] = alg.degenerate
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        res = fn(expr, alg.dim, inputs, list(out_blades), **kwargs)
    res = np.asarray(res, dtype=float)
    if res.ndim == 1:
        res = res[:, None]
    return np.array(np.broadcast_to(res, (len(out_blades), n)))


# ---------------------------------------------------------------------------------------
# random inputs
# ---------------------------------------------------------------------------------------
_VERSOR_EVEN = {"motor", "even"}
_BLADE_KINDS = {"point", "vector", "plane", "hyperplane", "line", "bivector", "direction"}


def _hard_modes(inp: _Input, divided: set[str], d: int) -> list[str]:
    kind = inp.kind or ""
    if "normalized" in inp.assumptions:
        if kind in _VERSOR_EVEN:
            return ["zero", "ideal"]  # identity motor, pure translation
        if kind in ("rotor", "translator"):
            return ["zero"]  # identity
        return []
    if "unit" in inp.assumptions:
        return []
    if inp.name in divided:
        return []
    modes = ["zero"]
    blade_like = kind in _BLADE_KINDS or kind.startswith("grade")
    if blade_like and any(_is_ideal(b) for b in inp.fields) \
            and any(not _is_ideal(b) for b in inp.fields):
        modes.append("ideal")
    return modes


def _case_plan(kernel: dict, inputs: list[_Input], alg: AlgebraInfo, n: int):
    """Per sample: (label, {input name: mode}); mode in random/zero/ideal/large/tiny."""
    divided = divided_inputs(kernel.get("expr", ""), [i.name for i in inputs])
    hard = []
    for inp in inputs:
        for mode in _hard_modes(inp, divided, alg.dim):
            label = {"zero": "zero", "ideal": "ideal"}[mode]
            versor = inp.kind in _VERSOR_EVEN or inp.kind in ("rotor", "translator")
            if mode == "zero" and versor and "normalized" in inp.assumptions:
                label = "identity"
            if mode == "ideal" and inp.kind in _VERSOR_EVEN and "normalized" in inp.assumptions:
                label = "translation"
            hard.append((f"{label} {inp.name}", {inp.name: mode}))
    if inputs:
        # scalar inputs are parameters (angles, exponents, coordinates): they are scaled
        # only in kernels whose inputs are all scalars, so that exp(t log M) is not
        # judged at t ~ 1e3, where the problem itself is ill-conditioned
        scaled = [i for i in inputs if i.kind != "scalar"] or inputs
        hard.append(("large", {i.name: "large" for i in scaled}))
        hard.append(("tiny", {i.name: "tiny" for i in scaled}))
    plan = hard[:n]
    plan += [("random", {})] * (n - len(plan))
    return plan


def _weight_blades(inp: _Input, alg: AlgebraInfo) -> list[str]:
    """The blades a 'unit' input has fixed at 1: its Euclidean fields the kernel does not
    read, else the Euclidean blade of grade d (a point's weight, eq. 13)."""
    missing = [b for b in inp.fields if b not in inp.blades and not _is_ideal(b)]
    if missing:
        return missing
    return [b for b in inp.fields if _grade(b) == alg.dim and not _is_ideal(b)]


def _euclid_norm(vals: dict, blades: list[str]) -> np.ndarray:
    eu = [b for b in blades if not _is_ideal(b)] or list(blades)
    return np.sqrt(sum(vals[b] ** 2 for b in eu))


def _normal(rng, blades, m, *, euclid_floor=True) -> dict:
    vals = {b: rng.standard_normal(m) for b in blades}
    if euclid_floor:
        # keep the Euclidean part away from 0 so that normalizing stays well conditioned
        eu = [b for b in blades if not _is_ideal(b)]
        if eu:
            nrm = np.sqrt(sum(vals[b] ** 2 for b in eu))
            small = nrm < 0.25
            if np.any(small):
                vals[eu[0]] = np.where(small, np.sign(vals[eu[0]] + 1e-300) * 0.5 + vals[eu[0]],
                                       vals[eu[0]])
    return vals


def _scale_ideal(vals: dict, mode: str) -> None:
    f = {"large": LARGE, "tiny": TINY}.get(mode)
    if f is None:
        return
    for b in vals:
        if _is_ideal(b):
            vals[b] = vals[b] * f


def _sample_one(inp: _Input, alg: AlgebraInfo, mode: str, m: int, rng, ref,
                divided: bool = False) -> dict:
    """m samples of one input (full struct fields) in one mode.  A general input the
    expression divides by keeps its Euclidean part away from 0 (well conditioned)."""
    kind = inp.kind or "multivector"
    fields = inp.fields
    d = alg.dim
    zeros = {b: np.zeros(m) for b in fields}

    if "unit" in inp.assumptions:
        weight = _weight_blades(inp, alg)
        if weight:
            vals = _normal(rng, fields, m, euclid_floor=False)
            _scale_ideal(vals, mode)
            for b in weight:
                vals[b] = np.ones(m)
            return vals

    if "normalized" in inp.assumptions or "unit" in inp.assumptions:
        if kind in _VERSOR_EVEN or kind in ("rotor", "translator"):
            biv = alg.blades_of_grade(alg.generator_grade)
            if kind == "rotor":
                biv = [b for b in biv if not _is_ideal(b)]
            elif kind == "translator":
                biv = [b for b in biv if _is_ideal(b)]
            B = {b: rng.standard_normal(m) for b in biv}
            if mode == "zero":
                B = {b: np.zeros(m) for b in biv}
            elif mode == "ideal":
                B = {b: (v if _is_ideal(b) else np.zeros(m)) for b, v in B.items()}
            elif mode == "tiny":
                B = {b: v * TINY for b, v in B.items()}
            else:
                _scale_ideal(B, mode)
            out = _ref_eval(ref, "exp(B)", alg, {"B": B}, fields, m)
            return {b: out[i] for i, b in enumerate(fields)}
        if kind in ("odd", "flector"):
            vec = alg.blades_of_grade(1)
            p = _normal(rng, vec, m)
            nrm = _euclid_norm(p, vec)
            p = {b: v / nrm for b, v in p.items()}
            B = {b: rng.standard_normal(m) for b in alg.blades_of_grade(2)}
            _scale_ideal(p, mode)
            _scale_ideal(B, mode)
            out = _ref_eval(ref, "p * exp(B)", alg, {"p": p, "B": B}, fields, m)
            return {b: out[i] for i, b in enumerate(fields)}
        if kind == "point" or kind.startswith("grade") and int(kind[5:] or -1) == d \
                and any(_grade(b) == d and not _is_ideal(b) for b in fields):
            vals = _normal(rng, fields, m, euclid_floor=False)
            _scale_ideal(vals, mode)
            for b in fields:
                if not _is_ideal(b):
                    vals[b] = np.ones(m)
            return vals
        if kind == "scalar":
            v = _normal(rng, fields, m, euclid_floor=False)
            return {b: np.where(x < 0, -1.0, 1.0) for b, x in v.items()}
        if kind == "line" and d >= 3:
            vec = alg.blades_of_grade(1)
            names = [f"v{i}" for i in range(d - 1)]
            vs = {nm: _normal(rng, vec, m) for nm in names}
            out = _ref_eval(ref, " ^ ".join(names), alg, vs, fields, m)
            vals = {b: out[i] for i, b in enumerate(fields)}
        else:
            vals = _normal(rng, fields, m)
        nrm = _euclid_norm(vals, fields)
        vals = {b: v / nrm for b, v in vals.items()}
        _scale_ideal(vals, mode)
        return vals

    # general element
    if mode == "zero":
        return zeros
    vals = _normal(rng, fields, m, euclid_floor=divided)
    if mode == "ideal":
        for b in fields:
            if not _is_ideal(b):
                vals[b] = np.zeros(m)
    elif mode == "large":
        vals = {b: v * LARGE for b, v in vals.items()}
    elif mode == "tiny":
        vals = {b: v * TINY for b, v in vals.items()}
    return vals


def sample_inputs(manifest_kernel: dict, algebra_info, n: int, rng, *,
                  return_labels: bool = False, reference=None, kinds: dict | None = None):
    """Random inputs of one kernel: ``{input name: {blade: array of n}}`` over each input's
    struct *fields* (a superset of the blades it reads; a 'unit' weight is 1.0).

    General kinds get standard normal coefficients; "normalized" motors/rotors/translators
    are exp of a random (full / Euclidean / ideal) bivector through the reference's exp,
    flectors a unit plane times such a motor, points get weight 1, planes/lines are divided
    by their Euclidean norm (3D lines are meets of planes); "unit" inputs get weight 1.
    Hard cases come first (see the module docstring).  With ``return_labels`` also returns
    one label per sample."""
    alg = AlgebraInfo.from_manifest(algebra_info)
    token = _IDEAL.set(alg.ideal)
    try:
        return _sample_inputs(manifest_kernel, alg, n, rng, return_labels, reference, kinds)
    finally:
        _IDEAL.reset(token)


def _sample_inputs(manifest_kernel, alg, n, rng, return_labels, reference, kinds):
    ref = reference if reference is not None else _load_reference()
    inputs = _inputs_of(manifest_kernel, kinds)
    plan = _case_plan(manifest_kernel, inputs, alg, n)
    divided = divided_inputs(manifest_kernel.get("expr", ""), [i.name for i in inputs])
    values: dict[str, dict[str, np.ndarray]] = {}
    for inp in inputs:
        modes = [modes_.get(inp.name, "random") for _, modes_ in plan]
        vals = {b: np.zeros(n) for b in inp.fields}
        for mode in dict.fromkeys(modes):
            idx = np.array([i for i, x in enumerate(modes) if x == mode])
            part = _sample_one(inp, alg, mode, len(idx), rng, ref, inp.name in divided)
            for b in inp.fields:
                vals[b][idx] = np.asarray(part[b], dtype=float)
        values[inp.name] = vals
    if return_labels:
        return values, [label for label, _ in plan]
    return values


# ---------------------------------------------------------------------------------------
# per-kernel state
# ---------------------------------------------------------------------------------------
@dataclass(eq=False)
class _Kernel:
    index: int
    name: str
    expr: str
    raw: dict
    inputs: list[_Input]
    out_blades: list[str]
    out_fields: list[str]
    n: int = 0
    labels: list[str] = field(default_factory=list)
    values: dict = field(default_factory=dict)
    want: dict = field(default_factory=dict)       # precision -> (len(basis), n)
    valid: dict = field(default_factory=dict)      # precision -> bool (n,)
    ref_error: str | None = None
    batch: "_Batch | None" = None

    @property
    def in_stride(self) -> int:
        return sum(len(i.fields) for i in self.inputs)

    def packed_inputs(self) -> np.ndarray:
        """(n, in_stride) float64: per sample every input's fields in order."""
        cols = [self.values[i.name][b] for i in self.inputs for b in i.fields]
        if not cols:
            return np.zeros((self.n, 0))
        return np.stack(cols, axis=1)


@dataclass(eq=False)
class _Batch:
    """A manifest "batch" entry: the batch form of the kernel of the same name, checked on
    that kernel's samples and reference results (rows named ``<kernel>_batch``)."""

    raw: dict
    setup: list[int]        # indices into kernel.inputs, in setup_inputs order
    element: list[int]      # indices into kernel.inputs, in element_inputs order

    def sym(self, lang: str) -> dict | None:
        return (self.raw.get("symbols") or {}).get(lang)


def _attach_batches(manifest: dict, kernels: list[_Kernel]) -> list[VerifyRow]:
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
        k.batch = _Batch(raw, [names.index(n) for n in setup],
                         [names.index(n) for n in element])
    return bad


def _batch_row(row: VerifyRow, k: _Kernel) -> VerifyRow:
    return row._replace(kernel=f"{k.name}_batch")


def _batch_inputs(k: _Kernel, which: list[int], dtype) -> np.ndarray:
    """(sum of fields, n) -> contiguous blocks: input a's (n, fields) array after another."""
    blocks = [np.stack([k.values[k.inputs[a].name][b] for b in k.inputs[a].fields], axis=1)
              for a in which]
    return np.ascontiguousarray(np.concatenate([b.ravel() for b in blocks]), dtype=dtype)


def _prepare(kernels: list[_Kernel], alg: AlgebraInfo, samples: int, seed: int,
             precisions: set[str], kinds: dict | None, clock: _Clock | None = None) -> None:
    clock = clock or _Clock()
    try:
        ref = _load_reference()
    except Exception as exc:  # noqa: BLE001
        for k in kernels:
            k.ref_error = f"reference evaluator pgagen.reference.evaluator unavailable: {exc}"
        return
    for k in kernels:
        rng = np.random.default_rng([seed, zlib.crc32(k.name.encode())])
        n = samples if k.inputs else 1
        try:
            with clock("sampling"):
                k.values, k.labels = sample_inputs(k.raw, alg, n, rng, return_labels=True,
                                                   reference=ref, kinds=kinds)
        except Exception as exc:  # noqa: BLE001
            k.ref_error = f"cannot sample inputs: {type(exc).__name__}: {exc}"
            continue
        k.n = n
        with clock("reference"):
            # one call per kernel: the samples, then (for float code) the same samples
            # rounded to float; shared by every language of that precision
            precs = sorted(precisions)
            blocks = [k.values if prec == "double" else
                      {nm: {b: v.astype(np.float32).astype(np.float64) for b, v in d.items()}
                       for nm, d in k.values.items()} for prec in precs]
            vals = {nm: {b: np.concatenate([blk[nm][b] for blk in blocks]) for b in d}
                    for nm, d in k.values.items()}
            want, valid, err = _reference_batch(ref, k, alg, vals, n * len(precs))
            for i, prec in enumerate(precs):
                k.want[prec] = want[:, i * n:(i + 1) * n]
                k.valid[prec] = valid[i * n:(i + 1) * n]
                if err and not k.valid[prec].any():
                    k.ref_error = f"reference evaluator failed: {err}"


def _reference_batch(ref, k: _Kernel, alg: AlgebraInfo, vals: dict, m: int):
    """The reference on ``m`` samples (every basis blade); if it raises, sample by sample."""
    basis = alg.basis
    err = None
    try:
        want = _ref_eval(ref, k.expr, alg, vals, basis, m)
    except Exception as exc:  # noqa: BLE001 - per sample, to skip only the bad ones
        err = f"{type(exc).__name__}: {exc}"
        want = np.full((len(basis), m), np.nan)
        for j in range(m):
            one = {nm: {b: v[j:j + 1] for b, v in d.items()} for nm, d in vals.items()}
            try:
                want[:, j] = _ref_eval(ref, k.expr, alg, one, basis, 1)[:, 0]
            except Exception:  # noqa: BLE001
                pass
    valid = np.all(np.isfinite(want), axis=0)
    return want, valid, err


# ---------------------------------------------------------------------------------------
# comparison
# ---------------------------------------------------------------------------------------
def _compare(k: _Kernel, lang: str, prec: str, got_fields: np.ndarray, fields: list[str],
             alg: AlgebraInfo, extra_note: str = "", labels: list[str] | None = None,
             sample_index: np.ndarray | None = None) -> VerifyRow:
    """got_fields: (len(fields), m) values of the emitted code; sample_index maps its columns
    to samples (default: 0..n-1)."""
    rtol, atol = TOLERANCES[prec]
    want_all = k.want[prec]
    valid_all = k.valid[prec]
    if sample_index is None:
        sample_index = np.arange(k.n)
    labels = labels or [k.labels[j] for j in sample_index]
    got = np.zeros((len(alg.basis), len(sample_index)))
    for i, b in enumerate(fields):
        got[alg.basis.index(b)] = got_fields[i]
    want = want_all[:, sample_index]
    valid = valid_all[sample_index]
    n_skip = int((~valid_all).sum())
    if not valid.any():
        return VerifyRow(k.name, lang, math.nan, math.nan, False,
                         f"all {k.n} samples skipped (reference nan/inf or error)")
    g, w = got[:, valid], want[:, valid]
    cols = np.nonzero(valid)[0]
    scale = np.maximum(1.0, np.max(np.abs(w), axis=0))
    err = np.abs(g - w)
    err = np.where(np.isnan(err), np.inf, err)
    tol = atol + rtol * scale
    max_abs = float(err.max())
    max_rel = float((err / scale).max())
    ratio = err / tol
    if np.all(err <= tol):
        msg = f"{k.n} samples" + (f", {n_skip} skipped" if n_skip else "")
        if extra_note:
            msg += f"; {extra_note}"
        return VerifyRow(k.name, lang, max_abs, max_rel, True, msg)
    bi, cj = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
    blade = alg.basis[bi]
    j = cols[cj]
    where = "" if blade in fields else " (not in the emitted output)"
    bad_cols = np.any(err > tol, axis=0)
    nbad = len(set(sample_index[cols[bad_cols]].tolist()))
    ntot = len(set(sample_index[cols].tolist()))
    msg = (f"{nbad}/{ntot} samples off; worst: sample {int(sample_index[j])} "
           f"({labels[j]}), blade {blade}{where}: got {g[bi, cj]:.9g}, want {w[bi, cj]:.9g}")
    return VerifyRow(k.name, lang, max_abs, max_rel, False, msg)


def _fail(k: _Kernel, lang: str, message: str) -> VerifyRow:
    return VerifyRow(k.name, lang, math.nan, math.nan, False, message)


def _first_lines(text: str, n: int = 3) -> str:
    lines = [ln.strip() for ln in text.strip().splitlines() if ln.strip()]
    errs = [ln for ln in lines if "error" in ln.lower()] or lines
    out = " | ".join(errs[:n])
    return out if len(out) < 600 else out[:600] + "..."


class _Clock:
    """Seconds spent per phase, summed over calls.  Phases that run in worker threads
    (the toolchains) overlap with each other and with the main thread."""

    def __init__(self):
        self.phases: dict[str, float] = {}
        self._lock = threading.Lock()

    def add(self, phase: str, seconds: float) -> None:
        with self._lock:
            self.phases[phase] = self.phases.get(phase, 0.0) + seconds

    @contextlib.contextmanager
    def __call__(self, phase: str):
        start = time.perf_counter()
        try:
            yield
        finally:
            self.add(phase, time.perf_counter() - start)


def _run(cmd: list[str], cwd: str | None = None, stdin: str | None = None,
         clock: _Clock | None = None):
    start = time.perf_counter()
    try:
        return subprocess.run(cmd, cwd=cwd, input=stdin, capture_output=True, text=True,
                              timeout=TOOL_TIMEOUT)
    finally:
        if clock is not None:
            clock.add(Path(cmd[0]).name, time.perf_counter() - start)


_NOT_BUILT = object()


def _build_attributed(kernels: list[_Kernel], build: Callable[[list[_Kernel], bool], str | None],
                      first_error: Any = _NOT_BUILT):
    """Build all kernels; if that fails, find which kernels break it (syntax-only builds).
    ``first_error``: the result of ``build(kernels, False)`` where already known.

    Returns (good kernels, {kernel name: error}, error of the whole build or None)."""
    err = build(kernels, False) if first_error is _NOT_BUILT else first_error
    if err is None:
        return kernels, {}, None
    bad, good = {}, []
    for k in kernels:
        e = build([k], True)
        if e is None:
            good.append(k)
        else:
            bad[k.name] = e
    if good and build(good, False) is None:
        return good, bad, None
    return [], bad, err


@dataclass
class _Built:
    """What a language's build stage leaves for its run: the failing kernels' rows, the
    kernels whose code built, and the artefact (shared library path, GLSL library text)."""

    rows: dict
    good: list
    artefact: Any = None
    notes: list = field(default_factory=list)


def _done(built: _Built) -> Callable[[], _Built]:
    return lambda: built


def _usable(kernels: list[_Kernel], sym_key: str, label: str, lang: str, extra=None):
    """Kernels whose manifest symbol for ``sym_key`` is complete; rows for the others."""
    rows: dict[str, VerifyRow] = {}
    usable = []
    for k in kernels:
        sym = k.raw.get("symbols", {}).get(sym_key)
        if not sym or not all(x in sym for x in ("function", "input_types", "output_type")):
            rows[k.name] = _fail(k, lang, f"no {label} symbol in the manifest")
        elif len(sym["input_types"]) != len(k.inputs):
            rows[k.name] = _fail(k, lang, f"{label} input_types do not match the inputs")
        elif extra is not None and (msg := extra(k, sym)):
            rows[k.name] = _fail(k, lang, msg)
        else:
            usable.append(k)
    return rows, usable


def _attributed_rows(rows: dict, usable: list[_Kernel], lang: str, attributed, prefix: str = "",
                     default: str = "wrapper does not build") -> list[_Kernel]:
    good, bad, whole = attributed
    good_names = {k.name for k in good}
    for k in usable:
        if k.name in bad:
            rows[k.name] = _fail(k, lang, prefix + bad[k.name])
        elif k.name not in good_names:
            rows[k.name] = _fail(k, lang, prefix + str(whole or default))
    return good


# ---------------------------------------------------------------------------------------
# C
# ---------------------------------------------------------------------------------------
def _c_source(kernels: list[_Kernel], alg: AlgebraInfo, headers: list[str], ctype: str) -> str:
    lines = ["#include <stddef.h>"]
    lines += [f'#include "{h}"' for h in headers]
    lines.append("")
    for k in kernels:
        sym = k.raw["symbols"]["c"]
        types = list(sym["input_types"])
        fn = sym["function"]
        otype = sym["output_type"]
        ki = k.index
        lines.append(f"void pgv_layout_{ki}(size_t *o);")
        lines.append(f"void pgv_layout_{ki}(size_t *o) {{")
        pos = 0
        for t, inp in zip(types, k.inputs):
            lines.append(f"    o[{pos}] = sizeof({t});")
            pos += 1
            for b in inp.fields:
                lines.append(f"    o[{pos}] = offsetof({t}, {alg.field(b)});")
                pos += 1
        lines.append(f"    o[{pos}] = sizeof({otype});")
        pos += 1
        for b in k.out_fields:
            lines.append(f"    o[{pos}] = offsetof({otype}, {alg.field(b)});")
            pos += 1
        lines.append("}")
        lines.append(f"void pgv_kernel_{ki}(const {ctype} *in, {ctype} *out, size_t n);")
        lines.append(f"void pgv_kernel_{ki}(const {ctype} *in, {ctype} *out, size_t n) {{")
        lines.append("    size_t i;")
        lines.append("    for (i = 0; i < n; ++i) {")
        lines.append(f"        const {ctype} *p = in + i * {max(k.in_stride, 1)};")
        lines.append(f"        {ctype} *q = out + i * {len(k.out_fields)};")
        lines.append(f"        {otype} r;")
        col = 0
        for a, (t, inp) in enumerate(zip(types, k.inputs)):
            lines.append(f"        {t} a{a};")
            for b in inp.fields:
                lines.append(f"        a{a}.{alg.field(b)} = p[{col}];")
                col += 1
        if not k.inputs:
            lines.append("        (void)p;")
        args = ", ".join(f"a{a}" for a in range(len(k.inputs)))
        lines.append(f"        r = {fn}({args});")
        for j, b in enumerate(k.out_fields):
            lines.append(f"        q[{j}] = r.{alg.field(b)};")
        lines.append("    }")
        lines.append("}")
        lines.append("")
        if _batch_sym(k, "c", _BATCH_KEYS["c"]):
            lines += _c_batch_source(k, alg, types, otype, ctype)
    return "\n".join(lines) + "\n"


_BATCH_KEYS = {"c": ("setup", "batch", "setup_type"), "rust": ("batch",),
               "python": ("batch",), "glsl": ("file",)}


def _batch_sym(k: _Kernel, lang: str, keys) -> dict | None:
    sym = k.batch.sym(lang) if k.batch else None
    return sym if sym and all(x in sym for x in keys) else None


def _input_cols(k: _Kernel) -> list[int]:
    cols, c = [], 0
    for inp in k.inputs:
        cols.append(c)
        c += len(inp.fields)
    return cols


def _c_batch_source(k: _Kernel, alg: AlgebraInfo, types: list[str], otype: str,
                    ctype: str) -> list[str]:
    """pgv_batch_<i>: per sample i, <k>_batch(setup of sample i, all n elements) into tmp,
    keeping output i; pgv_setup_<i>: the setup struct's fields per sample."""
    sym, bt, ki = k.batch.sym("c"), k.batch, k.index
    cols = _input_cols(k)
    stride, nout = max(k.in_stride, 1), len(k.out_fields)
    fields = list(bt.raw.get("setup_fields") or [])

    def setup_args(indent: str) -> list[str]:
        out = [f"{indent}const {ctype} *p = in + i * {stride};"]
        for a in bt.setup:
            out.append(f"{indent}{types[a]} a{a};")
            for j, b in enumerate(k.inputs[a].fields):
                out.append(f"{indent}a{a}.{alg.field(b)} = p[{cols[a] + j}];")
        return out

    sargs = [f"a{a}" for a in bt.setup]
    eargs, off = [], 0
    for a in bt.element:
        eargs.append(f"(const {types[a]} *)(el + n * {off})")
        off += len(k.inputs[a].fields)
    lines = [f"void pgv_batch_{ki}(const {ctype} *in, const {ctype} *el, {ctype} *tmp, "
             f"{ctype} *out, size_t n);",
             f"void pgv_batch_{ki}(const {ctype} *in, const {ctype} *el, {ctype} *tmp, "
             f"{ctype} *out, size_t n) {{",
             "    size_t i, j;",
             "    for (i = 0; i < n; ++i) {"]
    lines += setup_args("        ")
    lines.append(f"        {sym['batch']}({', '.join(sargs + eargs)}, ({otype} *)tmp, n);")
    lines.append(f"        for (j = 0; j < {nout}; ++j) out[i * {nout} + j] = "
                 f"tmp[i * {nout} + j];")
    lines += ["    }", "}",
              f"void pgv_setup_{ki}(const {ctype} *in, {ctype} *out, size_t n);",
              f"void pgv_setup_{ki}(const {ctype} *in, {ctype} *out, size_t n) {{",
              "    size_t i;", "    for (i = 0; i < n; ++i) {"]
    lines += setup_args("        ")
    lines.append(f"        {sym['setup_type']} s = {sym['setup']}({', '.join(sargs)});")
    lines += [f"        out[i * {max(len(fields), 1)} + {j}] = s.{f};"
              for j, f in enumerate(fields)]
    if not fields:
        lines.append("        (void)s;")
    lines += ["    }", "}", ""]
    return lines


def _layout_len(k: _Kernel) -> int:
    return sum(1 + len(i.fields) for i in k.inputs) + 1 + len(k.out_fields)


def _check_layout(k: _Kernel, offsets: list[int], types: list[str], otype: str,
                  size: int, lang: str) -> str | None:
    pos = 0
    for t, fields in list(zip(types, [i.fields for i in k.inputs])) + [(otype, k.out_fields)]:
        sz = offsets[pos]
        offs = offsets[pos + 1:pos + 1 + len(fields)]
        pos += 1 + len(fields)
        if sz != size * len(fields) or offs != [size * j for j in range(len(fields))]:
            return (f"{lang} struct {t} is not an array of its {len(fields)} fields in manifest "
                    f"order (size {sz}, offsets {offs})")
    return None


def _start_c(pool, folder: Path, manifest: dict, kernels: list[_Kernel], alg: AlgebraInfo,
             tmp: Path, clock: _Clock) -> Callable[[], _Built]:
    """Start the C builds (the header alone, the wrapper library) in ``pool``; returns the
    function that waits for them."""
    lang = "c"
    ctype = "float" if _precision(manifest) == "float" else "double"
    gcc = shutil.which("gcc")
    if gcc is None:
        return _done(_Built({k.name: _fail(k, lang, "toolchain missing: gcc not found")
                             for k in kernels}, []))
    rows, usable = _usable(kernels, "c", "C", lang)
    headers = list(dict.fromkeys(
        [manifest["files"]["c"]] + [k.raw["symbols"]["c"].get("header") or manifest["files"]["c"]
                                    for k in usable]))
    for h in headers:
        if not (folder / h).is_file():
            msg = f"C header {h} missing"
            return _done(_Built({k.name: rows.get(k.name) or _fail(k, lang, msg)
                                 for k in kernels}, []))
    # 1. the header alone, strict flags
    check = tmp / "c_check.c"
    check.write_text("".join(f'#include "{h}"\n' for h in headers)
                     + "int pgv_dummy(void);\nint pgv_dummy(void) { return 0; }\n")
    header_job = pool.submit(_run, [gcc, *C_STRICT_FLAGS, "-fsyntax-only", "-I", str(folder),
                                    str(check)], clock=clock)
    # 2. the wrapper, one shared library (at the same time)
    counter = itertools.count()
    lib = tmp / "libpgv_c.so"

    def command(ks: list[_Kernel], syntax_only: bool) -> list[str]:
        src = tmp / f"c_wrap_{next(counter)}.c"
        src.write_text(_c_source(ks, alg, headers, ctype))
        cmd = [gcc, *C_STRICT_FLAGS, "-O1", "-I", str(folder), str(src)]
        return cmd + (["-fsyntax-only"] if syntax_only
                      else ["-shared", "-fPIC", "-o", str(lib), "-lm"])

    return _start_wrapper(pool, lang, kernels, rows, usable, header_job,
                          "header fails gcc " + " ".join(C_STRICT_FLAGS) + ": ", command, tmp,
                          lib, clock)


def _start_wrapper(pool, lang: str, kernels: list[_Kernel], rows: dict, usable: list[_Kernel],
                   check_job, check_msg: str, command, tmp: Path, lib: Path,
                   clock: _Clock) -> Callable[[], _Built]:
    """Build the wrapper library (``command(kernels, check_only)`` writes its source and
    returns the compiler call) while ``check_job`` checks the emitted file alone; the
    returned function waits for both.  A failing wrapper is narrowed down to the kernels
    that break it, unless the file's own check already explains the failure."""

    def build(ks: list[_Kernel], check_only: bool) -> str | None:
        r = _run(command(ks, check_only), clock=clock)
        if r.returncode == 0:
            return None
        return "wrapper does not compile: " + _first_lines(r.stderr.replace(str(tmp) + os.sep, ""))

    def wrapper_job():
        err = build(usable, False)
        if err is not None and check_job.result().returncode != 0:
            return None  # the file's own error is reported; no attribution needed
        return _build_attributed(usable, build, err)

    wrapper = pool.submit(wrapper_job)

    def finish() -> _Built:
        res = check_job.result()
        if res.returncode != 0:
            msg = check_msg + _first_lines(res.stderr)
            return _Built({k.name: rows.get(k.name) or _fail(k, lang, msg) for k in kernels}, [])
        good = _attributed_rows(rows, usable, lang, wrapper.result())
        return _Built(rows, good, lib)

    return finish


def _run_native(lang: str, label: str, prec: str, built: _Built, runnable: list[_Kernel],
                alg: AlgebraInfo, clock: _Clock) -> dict:
    """Call the built C or Rust wrapper library on the samples of the runnable kernels."""
    rows: dict[str, VerifyRow] = {}
    todo = {id(k) for k in runnable}
    good = [k for k in built.good if id(k) in todo]
    if not good:
        return rows
    with clock(f"{lang} run"):
        lib = ctypes.CDLL(str(built.artefact))
        dtype = np.float32 if prec == "float" else np.float64
        for k in good:
            sym = k.raw["symbols"][lang]
            lay = getattr(lib, f"pgv_layout_{k.index}")
            lay.argtypes = [ctypes.c_void_p]
            lay.restype = None
            buf = (ctypes.c_size_t * _layout_len(k))()
            lay(buf)
            lerr = _check_layout(k, list(buf), list(sym["input_types"]), sym["output_type"],
                                 np.dtype(dtype).itemsize, label)
            got = _call_ctypes(getattr(lib, f"pgv_kernel_{k.index}"), k, dtype)
            row = _compare(k, lang, prec, got, k.out_fields, alg)
            if lerr:
                row = row._replace(ok=False, message=lerr + "; " + row.message)
            rows[k.name] = row
            if _batch_sym(k, lang, _BATCH_KEYS[lang]):
                got = _call_batch(getattr(lib, f"pgv_batch_{k.index}"), k, dtype)
                brow = _batch_row(_compare(k, lang, prec, got, k.out_fields, alg), k)
                if lerr:
                    brow = brow._replace(ok=False, message=lerr + "; " + brow.message)
                rows[brow.kernel] = brow
    return rows


def _call_batch(fn, k: _Kernel, dtype) -> np.ndarray:
    """pgv_batch_<i>(in, elements, tmp, out, n): output i of the batch with sample i's setup
    over all n elements."""
    fn.argtypes = [ctypes.c_void_p] * 4 + [ctypes.c_size_t]
    fn.restype = None
    inp = np.ascontiguousarray(k.packed_inputs(), dtype=dtype)
    el = _batch_inputs(k, k.batch.element, dtype)
    nout = max(len(k.out_fields), 1)
    tmp = np.full((k.n, nout), np.nan, dtype=dtype)
    out = np.full((k.n, nout), np.nan, dtype=dtype)
    fn(inp.ctypes.data, el.ctypes.data, tmp.ctypes.data, out.ctypes.data, k.n)
    return out[:, :len(k.out_fields)].T.astype(np.float64)


def _c_setup_fields(lib_path, k: _Kernel, dtype, rounded: dict) -> np.ndarray:
    """(fields, n) setup struct fields from the C wrapper's pgv_setup_<i>."""
    fn = getattr(ctypes.CDLL(str(lib_path)), f"pgv_setup_{k.index}")
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t]
    fn.restype = None
    cols = [rounded[i.name][b] for i in k.inputs for b in i.fields]
    inp = np.ascontiguousarray(np.stack(cols, axis=1) if cols else np.zeros((k.n, 1)),
                               dtype=dtype)
    nf = len(k.batch.raw.get("setup_fields") or [])
    out = np.full((k.n, max(nf, 1)), np.nan, dtype=dtype)
    fn(inp.ctypes.data, out.ctypes.data, k.n)
    return out[:, :nf].T.astype(np.float64)


def _call_ctypes(fn, k: _Kernel, dtype) -> np.ndarray:
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t]
    fn.restype = None
    inp = np.ascontiguousarray(k.packed_inputs(), dtype=dtype)
    if inp.size == 0:
        inp = np.zeros((k.n, 1), dtype=dtype)
    out = np.full((k.n, max(len(k.out_fields), 1)), np.nan, dtype=dtype)
    fn(inp.ctypes.data, out.ctypes.data, k.n)
    return out[:, :len(k.out_fields)].T.astype(np.float64)


def _variant_precision(variant: str, manifest: dict) -> str:
    if variant in ("c", "rust"):
        return _precision(manifest)
    return "float" if variant in ("glsl", "glsl_es") else "double"


def _precision(manifest: dict) -> str:
    s = str(manifest.get("scalar", "double")).lower()
    return "float" if s in ("float", "f32", "single") else "double"


# ---------------------------------------------------------------------------------------
# Rust
# ---------------------------------------------------------------------------------------
def _rust_str(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _rust_source(kernels: list[_Kernel], alg: AlgebraInfo, path: Path, rtype: str) -> str:
    lines = ["#![allow(non_snake_case, non_camel_case_types, unused, dead_code, "
             "unused_attributes, clippy::all)]",
             f"#[path = {_rust_str(str(path))}]",
             "mod kernels;", ""]
    for k in kernels:
        sym = k.raw["symbols"]["rust"]
        types = [f"kernels::{t}" for t in sym["input_types"]]
        otype = f"kernels::{sym['output_type']}"
        ki = k.index
        lines.append("#[no_mangle]")
        lines.append(f"pub unsafe extern \"C\" fn pgv_layout_{ki}(o: *mut usize) {{")
        lines.append(f"    let o = core::slice::from_raw_parts_mut(o, {_layout_len(k)});")
        pos = 0
        for t, inp in list(zip(types, [i.fields for i in k.inputs])) + [(otype, k.out_fields)]:
            lines.append(f"    o[{pos}] = core::mem::size_of::<{t}>();")
            pos += 1
            for b in inp:
                lines.append(f"    o[{pos}] = core::mem::offset_of!({t}, {alg.field(b)});")
                pos += 1
        lines.append("}")
        stride = max(k.in_stride, 1)
        nout = len(k.out_fields)
        lines.append("#[no_mangle]")
        lines.append(f"pub unsafe extern \"C\" fn pgv_kernel_{ki}(inp: *const {rtype}, "
                     f"out: *mut {rtype}, n: usize) {{")
        lines.append("    for i in 0..n {")
        # raw pointers, not bounds-checked slices: a third less rustc time; the buffers
        # are (n, stride) and (n, max(nout, 1)) arrays allocated by _call_ctypes
        lines.append(f"        let p = inp.add(i * {stride});")
        col = 0
        for a, (t, inp) in enumerate(zip(types, k.inputs)):
            parts = []
            for b in inp.fields:
                parts.append(f"{alg.field(b)}: *p.add({col})")
                col += 1
            lines.append(f"        let a{a} = {t} {{ {', '.join(parts)} }};")
        args = ", ".join(f"a{a}" for a in range(len(k.inputs)))
        lines.append(f"        let r: {otype} = kernels::{sym['function']}({args});")
        lines.append(f"        let q = out.add(i * {nout});")
        for j, b in enumerate(k.out_fields):
            lines.append(f"        *q.add({j}) = r.{alg.field(b)};")
        lines.append("    }")
        lines.append("}")
        lines.append("")
        if _batch_sym(k, "rust", _BATCH_KEYS["rust"]):
            lines += _rust_batch_source(k, alg, types, otype, rtype)
    return "\n".join(lines) + "\n"


def _rust_batch_source(k: _Kernel, alg: AlgebraInfo, types: list[str], otype: str,
                       rtype: str) -> list[str]:
    """pgv_batch_<i>: as the C one, through <k>_batch(setup..., &[Elem], &mut [Out])."""
    sym, bt, ki = k.batch.sym("rust"), k.batch, k.index
    cols = _input_cols(k)
    stride, nout = max(k.in_stride, 1), len(k.out_fields)
    lines = ["#[no_mangle]",
             f"pub unsafe extern \"C\" fn pgv_batch_{ki}(inp: *const {rtype}, el: *const "
             f"{rtype}, tmp: *mut {rtype}, out: *mut {rtype}, n: usize) {{"]
    eargs, off = [], 0
    for a in bt.element:
        lines.append(f"    let e{a}: &[{types[a]}] = core::slice::from_raw_parts("
                     f"el.add(n * {off}) as *const {types[a]}, n);")
        eargs.append(f"e{a}")
        off += len(k.inputs[a].fields)
    lines.append(f"    let t: &mut [{otype}] = core::slice::from_raw_parts_mut("
                 f"tmp as *mut {otype}, n);")
    lines.append("    for i in 0..n {")
    lines.append(f"        let p = inp.add(i * {stride});")
    for a in bt.setup:
        parts = [f"{alg.field(b)}: *p.add({cols[a] + j})"
                 for j, b in enumerate(k.inputs[a].fields)]
        lines.append(f"        let a{a} = {types[a]} {{ {', '.join(parts)} }};")
    args = [f"a{a}" for a in bt.setup] + eargs + ["&mut t[..]"]
    lines.append(f"        kernels::{sym['batch']}({', '.join(args)});")
    lines.append(f"        let q = out.add(i * {nout});")
    for j, b in enumerate(k.out_fields):
        lines.append(f"        *q.add({j}) = t[i].{alg.field(b)};")
    lines += ["    }", "}", ""]
    return lines


def _start_rust(pool, folder: Path, manifest: dict, kernels: list[_Kernel], alg: AlgebraInfo,
                tmp: Path, clock: _Clock) -> Callable[[], _Built]:
    """Start the Rust builds (the file as a crate, the wrapper cdylib) in ``pool``; returns
    the function that waits for them."""
    lang = "rust"
    rtype = "f32" if _precision(manifest) == "float" else "f64"
    rustc = shutil.which("rustc")
    if rustc is None:
        return _done(_Built({k.name: _fail(k, lang, "toolchain missing: rustc not found")
                             for k in kernels}, []))
    path = (folder / manifest["files"]["rust"]).resolve()
    if not path.is_file():
        return _done(_Built({k.name: _fail(k, lang, f"Rust file {manifest['files']['rust']} "
                                                    f"missing") for k in kernels}, []))

    def other_file(k, sym):
        if sym.get("file") and (folder / sym["file"]).resolve() != path:
            return f"Rust symbol file {sym['file']} is not files.rust"
        return None

    rows, usable = _usable(kernels, "rust", "Rust", lang, other_file)
    # 1. the file on its own as a crate
    check_job = pool.submit(_run, [rustc, "--crate-type", "rlib", "--edition", "2021",
                                   "--crate-name", "pgv_check", "-o",
                                   str(tmp / "libpgv_check.rlib"), str(path)], clock=clock)
    # 2. the wrapper cdylib (at the same time)
    counter = itertools.count()
    lib = tmp / "libpgv_rust.so"

    def command(ks: list[_Kernel], check_only: bool) -> list[str]:
        i = next(counter)
        src = tmp / f"rust_wrap_{i}.rs"
        src.write_text(_rust_source(ks, alg, path, rtype))
        if check_only:
            return [rustc, "--crate-type", "rlib", "--edition", "2021", "--crate-name",
                    f"pgv_w{i}", "--emit=metadata", "-o", str(tmp / f"pgv_w{i}.rmeta"), str(src)]
        return [rustc, "--crate-type", "cdylib", "--edition", "2021", "-C", "opt-level=1",
                "--crate-name", "pgv_rust", "-o", str(lib), str(src)]

    return _start_wrapper(pool, lang, kernels, rows, usable, check_job,
                          "does not compile as a crate (rustc --crate-type rlib): ", command,
                          tmp, lib, clock)


# ---------------------------------------------------------------------------------------
# GLSL
# ---------------------------------------------------------------------------------------
_GLSL_VERSION = {"glsl": "#version 430\n", "glsl_double": "#version 430\n",
                 "glsl_es": "#version 310 es\nprecision highp float;\nprecision highp int;\n"}


def _glsl_layout(kernels: list[_Kernel]) -> tuple[int, int]:
    """(input stride, output stride) of the harness buffers: the largest over the kernels."""
    return (max([k.in_stride for k in kernels] + [1]),
            max([len(k.out_fields) for k in kernels] + [1]))


def _glsl_harness(kernels: list[_Kernel], alg: AlgebraInfo, scalar: str) -> str:
    """The compute shader main() that runs every kernel in ``kernels`` in one dispatch.

    Invocation (x, y) evaluates kernel ``kernels[y]`` on its sample x.  Both buffers hold,
    per kernel, ``pgv_n`` rows of a fixed stride (the largest input / output of the kernels).
    The inputs are read and the outputs written once, outside the kernels; each kernel is a
    top-level ``if (pgv_k == y)`` (no else, no switch), so the nesting depth stays 1 however
    many kernels the shader holds (see the module docstring: Mesa llvmpipe)."""
    stride, ostride = _glsl_layout(kernels)
    lines = ["", "// ---- pgagen verify harness ----",
             "layout(local_size_x = 64) in;",
             f"layout(std430, binding = 0) readonly buffer PgvIn {{ {scalar} pgv_in[]; }};",
             f"layout(std430, binding = 1) writeonly buffer PgvOut {{ {scalar} pgv_out[]; }};",
             "uniform int pgv_n;",
             "void main() {",
             "    int pgv_i = int(gl_GlobalInvocationID.x);",
             "    int pgv_k = int(gl_GlobalInvocationID.y);",
             "    if (pgv_i >= pgv_n) return;",
             f"    int pgv_b = (pgv_k * pgv_n + pgv_i) * {stride};",
             f"    {scalar} pgv_x[{stride}];"]
    lines += [f"    pgv_x[{c}] = pgv_in[pgv_b + {c}];" for c in range(stride)]
    lines.append(f"    {scalar} pgv_nan = {scalar}(uintBitsToFloat(0x7fc00000u));")
    lines.append(f"    {scalar} pgv_y[{ostride}];")
    lines += [f"    pgv_y[{q}] = pgv_nan;" for q in range(ostride)]
    for y, k in enumerate(kernels):
        sym = k.raw["symbols"]["glsl"]
        types = list(sym["input_types"])
        otype = sym["output_type"]
        lines.append(f"    if (pgv_k == {y}) {{  // {k.name}")
        col = 0
        for a, (t, inp) in enumerate(zip(types, k.inputs)):
            lines.append(f"        {t} pgv_a{a};")
            for b in inp.fields:
                lines.append(f"        pgv_a{a}.{alg.field(b)} = pgv_x[{col}];")
                col += 1
        args = ", ".join(f"pgv_a{a}" for a in range(len(k.inputs)))
        lines.append(f"        {otype} pgv_r = {sym['function']}({args});")
        for q, b in enumerate(k.out_fields):
            lines.append(f"        pgv_y[{q}] = pgv_r.{alg.field(b)};")
        lines.append("    }")
    lines.append(f"    int pgv_o = (pgv_k * pgv_n + pgv_i) * {ostride};")
    lines += [f"    pgv_out[pgv_o + {q}] = pgv_y[{q}];" for q in range(ostride)]
    lines.append("}")
    return "\n".join(lines) + "\n"


def _glslang(validator: str, source: str, clock: _Clock | None = None) -> str | None:
    r = _run([validator, "--stdin", "-S", "comp"], stdin=source, clock=clock)
    if r.returncode == 0:
        return None
    return _first_lines(r.stdout + "\n" + r.stderr)


class _GL:
    """One moderngl standalone EGL context per verify run (created on first use)."""

    def __init__(self):
        self.ctx = None
        self.error: str | None = None
        self.tried = False

    def get(self):
        if not self.tried:
            self.tried = True
            try:
                import moderngl  # noqa: PLC0415
            except ImportError as exc:
                self.error = f"toolchain missing: moderngl not installed ({exc})"
                return None
            try:
                self.ctx = moderngl.create_context(standalone=True, backend="egl", require=430)
            except Exception as exc:  # noqa: BLE001
                self.error = (f"toolchain missing: no OpenGL 4.3 context from moderngl EGL "
                              f"({type(exc).__name__}: {exc})")
        return self.ctx

    def release(self):
        if self.ctx is not None:
            try:
                self.ctx.release()
            except Exception:  # noqa: BLE001
                pass
            self.ctx = None


def _start_glsl(pool, variant: str, folder: Path, manifest: dict, kernels: list[_Kernel],
                alg: AlgebraInfo, clock: _Clock) -> Callable[[], _Built]:
    """Start glslangValidator on the library alone and on library + harness (all kernels)
    in ``pool``; returns the function that waits for them."""
    scalar = "double" if variant == "glsl_double" else "float"
    rel = manifest["files"][variant]
    path = folder / rel
    if not path.is_file():
        return _done(_Built({k.name: _fail(k, variant, f"GLSL file {rel} missing")
                             for k in kernels}, []))
    library = path.read_text()
    rows, usable = _usable(kernels, "glsl", "GLSL", variant)
    if library.lstrip().startswith("#version"):
        msg = f"{rel} has a #version line"
        return _done(_Built({k.name: rows.get(k.name) or _fail(k, variant, msg)
                             for k in kernels}, []))
    validator = shutil.which("glslangValidator")
    header = _GLSL_VERSION[variant]
    if validator is None:
        return _done(_Built(rows, usable, library,
                            ["toolchain missing: glslangValidator not found"]))
    lib_job = pool.submit(_glslang, validator, header + library, clock)

    def build(ks: list[_Kernel], _syntax_only: bool) -> str | None:
        return _glslang(validator, header + library + _glsl_harness(ks, alg, scalar), clock)

    def harness_job():
        err = build(usable, False)
        if err is not None and lib_job.result():
            return None  # the library's own error is reported; no attribution needed
        return _build_attributed(usable, build, err)

    harness = pool.submit(harness_job)

    def finish() -> _Built:
        err = lib_job.result()
        if err:
            msg = f"library fails glslangValidator ({header.splitlines()[0]}): {err}"
            return _Built({k.name: rows.get(k.name) or _fail(k, variant, msg) for k in kernels},
                          [])
        good = _attributed_rows(rows, usable, variant, harness.result(),
                                "harness fails glslangValidator: ")
        return _Built(rows, good, library)

    return finish


def _run_glsl(variant: str, built: _Built, runnable: list[_Kernel], alg: AlgebraInfo,
              gl: "_GL", clock: _Clock) -> dict:
    """Run the validated harness (every kernel that passed glslangValidator, in one compute
    shader and one dispatch) under moderngl; compare the runnable kernels."""
    rows: dict[str, VerifyRow] = {}
    todo = {id(k) for k in runnable}
    if not any(id(k) in todo for k in built.good):
        return rows
    notes = built.notes
    scalar = prec = "double" if variant == "glsl_double" else "float"
    with clock("GL context"):
        ctx = gl.get()
    if ctx is None:
        for k in built.good:
            rows[k.name] = _fail(k, variant, "; ".join(notes + [gl.error or "no GL context"]))
        return rows
    prefix = "#version 430\n" + ("precision highp float;\n" if variant == "glsl_es" else "")
    dtype = np.float64 if scalar == "double" else np.float32
    got, errors = _gl_dispatch(ctx, prefix + built.artefact, built.good, alg, scalar, dtype,
                               clock)
    for k in built.good:
        if id(k) not in todo:
            continue
        if k.name in errors:
            rows[k.name] = _fail(k, variant, "; ".join(notes + [errors[k.name]]))
            continue
        row = _compare(k, variant, prec, got[k.name], k.out_fields, alg)
        if notes:
            row = row._replace(ok=False, message="; ".join(notes) + "; " + row.message)
        rows[k.name] = row
    return rows


def _gl_dispatch(ctx, prefix: str, kernels: list[_Kernel], alg: AlgebraInfo, scalar: str,
                 dtype, clock: _Clock) -> tuple[dict, dict]:
    """Compile one compute shader holding ``kernels`` and run it once.  If the driver
    rejects it, the two halves are tried, down to single kernels, to name the culprits.

    Returns ({kernel name: (fields, n) outputs}, {kernel name: error})."""
    try:
        with clock("GL compile"):
            shader = ctx.compute_shader(prefix + _glsl_harness(kernels, alg, scalar))
    except Exception as exc:  # noqa: BLE001
        if len(kernels) == 1:
            return {}, {kernels[0].name: f"moderngl compile failed: {_first_lines(str(exc))}"}
        half = len(kernels) // 2
        got, errors = _gl_dispatch(ctx, prefix, kernels[:half], alg, scalar, dtype, clock)
        got2, errors2 = _gl_dispatch(ctx, prefix, kernels[half:], alg, scalar, dtype, clock)
        return {**got, **got2}, {**errors, **errors2}
    try:
        with clock("GL run"):
            return _run_compute(ctx, shader, kernels, dtype), {}
    except Exception as exc:  # noqa: BLE001
        return {}, {k.name: f"GL run failed: {exc}" for k in kernels}
    finally:
        shader.release()


def _run_compute(ctx, shader, kernels: list[_Kernel], dtype) -> dict:
    """One dispatch of the harness: x = sample, y = kernel."""
    stride, ostride = _glsl_layout(kernels)
    n = max([k.n for k in kernels] + [1])
    inp = np.zeros((len(kernels), n, stride), dtype=dtype)
    for y, k in enumerate(kernels):
        if k.n and k.in_stride:
            inp[y, :k.n, :k.in_stride] = k.packed_inputs()
    out = np.full((len(kernels), n, ostride), np.nan, dtype=dtype)
    bin_ = ctx.buffer(inp.tobytes())
    bout = ctx.buffer(out.tobytes())
    try:
        bin_.bind_to_storage_buffer(0)
        bout.bind_to_storage_buffer(1)
        shader["pgv_n"].value = n
        shader.run(group_x=(n + 63) // 64, group_y=len(kernels))
        ctx.finish()
        res = np.frombuffer(bout.read(), dtype=dtype).reshape(len(kernels), n, ostride)
    finally:
        bin_.release()
        bout.release()
    return {k.name: res[y, :k.n, :len(k.out_fields)].T.astype(np.float64)
            for y, k in enumerate(kernels)}


def _python_setup_source(folder: Path, manifest: dict):
    """setup(k, rounded values) -> (fields, n) via the Python module's <k>_setup, or None."""
    rel = (manifest.get("files") or {}).get("python")
    if not rel or not (folder / rel).is_file():
        return None
    state: dict = {}

    def setup(k: _Kernel, vals: dict) -> np.ndarray:
        if "mod" not in state:
            modname = f"_pgagen_verify_{next(_py_counter)}_{Path(rel).stem}"
            try:
                state["mod"] = _import_python(folder / rel, modname)
            finally:
                sys.modules.pop(modname, None)
        sym = k.batch.sym("python") or {}
        fn = getattr(state["mod"], sym.get("setup", ""), None)
        if fn is None:
            raise ValueError(f"{rel} has no setup function {sym.get('setup')!r}")
        args = [tuple(vals[k.inputs[a].name][b] for b in k.inputs[a].blades)
                for a in k.batch.setup]
        with np.errstate(all="ignore"):
            res = tuple(fn(*args))
        return np.stack([np.broadcast_to(np.asarray(r, dtype=np.float64), (k.n,))
                         for r in res]) if res else np.zeros((0, k.n))

    return setup


def _run_glsl_batch(folder: Path, kernels: list[_Kernel], alg: AlgebraInfo, gl: "_GL",
                    setup_source, why_no_setup: str, clock: _Clock) -> dict:
    """Run each batch compute shader (.comp) under moderngl: per sample i, the uniform
    setup struct from sample i's setup inputs (rounded to float) and all n elements in the
    SSBO; output i is compared (float tolerance)."""
    lang = "glsl"
    rows: dict[str, VerifyRow] = {}
    for k in kernels:
        sym = _batch_sym(k, lang, _BATCH_KEYS[lang])
        if not sym or k.ref_error:
            continue
        bname = f"{k.name}_batch"
        path = folder / sym["file"]
        if not path.is_file():
            rows[bname] = _batch_row(_fail(k, lang, f"GLSL batch file {sym['file']} missing"), k)
            continue
        if setup_source is None:
            rows[bname] = _batch_row(_fail(k, lang, why_no_setup), k)
            continue
        with clock("GL context"):
            ctx = gl.get()
        if ctx is None:
            rows[bname] = _batch_row(_fail(k, lang, gl.error or "no GL context"), k)
            continue
        rounded = {nm: {b: v.astype(np.float32).astype(np.float64) for b, v in d.items()}
                   for nm, d in k.values.items()}
        try:
            setup = setup_source(k, rounded)
        except Exception as exc:  # noqa: BLE001
            rows[bname] = _batch_row(_fail(k, lang, f"setup for the uniform failed: "
                                                    f"{type(exc).__name__}: {exc}"), k)
            continue
        fields = list(k.batch.raw.get("setup_fields") or [])
        uni, count = sym.get("setup_uniform", "S"), sym.get("count_uniform", "n")
        try:
            with clock("GL compile"):
                shader = ctx.compute_shader(path.read_text())
        except Exception as exc:  # noqa: BLE001
            rows[bname] = _batch_row(_fail(k, lang, f"moderngl compile of {sym['file']} "
                                                    f"failed: {_first_lines(str(exc))}"), k)
            continue
        try:
            with clock("GL run"):
                got = _run_batch_compute(ctx, shader, k, setup, fields, uni, count, sym)
            rows[bname] = _batch_row(_compare(k, lang, "float", got, k.out_fields, alg), k)
        except Exception as exc:  # noqa: BLE001
            rows[bname] = _batch_row(_fail(k, lang, f"GL run failed: {type(exc).__name__}: "
                                                    f"{exc}"), k)
        finally:
            shader.release()
    return rows


def _run_batch_compute(ctx, shader, k: _Kernel, setup: np.ndarray, fields: list[str],
                       uni: str, count: str, sym: dict) -> np.ndarray:
    n = k.n
    cols = [k.values[k.inputs[a].name][b] for a in k.batch.element for b in k.inputs[a].fields]
    elems = np.ascontiguousarray(np.stack(cols, axis=1), dtype=np.float32)
    width = max(len(k.out_fields), 1)
    members = {}
    for f in fields:
        try:
            members[f] = shader[f"{uni}.{f}"]
        except KeyError:
            pass  # optimized out by the driver: unused
    bin_ = ctx.buffer(elems.tobytes())
    bout = ctx.buffer(np.full((n, width), np.nan, dtype=np.float32).tobytes())
    got = np.full((len(k.out_fields), n), np.nan)
    try:
        bin_.bind_to_storage_buffer(int(sym.get("in_binding", 0)))
        bout.bind_to_storage_buffer(int(sym.get("out_binding", 1)))
        shader[count].value = n
        groups = (n + 63) // 64
        for i in range(n):
            for j, f in enumerate(fields):
                if f in members:
                    members[f].value = float(setup[j, i])
            shader.run(group_x=groups)
            res = np.frombuffer(bout.read(), dtype=np.float32).reshape(n, width)
            got[:, i] = res[i, :len(k.out_fields)]
    finally:
        bin_.release()
        bout.release()
    return got


# ---------------------------------------------------------------------------------------
# Python
# ---------------------------------------------------------------------------------------
_py_counter = itertools.count()


def _harness_python(folder: Path, manifest: dict, kernels: list[_Kernel],
                    alg: AlgebraInfo) -> list[VerifyRow]:
    lang = "python"
    rel = manifest["files"]["python"]
    path = folder / rel
    if not path.is_file():
        return [_fail(k, lang, f"Python module {rel} missing") for k in kernels]
    modname = f"_pgagen_verify_{next(_py_counter)}_{Path(rel).stem}"
    try:
        mod = _import_python(path, modname)
    except Exception as exc:  # noqa: BLE001
        sys.modules.pop(modname, None)
        return [_fail(k, lang, f"cannot import {rel}: {type(exc).__name__}: {exc}")
                for k in kernels]
    rows = []
    try:
        for k in kernels:
            sym = k.raw.get("symbols", {}).get("python")
            if not sym or "function" not in sym:
                rows.append(_fail(k, lang, "no Python symbol in the manifest"))
                continue
            if sym.get("module") and sym["module"] != Path(rel).stem:
                rows.append(_fail(k, lang, f"module {sym['module']} is not {rel}"))
                continue
            fn = getattr(mod, sym["function"], None)
            if fn is None:
                rows.append(_fail(k, lang, f"{rel} has no function {sym['function']}"))
                continue
            rows.append(_python_kernel(k, fn, alg))
            bsym = _batch_sym(k, lang, _BATCH_KEYS[lang])
            if bsym:
                bfn = getattr(mod, bsym["batch"], None)
                if bfn is None:
                    rows.append(_batch_row(_fail(k, lang, f"{rel} has no function "
                                                          f"{bsym['batch']}"), k))
                    continue
                order = k.batch.setup + k.batch.element

                def batch_call(*args, _fn=bfn, _order=order):
                    return _fn(*[args[a] for a in _order])

                rows.append(_batch_row(_python_kernel(k, batch_call, alg), k))
    finally:
        sys.modules.pop(modname, None)
    return rows


def _import_python(path: Path, modname: str):
    spec = importlib.util.spec_from_file_location(modname, path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[modname] = mod
    spec.loader.exec_module(mod)
    return mod


def _python_kernel(k: _Kernel, fn, alg: AlgebraInfo) -> VerifyRow:
    lang = "python"
    nb = len(k.out_blades)

    def call(args, m):
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = fn(*args)
        res = tuple(res)
        if len(res) != nb:
            raise ValueError(f"returned {len(res)} values, output.blades has {nb}")
        return np.stack([np.broadcast_to(np.asarray(r, dtype=np.float64), (m,)) for r in res]) \
            if nb else np.zeros((0, m))

    try:
        args = [tuple(k.values[i.name][b] for b in i.blades) for i in k.inputs]
        got = call(args, k.n)
    except Exception as exc:  # noqa: BLE001
        return _fail(k, lang, f"call with numpy arrays failed: {type(exc).__name__}: {exc}")
    m = min(PYTHON_SCALAR_CALLS, k.n)
    sc = np.zeros((nb, m))
    for j in range(m):
        try:
            args = [tuple(float(k.values[i.name][b][j]) for b in i.blades) for i in k.inputs]
            sc[:, j] = call(args, 1)[:, 0]
        except Exception as exc:  # noqa: BLE001
            return _fail(k, lang, f"call with floats failed: {type(exc).__name__}: {exc}")
    got_all = np.concatenate([got, sc], axis=1)
    index = np.concatenate([np.arange(k.n), np.arange(m)])
    labels = k.labels + [f"{lab}, float call" for lab in k.labels[:m]]
    return _compare(k, lang, "double", got_all, k.out_blades, alg, labels=labels,
                    sample_index=index)


# ---------------------------------------------------------------------------------------
# the driver
# ---------------------------------------------------------------------------------------
def _parse_langs(langs) -> list[str] | None:
    if langs is None:
        return None
    if isinstance(langs, str):
        langs = [langs]
    out = []
    for item in langs:
        for x in str(item).split(","):
            x = x.strip().lower()
            if not x:
                continue
            if x not in LANGS and x not in GLSL_VARIANTS:
                raise VerifyError(f"unknown language {x!r} (choose from {', '.join(LANGS)})")
            out.append(x)
    return list(dict.fromkeys(out))


def load_manifest(path) -> tuple[Path, dict]:
    folder = Path(path)
    if folder.is_file() and folder.name == "manifest.json":
        folder = folder.parent
    mpath = folder / "manifest.json"
    if not mpath.is_file():
        raise VerifyError(f"{mpath} not found")
    try:
        manifest = json.loads(mpath.read_text())
    except (OSError, json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise VerifyError(f"cannot read {mpath}: {exc}") from None
    from pgagen.verify.manifest import ManifestError, check_manifest
    try:                # shapes, types, and no path out of the folder (before running code)
        check_manifest(manifest, folder)
    except ManifestError as exc:
        raise VerifyError(f"{mpath}: {exc}") from None
    for key in ("algebra", "kernels"):
        if key not in manifest:
            raise VerifyError(f"{mpath} has no {key!r}")
    manifest.setdefault("files", {})
    return folder, manifest


def verify_dir(path, langs=None, samples: int = DEFAULT_SAMPLES, seed: int = 0,
               out=sys.stdout, timings: dict | None = None) -> VerifyReport:
    """Verify every kernel of the folder ``path`` (holding manifest.json) in every emitted
    language (or those in ``langs``: c, rust, glsl, python; glsl = all its variants).

    Prints the report to ``out`` (None: print nothing) and returns it.  Raises
    :class:`VerifyError` if the folder or manifest is unusable.  A dict passed as
    ``timings`` receives the seconds spent per phase (see :data:`PHASES`) and ``"total"``.

    The toolchains (gcc, rustc, glslangValidator) run in worker threads, started before
    the samples are drawn, while this thread samples, evaluates the reference, runs the
    GLSL harnesses under moderngl and calls the Python module; C and Rust are run last."""
    t_start = time.perf_counter()
    folder, manifest = load_manifest(path)
    selected = _parse_langs(langs)
    alg = AlgebraInfo.from_manifest(manifest["algebra"])
    files = manifest.get("files") or {}
    kinds = manifest.get("kinds")
    if samples < 1:
        raise VerifyError("samples must be at least 1")

    kernels = []
    for i, raw in enumerate(manifest["kernels"]):
        if "name" not in raw or "expr" not in raw:
            raise VerifyError(f"kernel #{i} needs 'name' and 'expr'")
        blades, fields, _ = _output_of(raw)
        kernels.append(_Kernel(i, raw["name"], raw["expr"], raw, _inputs_of(raw, kinds),
                               blades, fields))
    batch_rows = _attach_batches(manifest, kernels)

    # which (language, variant) runs are wanted
    emitted = [x for x in LANGS if files.get(x) or (x == "glsl" and any(
        files.get(v) for v in GLSL_VARIANTS))]
    want_langs = emitted if selected is None else selected
    variants: list[tuple[str, str]] = []  # (lang group, variant)
    missing_rows: list[VerifyRow] = []
    for lang in want_langs:
        group = "glsl" if lang in GLSL_VARIANTS else lang
        vs = [v for v in GLSL_VARIANTS if files.get(v)] if lang == "glsl" else [lang]
        if lang == "glsl" and not vs:
            vs = ["glsl"]
        for v in vs:
            if not files.get(v):
                for k in kernels:
                    missing_rows.append(_fail(k, v, f"{v} requested but not in manifest files"))
            elif (group, v) not in variants:
                variants.append((group, v))

    precisions = {_variant_precision(v, manifest) for _, v in variants}
    glsl_batch = any(g == "glsl" for g, _ in variants) and any(
        _batch_sym(k, "glsl", _BATCH_KEYS["glsl"]) for k in kernels)
    if glsl_batch:
        precisions.add("float")
    per_variant = {v: [k for k in kernels if v != "glsl_double" or k.raw.get("double_ok", True)]
                   for _, v in variants}
    clock = _Clock()
    report = VerifyReport()
    gl = _GL()
    results: dict[str, list[VerifyRow]] = {}
    builts: dict[str, _Built] = {}
    try:
        with tempfile.TemporaryDirectory(prefix="pgagen-verify-") as tmpname, \
                concurrent.futures.ThreadPoolExecutor(max_workers=TOOL_WORKERS) as pool:
            tmp = Path(tmpname)
            # 1. every toolchain starts now, in the worker threads
            starts: dict[str, Callable[[], _Built]] = {}
            for v in sorted(per_variant, key=_START_ORDER.index):
                ks = per_variant[v]
                if v == "c":
                    starts[v] = _start_c(pool, folder, manifest, ks, alg, tmp, clock)
                elif v == "rust":
                    starts[v] = _start_rust(pool, folder, manifest, ks, alg, tmp, clock)
                elif v in GLSL_VARIANTS:
                    starts[v] = _start_glsl(pool, v, folder, manifest, ks, alg, clock)
            # 2. meanwhile, here: samples and the reference (shared by all languages)
            _prepare(kernels, alg, samples, seed, precisions, kinds, clock)
            # 3. the runs: in-process ones first, while the compilers finish
            for v in sorted(per_variant, key=_RUN_ORDER.index):
                ks = per_variant[v]
                runnable = [k for k in ks if k.ref_error is None]
                rows: dict[str, VerifyRow] = {}
                if runnable:
                    try:
                        if v == "python":
                            with clock("python run"):
                                rows = {r.kernel: r for r in _harness_python(
                                    folder, manifest, runnable, alg)}
                        else:
                            built = builts[v] = starts[v]()
                            rows = dict(built.rows)
                            if v in GLSL_VARIANTS:
                                rows.update(_run_glsl(v, built, runnable, alg, gl, clock))
                            else:
                                rows.update(_run_native(v, "C" if v == "c" else "Rust",
                                                        _precision(manifest), built, runnable,
                                                        alg, clock))
                    except subprocess.TimeoutExpired as exc:
                        rows = {k.name: _fail(k, v, f"timed out: {exc.cmd[0]}")
                                for k in runnable}
                results[v] = [_fail(k, v, k.ref_error) if k.ref_error else
                              rows.get(k.name) or _fail(k, v, "not run (internal error)")
                              for k in ks]
                if v in ("c", "rust", "python"):
                    results[v] += _batch_results(ks, v, rows)
            if glsl_batch:
                results["glsl_batch"] = _glsl_batch_results(folder, manifest, kernels, alg,
                                                            gl, clock, builts)
            pool.shutdown(wait=True, cancel_futures=True)
    finally:
        gl.release()
    for _, v in variants:
        report.rows.extend(results.get(v, []))
    report.rows.extend(results.get("glsl_batch", []))
    report.rows.extend(missing_rows)
    report.rows.extend(batch_rows)
    order = {k.name: k.index for k in kernels}
    order.update({f"{k.name}_batch": k.index + 0.5 for k in kernels if k.batch})
    lang_order = {v: i for i, v in enumerate(("c", "rust", "glsl", "glsl_double", "glsl_es",
                                              "python"))}
    report.rows.sort(key=lambda r: (order.get(r.kernel, 0), lang_order.get(r.lang, 99)))
    if not report.rows:
        report.rows.append(VerifyRow("-", "-", math.nan, math.nan, False,
                                     "nothing to verify (no kernels or no languages)"))
    if out is not None:
        print(report.format(), file=out)
    if timings is not None:
        timings.update(clock.phases)
        timings["total"] = time.perf_counter() - t_start
    return report


# ---------------------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------------------
def _batch_results(ks: list[_Kernel], v: str, rows: dict) -> list[VerifyRow]:
    """The ``<kernel>_batch`` rows of language v (C, Rust, Python) for the kernels ks."""
    out = []
    for k in ks:
        if not k.batch or k.batch.sym(v) is None:
            continue
        bname = f"{k.name}_batch"
        row = rows.get(bname)
        if row is None:
            base = rows.get(k.name)
            if k.ref_error:
                msg = k.ref_error
            elif not _batch_sym(k, v, _BATCH_KEYS[v]):
                msg = f"incomplete {v} batch symbols in the manifest (need " \
                      f"{', '.join(_BATCH_KEYS[v])})"
            elif base is not None and not base.ok and math.isnan(base.max_abs_err):
                msg = base.message
            else:
                msg = "not run (internal error)"
            row = VerifyRow(bname, v, math.nan, math.nan, False, msg)
        out.append(row)
    return out


def _glsl_batch_results(folder: Path, manifest: dict, kernels: list[_Kernel],
                        alg: AlgebraInfo, gl: "_GL", clock: _Clock, builts: dict):
    """The GLSL ``<kernel>_batch`` rows; the uniform setup struct comes from the Python
    module's <k>_setup, else from the C library's (built by the C check)."""
    source = _python_setup_source(folder, manifest)
    why = ("GLSL batch needs the setup struct for its uniform from the Python module or the "
           "C library: the folder has no Python module")
    if source is None:
        c = builts.get("c")
        files = manifest.get("files") or {}
        if c is not None and c.good:
            good = {id(k) for k in c.good}
            dtype = np.float32 if _precision(manifest) == "float" else np.float64

            def source(k, vals, _lib=c.artefact):
                if id(k) not in good or not _batch_sym(k, "c", _BATCH_KEYS["c"]):
                    raise ValueError("the C wrapper has no setup for this kernel "
                                     "(C build failed or no C batch symbols)")
                return _c_setup_fields(_lib, k, dtype, vals)
        elif files.get("c"):
            why += " and the C library was not built (C not verified or its build failed)"
        else:
            why += " and no C header"
    rows = _run_glsl_batch(folder, kernels, alg, gl, source, why, clock)
    out = []
    for k in kernels:
        if _batch_sym(k, "glsl", _BATCH_KEYS["glsl"]) or (k.batch and k.batch.sym("glsl")):
            bname = f"{k.name}_batch"
            out.append(rows.get(bname) or VerifyRow(
                bname, "glsl", math.nan, math.nan, False,
                k.ref_error or "incomplete glsl batch symbols in the manifest (need file)"))
    return out


def add_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `pgagen verify`, for the CLI's subparser."""
    parser.add_argument("dir", metavar="DIR", help="folder holding manifest.json")
    parser.add_argument("--lang", default=None,
                        help="comma-separated languages to check: c,rust,glsl,python "
                             "(default: every emitted one)")
    parser.add_argument("--samples", type=int, default=DEFAULT_SAMPLES,
                        help=f"random samples per kernel (default {DEFAULT_SAMPLES})")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    return parser


def main_verify(args=None) -> int:
    """`pgagen verify DIR [--lang ...]`: 0 iff every kernel passed in every language,
    1 if any failed, 2 if the folder or options are unusable.  ``args`` is an argparse
    namespace (with ``dir``, ``lang`` and optionally ``samples``/``seed``) or a list of
    command-line strings."""
    if args is None or isinstance(args, (list, tuple)):
        parser = add_arguments(argparse.ArgumentParser(prog="pgagen verify"))
        args = parser.parse_args(args)
    path = next((getattr(args, a) for a in ("dir", "DIR", "path", "directory")
                 if getattr(args, a, None)), None)
    if path is None:
        print("pgagen: error: verify needs DIR", file=sys.stderr)
        return 2
    samples = getattr(args, "samples", None) or DEFAULT_SAMPLES
    seed = getattr(args, "seed", None) or 0
    try:
        report = verify_dir(path, langs=getattr(args, "lang", None), samples=samples,
                            seed=seed, out=sys.stdout)
    except VerifyError as exc:
        print(f"pgagen: error: {exc}", file=sys.stderr)
        return 2
    return 0 if report.ok else 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main_verify(sys.argv[1:]))

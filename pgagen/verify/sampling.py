"""Verify stage: random inputs per kernel (by the kind registry's sampling rules, not by kind
name), hard cases, and the reference evaluator's results on them.
"""

from __future__ import annotations

import inspect
import warnings
import zlib

import numpy as np

from pgagen.core import ops
from pgagen.core.kinds import lookup, sampling_rule
from pgagen.frontend.expr import FunctionCall, ExprError, Node, parse
from pgagen.frontend.expr import names as expr_names
from pgagen.reference import evaluator as REFERENCE
from pgagen.verify.model import (AlgebraInfo, IDEAL_BLADES, CheckedInput, CheckedKernel, LARGE, TINY,
                                 blade_grade, inputs_of, is_ideal)
from pgagen.verify.toolchain import Clock


def divided_inputs(expr: str, names: list[str]) -> set[str]:
    """Inputs the expression divides by (the operation registry's ``divides``: inverse,
    sandwich versor, normalize, ...).

    Zero and ideal samples are not drawn for them.  An expression that does not parse
    counts as dividing by every input (conservative)."""
    try:
        tree = parse(expr)
    except ExprError:
        return set(names)
    out: set[str] = set()

    def walk(node: Node) -> None:
        if not isinstance(node, FunctionCall):
            return
        op = ops.BY_NAME.get(node.func)            # None: a derivative form around F
        how, args = (op.divides if op else ""), node.args
        divided = {"all": args, "first": args[:1], "second": args[1:2]}.get(how, ())
        for a in divided:
            out.update(expr_names(a))
        for a in args:
            walk(a)

    walk(tree)
    return out & set(names)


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


def reference_eval(ref, expr: str, alg: AlgebraInfo, inputs: dict, out_blades: list[str],
                   n: int) -> np.ndarray:
    """The reference on named inputs: (len(out_blades), n) values, warnings silenced."""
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




#: rules whose kinds are blades (sampled ideal too, where they have ideal and other fields)
_BLADE_RULES = {"blade", "flat", "point", "scalar"}
#: rules of the versors sampled as exp of a bivector when normalized
_EXP_RULES = {"motor", "rotor", "translator"}


def _rule(inp: CheckedInput, d: int) -> str:
    """The kind registry's sampling rule of an input (``general`` without a kind)."""
    return sampling_rule(inp.kind or "multivector", d)


def _hard_modes(inp: CheckedInput, divided: set[str], d: int) -> list[str]:
    rule = _rule(inp, d)
    if "normalized" in inp.assumptions:
        if rule == "motor":
            return ["zero", "ideal"]  # identity motor, pure translation
        if rule in _EXP_RULES:
            return ["zero"]  # identity
        return []
    if "unit" in inp.assumptions:
        return []
    if inp.name in divided:
        return []
    modes = ["zero"]
    blade_like = rule in _BLADE_RULES
    if blade_like and any(is_ideal(b) for b in inp.fields) \
            and any(not is_ideal(b) for b in inp.fields):
        modes.append("ideal")
    return modes


def _case_plan(kernel: dict, inputs: list[CheckedInput], alg: AlgebraInfo, n: int):
    """Per sample: (label, {input name: mode}); mode in random/zero/ideal/large/tiny."""
    divided = divided_inputs(kernel.get("expr", ""), [i.name for i in inputs])
    hard = []
    for inp in inputs:
        for mode in _hard_modes(inp, divided, alg.dim):
            label = {"zero": "zero", "ideal": "ideal"}[mode]
            rule = _rule(inp, alg.dim)
            versor = rule in _EXP_RULES
            if mode == "zero" and versor and "normalized" in inp.assumptions:
                label = "identity"
            if mode == "ideal" and rule == "motor" and "normalized" in inp.assumptions:
                label = "translation"
            hard.append((f"{label} {inp.name}", {inp.name: mode}))
    if inputs:
        # scalar inputs are parameters (angles, exponents, coordinates): they are scaled
        # only in kernels whose inputs are all scalars, so that exp(t log M) is not
        # judged at t ~ 1e3, where the problem itself is ill-conditioned
        scaled = [i for i in inputs if _rule(i, alg.dim) != "scalar"] or inputs
        hard.append(("large", {i.name: "large" for i in scaled}))
        hard.append(("tiny", {i.name: "tiny" for i in scaled}))
    plan = hard[:n]
    plan += [("random", {})] * (n - len(plan))
    return plan


def _weight_blades(inp: CheckedInput, alg: AlgebraInfo) -> list[str]:
    """The blades a 'unit' input has fixed at 1: its Euclidean fields the kernel does not
    read, else the Euclidean blade of grade d (a point's weight, eq. 13)."""
    missing = [b for b in inp.fields if b not in inp.blades and not is_ideal(b)]
    if missing:
        return missing
    return [b for b in inp.fields if blade_grade(b) == alg.dim and not is_ideal(b)]


def _euclid_norm(vals: dict, blades: list[str]) -> np.ndarray:
    eu = [b for b in blades if not is_ideal(b)] or list(blades)
    return np.sqrt(sum(vals[b] ** 2 for b in eu))


def _normal(rng, blades, m, *, euclid_floor=True) -> dict:
    vals = {b: rng.standard_normal(m) for b in blades}
    if euclid_floor:
        # keep the Euclidean part away from 0 so that normalizing stays well conditioned
        eu = [b for b in blades if not is_ideal(b)]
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
        if is_ideal(b):
            vals[b] = vals[b] * f


def _sample_normalized(inp: CheckedInput, alg: AlgebraInfo, mode: str, m: int, rng, ref) -> dict:
    """m samples of a normalized (or unit) input by its kind's sampling rule: versors as
    exp of a random bivector of the kind (:func:`_sample_versor`), flectors a unit
    hyperplane times such a motor, points of weight 1, scalars ±1, flats of grade k meets of
    k vectors, other blades divided by their Euclidean norm."""
    kind = inp.kind or "multivector"
    rule = _rule(inp, alg.dim)
    fields = inp.fields
    d = alg.dim
    if rule in _EXP_RULES:
        return _sample_versor(inp, alg, mode, m, rng, ref)
        if mode == "zero":
            B = {b: np.zeros(m) for b in biv}
    if rule == "flector":
        vec = alg.blades_of_grade(1)
        p = _normal(rng, vec, m)
        nrm = _euclid_norm(p, vec)
        p = {b: v / nrm for b, v in p.items()}
        B = {b: rng.standard_normal(m) for b in alg.blades_of_grade(2)}
        _scale_ideal(p, mode)
        _scale_ideal(B, mode)
        out = reference_eval(ref, "p * exp(B)", alg, {"p": p, "B": B}, fields, m)
        return {b: out[i] for i, b in enumerate(fields)}
    # the geometric point, or a literal grade-d kind that has a Euclidean grade-d blade
    if rule == "point" and (not lookup(kind, d).literal or any(
            blade_grade(b) == d and not is_ideal(b) for b in fields)):
        vals = _normal(rng, fields, m, euclid_floor=False)
        _scale_ideal(vals, mode)
        for b in fields:
            if not is_ideal(b):
                vals[b] = np.ones(m)
        return vals
    if rule == "scalar":
        v = _normal(rng, fields, m, euclid_floor=False)
        return {b: np.where(x < 0, -1.0, 1.0) for b, x in v.items()}
    if rule == "flat":
        vec = alg.blades_of_grade(1)
        names = [f"v{i}" for i in range(blade_grade(fields[0]))]
        vs = {nm: _normal(rng, vec, m) for nm in names}
        out = reference_eval(ref, " ^ ".join(names), alg, vs, fields, m)
        vals = {b: out[i] for i, b in enumerate(fields)}
    else:
        vals = _normal(rng, fields, m)
    nrm = _euclid_norm(vals, fields)
    vals = {b: v / nrm for b, v in vals.items()}
    _scale_ideal(vals, mode)
    return vals


def _sample_versor(inp: CheckedInput, alg: AlgebraInfo, mode: str, m: int, rng, ref) -> dict:
    """m normalized versors of a kind, one rule for every d: exp of a random bivector made
    of the kind's own bivector blades (rotor: the Euclidean ones, translator: the ideal
    ones, motor: all), so each sample satisfies V Ṽ = 1 and lies in the kind; ValueError
    where exp leaves the kind (a kind that is not closed under its exponential)."""
    biv = [b for b in alg.blades_of_grade(alg.generator_grade) if b in inp.fields]
    B = {b: rng.standard_normal(m) for b in biv}
    if mode == "zero":
        B = {b: np.zeros(m) for b in biv}
    elif mode == "ideal":
        B = {b: (v if is_ideal(b) else np.zeros(m)) for b, v in B.items()}
    elif mode == "tiny":
        B = {b: v * TINY for b, v in B.items()}
    else:
        _scale_ideal(B, mode)
    out = reference_eval(ref, "exp(B)", alg, {"B": B}, alg.basis, m)
    rows = {b: out[i] for i, b in enumerate(alg.basis)}
    outside = [b for b in alg.basis if b not in inp.fields
               and np.any(np.abs(rows[b]) > 1e-9 * (1 + np.abs(out).max(axis=0)))]
    if outside:
        raise ValueError(f"exp of a {inp.kind} bivector leaves the kind ({outside[0]})")
    return {b: rows[b] for b in inp.fields}


def _sample_one(inp: CheckedInput, alg: AlgebraInfo, mode: str, m: int, rng, ref,
                divided: bool = False) -> dict:
    """m samples of one input (full struct fields) in one mode.  A general input the
    expression divides by keeps its Euclidean part away from 0 (well conditioned)."""
    fields = inp.fields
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
        return _sample_normalized(inp, alg, mode, m, rng, ref)

    # general element
    if mode == "zero":
        return zeros
    vals = _normal(rng, fields, m, euclid_floor=divided)
    if mode == "ideal":
        for b in fields:
            if not is_ideal(b):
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
    flectors a unit hyperplane times such a motor, points get weight 1, flats of grade k are
    meets of k vectors divided by their Euclidean norm; "unit" inputs get weight 1.
    Hard cases come first (see :mod:`pgagen.verify`).  With ``return_labels`` also returns
    one label per sample."""
    alg = AlgebraInfo.from_manifest(algebra_info)
    token = IDEAL_BLADES.set(alg.ideal)
    try:
        return _sample_inputs(manifest_kernel, alg, n, rng, return_labels, reference, kinds)
    finally:
        IDEAL_BLADES.reset(token)


def _sample_inputs(manifest_kernel, alg, n, rng, return_labels, reference, kinds):
    ref = reference if reference is not None else REFERENCE
    inputs = inputs_of(manifest_kernel, kinds)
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


def prepare(kernels: list[CheckedKernel], alg: AlgebraInfo, samples: int, seed: int,
            precisions: set[str], kinds: dict | None, clock: Clock | None = None) -> None:
    """Draw every kernel's samples and evaluate the reference on them once per precision
    (float code is judged against the reference on the inputs rounded to float); a kernel
    that cannot be sampled or evaluated gets ``ref_error``."""
    clock = clock or Clock()
    ref = REFERENCE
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


def _reference_batch(ref, k: CheckedKernel, alg: AlgebraInfo, vals: dict, m: int):
    """The reference on ``m`` samples (every basis blade); if it raises, sample by sample."""
    basis = alg.basis
    err = None
    try:
        want = reference_eval(ref, k.expr, alg, vals, basis, m)
    except Exception as exc:  # noqa: BLE001 - per sample, to skip only the bad ones
        err = f"{type(exc).__name__}: {exc}"
        want = np.full((len(basis), m), np.nan)
        for j in range(m):
            one = {nm: {b: v[j:j + 1] for b, v in d.items()} for nm, d in vals.items()}
            try:
                want[:, j] = reference_eval(ref, k.expr, alg, one, basis, 1)[:, 0]
            except Exception:  # noqa: BLE001
                pass
    valid = np.all(np.isfinite(want), axis=0)
    return want, valid, err

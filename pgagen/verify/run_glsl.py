"""Verify stage, GLSL runner: glslangValidator on each variant alone and in the harness, then
ONE compute shader and ONE dispatch per variant under moderngl (see docs/verification.md for why the
harness is flat); batch ``.comp`` shaders.
"""

from __future__ import annotations

import math
import re
import shutil
from pathlib import Path
from typing import Callable

import numpy as np

from pgagen.core.targets import GLSL_VARIANTS, variant_scalar
from pgagen.verify.compare import compare
from pgagen.verify.model import (AlgebraInfo, CheckedKernel, VerifyRow, batch_row, batch_sym, fail_row,
                                 fill_inputs, member, plain, precision)
from pgagen.verify.run_c import RUNNER as C_RUNNER, c_setup_fields
from pgagen.verify.run_python import python_setup_source
from pgagen.verify.runner import FinalCheck, Run, Runner, register_runner
from pgagen.verify.toolchain import (Built, Clock, attributed_rows, build_attributed, done,
                                     first_lines, run_tool, usable_kernels)


_GLSL_VERSION = {"glsl": "#version 430\n", "glsl_double": "#version 430\n",
                 "glsl_es": "#version 310 es\nprecision highp float;\nprecision highp int;\n"}

#: the manifest's batch symbols of a compute-shader batch
BATCH_KEYS = ("file",)


def glsl_layout(kernels: list[CheckedKernel]) -> tuple[int, int]:
    """(input stride, output stride) of the harness buffers: the largest over the kernels."""
    return (max([k.in_stride for k in kernels] + [1]),
            max([len(k.out_fields) for k in kernels] + [1]))


_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def vec4_form(k: CheckedKernel, variant: str) -> dict | None:
    """The kernel's manifest ``vec4`` form (emit/targets/glsl_forms) if it has one for this GLSL
    variant and names a function and one to_vec4 conversion per input (identifiers only:
    they go into the shader's text), else None."""
    e = k.forms.get("vec4")
    if not isinstance(e, dict) or variant not in e:
        return None
    names = [e.get(variant), e.get("from_vec4")] + list(e.get("to_vec4") or [])
    if len(names) != len(k.inputs) + 2 or not all(isinstance(n, str) and _IDENT.fullmatch(n)
                                                  for n in names):
        return None
    return e


def harness_slots(kernels: list[CheckedKernel], variant: str) -> list[tuple[CheckedKernel, str, dict | None]]:
    """(kernel, row name, vec4 form or None) per dispatch row: each kernel, then its vec4
    form where the variant has one (rows ``<k>_vec4``)."""
    slots = []
    for k in kernels:
        slots.append((k, k.name, None))
        form = vec4_form(k, variant)
        if form is not None:
            slots.append((k, f"{k.name}_vec4", form))
    return slots


def glsl_harness(kernels: list[CheckedKernel], alg: AlgebraInfo, scalar: str,
                 variant: str = "glsl") -> str:
    """The compute shader main() that runs every kernel in ``kernels`` in one dispatch.

    Invocation (x, y) evaluates dispatch row y (:func:`harness_slots`: a kernel, or its vec4
    form on the inputs packed by the library's to_vec4 conversions, the result unpacked by
    from_vec4) on its sample x.  Both buffers hold, per row, ``pgv_n`` samples of a fixed
    stride (the largest input / output of the kernels).  The inputs are read and the
    outputs written once, outside the kernels; each row is a top-level ``if (pgv_k == y)``
    (no else, no switch), so the nesting depth stays 1 however many kernels the shader
    holds (docs/verification.md, GLSL on Mesa llvmpipe)."""
    stride, ostride = glsl_layout(kernels)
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
    for y, (k, row, form) in enumerate(harness_slots(kernels, variant)):
        sym = k.raw["symbols"]["glsl"]
        types = [scalar if plain(i.kind) else t for t, i in zip(sym["input_types"], k.inputs)]
        otype = scalar if plain(k.out_kind) else sym["output_type"]
        lines.append(f"    if (pgv_k == {y}) {{  // {row}")
        fill, args = fill_inputs(k, alg, types, "pgv_a", "pgv_x")
        lines += fill
        if form is not None:
            packed = ", ".join(f"{conv}(pgv_a{a})" for a, conv in enumerate(form["to_vec4"]))
            call = f"{form['from_vec4']}({form[variant]}({packed}))"
        else:
            call = f"{sym['function']}({args})"
        lines.append(f"        {otype} pgv_r = {call};")
        for q, b in enumerate(k.out_fields):
            lines.append(f"        pgv_y[{q}] = pgv_r{member(k.out_kind, alg, b)};")
        lines.append("    }")
    lines.append(f"    int pgv_o = (pgv_k * pgv_n + pgv_i) * {ostride};")
    lines += [f"    pgv_out[pgv_o + {q}] = pgv_y[{q}];" for q in range(ostride)]
    lines.append("}")
    return "\n".join(lines) + "\n"


def _glslang(validator: str, source: str, clock: Clock | None = None) -> str | None:
    r = run_tool([validator, "--stdin", "-S", "comp"], stdin=source, clock=clock)
    if r.returncode == 0:
        return None
    return first_lines(r.stdout + "\n" + r.stderr)


class GLContext:
    """One moderngl standalone EGL context per verify run (created on first use)."""

    def __init__(self):
        self.ctx = None
        self.error: str | None = None
        self.tried = False

    def get(self):
        """The context (created on the first call), or None with ``error`` set."""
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
        """Release the context if one was created."""
        if self.ctx is not None:
            try:
                self.ctx.release()
            except Exception:  # noqa: BLE001
                pass
            self.ctx = None


def start_glsl(pool, variant: str, folder: Path, manifest: dict, kernels: list[CheckedKernel],
               alg: AlgebraInfo, clock: Clock) -> Callable[[], Built]:
    """Start glslangValidator on the library alone and on library + harness (all kernels)
    in ``pool``; returns the function that waits for them."""
    scalar = variant_scalar(variant, "float")
    rel = manifest["files"][variant]
    path = folder / rel
    if not path.is_file():
        return done(Built({k.name: fail_row(k, variant, f"GLSL file {rel} missing")
                             for k in kernels}, []))
    library = path.read_text()
    rows, usable = usable_kernels(kernels, "glsl", "GLSL", variant)
    if library.lstrip().startswith("#version"):
        msg = f"{rel} has a #version line"
        return done(Built({k.name: rows.get(k.name) or fail_row(k, variant, msg)
                             for k in kernels}, []))
    validator = shutil.which("glslangValidator")
    header = _GLSL_VERSION[variant]
    if validator is None:
        return done(Built(rows, usable, library,
                            ["toolchain missing: glslangValidator not found"]))
    lib_job = pool.submit(_glslang, validator, header + library, clock)

    def build(ks: list[CheckedKernel], _syntax_only: bool) -> str | None:
        return _glslang(validator, header + library + glsl_harness(ks, alg, scalar, variant),
                        clock)

    def harness_job():
        err = build(usable, False)
        if err is not None and lib_job.result():
            return None  # the library's own error is reported; no attribution needed
        return build_attributed(usable, build, err)

    harness = pool.submit(harness_job)

    def finish() -> Built:
        err = lib_job.result()
        if err:
            msg = f"library fails glslangValidator ({header.splitlines()[0]}): {err}"
            return Built({k.name: rows.get(k.name) or fail_row(k, variant, msg) for k in kernels},
                          [])
        good = attributed_rows(rows, usable, variant, harness.result(),
                                "harness fails glslangValidator: ")
        return Built(rows, good, library)

    return finish


def run_glsl(variant: str, built: Built, runnable: list[CheckedKernel], alg: AlgebraInfo,
             gl: "GLContext", clock: Clock) -> dict:
    """Run the validated harness (every kernel that passed glslangValidator, in one compute
    shader and one dispatch) under moderngl; compare the runnable kernels."""
    rows: dict[str, VerifyRow] = {}
    todo = {id(k) for k in runnable}
    if not any(id(k) in todo for k in built.good):
        return rows
    notes = built.notes
    scalar = prec = variant_scalar(variant, "float")
    with clock("GL context"):
        ctx = gl.get()
    if ctx is None:
        for k in built.good:
            rows[k.name] = fail_row(k, variant, "; ".join(notes + [gl.error or "no GL context"]))
        return rows
    prefix = "#version 430\n" + ("precision highp float;\n" if variant == "glsl_es" else "")
    dtype = np.float64 if scalar == "double" else np.float32
    got, errors = _gl_dispatch(ctx, prefix + built.artefact, built.good, alg, scalar, dtype,
                               clock, variant)
    for k in built.good:
        if id(k) not in todo:
            continue
        if variant in (k.forms.get("vec4") or {}) and vec4_form(k, variant) is None:
            rows[f"{k.name}_vec4"] = fail_row(k, variant, "vec4 form: the manifest needs a "
                                              "function, from_vec4 and one to_vec4 per input "
                                              "(identifiers)")._replace(kernel=f"{k.name}_vec4")
        for _, name, _ in harness_slots([k], variant):
            if k.name in errors:
                rows[name] = fail_row(k, variant, "; ".join(notes + [errors[k.name]])
                                      )._replace(kernel=name)
                continue
            row = compare(k, variant, prec, got[name], k.out_fields, alg)._replace(kernel=name)
            if notes:
                row = row._replace(ok=False, message="; ".join(notes) + "; " + row.message)
            rows[name] = row
    return rows


def _gl_dispatch(ctx, prefix: str, kernels: list[CheckedKernel], alg: AlgebraInfo, scalar: str,
                 dtype, clock: Clock, variant: str = "glsl") -> tuple[dict, dict]:
    """Compile one compute shader holding ``kernels`` and run it once.  If the driver
    rejects it, the two halves are tried, down to single kernels, to name the culprits.

    Returns ({kernel name: (fields, n) outputs}, {kernel name: error})."""
    try:
        with clock("GL compile"):
            shader = ctx.compute_shader(prefix + glsl_harness(kernels, alg, scalar, variant))
    except Exception as exc:  # noqa: BLE001
        if len(kernels) == 1:
            return {}, {kernels[0].name: f"moderngl compile failed: {first_lines(str(exc))}"}
        half = len(kernels) // 2
        got, errors = _gl_dispatch(ctx, prefix, kernels[:half], alg, scalar, dtype, clock,
                                   variant)
        got2, errors2 = _gl_dispatch(ctx, prefix, kernels[half:], alg, scalar, dtype, clock,
                                     variant)
        return {**got, **got2}, {**errors, **errors2}
    try:
        with clock("GL run"):
            return _run_compute(ctx, shader, harness_slots(kernels, variant), dtype), {}
    except Exception as exc:  # noqa: BLE001
        return {}, {k.name: f"GL run failed: {exc}" for k in kernels}
    finally:
        shader.release()


def _run_compute(ctx, shader, slots: list[tuple[CheckedKernel, str, dict | None]], dtype) -> dict:
    """One dispatch of the harness: x = sample, y = dispatch row (:func:`harness_slots`)."""
    stride, ostride = glsl_layout([k for k, _, _ in slots])
    n = max([k.n for k, _, _ in slots] + [1])
    inp = np.zeros((len(slots), n, stride), dtype=dtype)
    for y, (k, _, _) in enumerate(slots):
        if k.n and k.in_stride:
            inp[y, :k.n, :k.in_stride] = k.packed_inputs()
    out = np.full((len(slots), n, ostride), np.nan, dtype=dtype)
    bin_ = ctx.buffer(inp.tobytes())
    bout = ctx.buffer(out.tobytes())
    try:
        bin_.bind_to_storage_buffer(0)
        bout.bind_to_storage_buffer(1)
        shader["pgv_n"].value = n
        shader.run(group_x=(n + 63) // 64, group_y=len(slots))
        ctx.finish()
        res = np.frombuffer(bout.read(), dtype=dtype).reshape(len(slots), n, ostride)
    finally:
        bin_.release()
        bout.release()
    return {name: res[y, :k.n, :len(k.out_fields)].T.astype(np.float64)
            for y, (k, name, _) in enumerate(slots)}


def run_glsl_batch(folder: Path, kernels: list[CheckedKernel], alg: AlgebraInfo, gl: "GLContext",
                   setup_source, why_no_setup: str, clock: Clock) -> dict:
    """Run each batch compute shader (.comp) under moderngl: per sample i, the uniform
    setup struct from sample i's setup inputs (rounded to float) and all n elements in the
    SSBO; output i is compared (float tolerance)."""
    lang = "glsl"
    rows: dict[str, VerifyRow] = {}
    for k in kernels:
        sym = batch_sym(k, lang, BATCH_KEYS)
        if not sym or k.ref_error:
            continue
        bname = f"{k.name}_batch"
        path = folder / sym["file"]
        if not path.is_file():
            rows[bname] = batch_row(fail_row(k, lang, f"GLSL batch file {sym['file']} missing"), k)
            continue
        if setup_source is None:
            rows[bname] = batch_row(fail_row(k, lang, why_no_setup), k)
            continue
        with clock("GL context"):
            ctx = gl.get()
        if ctx is None:
            rows[bname] = batch_row(fail_row(k, lang, gl.error or "no GL context"), k)
            continue
        rounded = {nm: {b: v.astype(np.float32).astype(np.float64) for b, v in d.items()}
                   for nm, d in k.values.items()}
        try:
            setup = setup_source(k, rounded)
        except Exception as exc:  # noqa: BLE001
            rows[bname] = batch_row(fail_row(k, lang, f"setup for the uniform failed: "
                                                    f"{type(exc).__name__}: {exc}"), k)
            continue
        fields = list(k.batch.raw.get("setup_fields") or [])
        uni, count = sym.get("setup_uniform", "S"), sym.get("count_uniform", "n")
        try:
            with clock("GL compile"):
                shader = ctx.compute_shader(path.read_text())
        except Exception as exc:  # noqa: BLE001
            rows[bname] = batch_row(fail_row(k, lang, f"moderngl compile of {sym['file']} "
                                                    f"failed: {first_lines(str(exc))}"), k)
            continue
        try:
            with clock("GL run"):
                got = _run_batch_compute(ctx, shader, k, setup, fields, uni, count, sym)
            rows[bname] = batch_row(compare(k, lang, "float", got, k.out_fields, alg), k)
        except Exception as exc:  # noqa: BLE001
            rows[bname] = batch_row(fail_row(k, lang, f"GL run failed: {type(exc).__name__}: "
                                                    f"{exc}"), k)
        finally:
            shader.release()
    return rows


def _run_batch_compute(ctx, shader, k: CheckedKernel, setup: np.ndarray, fields: list[str],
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


def _start(variant: str):
    """The glslangValidator runs of one variant (:func:`start_glsl`)."""
    def start(pool, run: Run, kernels: list[CheckedKernel], tmp: Path) -> Callable[[], Built]:
        return start_glsl(pool, variant, run.folder, run.manifest, kernels, run.alg, run.clock)
    return start


def _check(variant: str):
    """The harness of one variant run under moderngl (:func:`run_glsl`)."""
    def check(run: Run, kernels: list[CheckedKernel], built: Built, gl: GLContext) -> dict:
        return run_glsl(variant, built, kernels, run.alg, gl, run.clock)
    return check


def glsl_batch_results(folder: Path, manifest: dict, kernels: list[CheckedKernel],
                       alg: AlgebraInfo, gl: "GLContext", clock: Clock, builts: dict):
    """The GLSL ``<kernel>_batch`` rows; the uniform setup struct comes from the Python
    module's <k>_setup, else from the C library's (built by the C check)."""
    source = python_setup_source(folder, manifest)
    why = ("GLSL batch needs the setup struct for its uniform from the Python module or the "
           "C library: the folder has no Python module")
    if source is None:
        c = builts.get("c")
        files = manifest.get("files") or {}
        if c is not None and c.good:
            good = {id(k) for k in c.good}
            dtype = np.float32 if precision(manifest) == "float" else np.float64

            def source(k, vals, _lib=c.artefact):
                if id(k) not in good or not batch_sym(k, "c", C_RUNNER.batch_keys):
                    raise ValueError("the C wrapper has no setup for this kernel "
                                     "(C build failed or no C batch symbols)")
                return c_setup_fields(_lib, k, dtype, vals)
        elif files.get("c"):
            why += " and the C library was not built (C not verified or its build failed)"
        else:
            why += " and no C header"
    rows = run_glsl_batch(folder, kernels, alg, gl, source, why, clock)
    out = []
    for k in kernels:
        if batch_sym(k, "glsl", BATCH_KEYS) or \
                (k.batch and k.batch.sym("glsl")):
            bname = f"{k.name}_batch"
            out.append(rows.get(bname) or VerifyRow(
                bname, "glsl", math.nan, math.nan, False,
                k.ref_error or "incomplete glsl batch symbols in the manifest (need file)"))
    return out


def _has_batch(kernels: list[CheckedKernel]) -> bool:
    """Whether the manifest lists a compute-shader batch."""
    return any(batch_sym(k, "glsl", BATCH_KEYS) for k in kernels)


def _batch_check(run: Run, kernels: list[CheckedKernel], gl, builts: dict) -> list[VerifyRow]:
    """The compute-shader batch rows (:func:`glsl_batch_results`)."""
    return glsl_batch_results(run.folder, run.manifest, kernels, run.alg, gl, run.clock, builts)


#: the compute-shader batch check, once after every variant (the uniform setup struct from
#: the Python module or the C build)
BATCH_CHECK = FinalCheck("glsl_batch", _has_batch, _batch_check)


RUNNERS = [register_runner(Runner(v, "glsl", _check(v), _start(v), start_rank=2 + i,
                                  run_rank=i, precision=variant_scalar(v, "float"),
                                  batch_keys=BATCH_KEYS, final=BATCH_CHECK,
                                  double_ok_only=variant_scalar(v, "float") == "double"))
           for i, v in enumerate(GLSL_VARIANTS)]

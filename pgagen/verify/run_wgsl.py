"""Verify stage, WGSL runner (docs/design.md §14): naga, through the ``wgpu`` package,
validates the library alone, with the batch file and with the harness of every kernel
(``device.create_shader_module`` rejects invalid WGSL with naga's message); then the kernels
run, a few per compute shader (:data:`CHUNK`), and every batch split's entry points (setup,
array of structs, structure of arrays) run as compute shaders, on the CPU adapter (Mesa
lavapipe, ``llvmpipe``) and again on every GPU adapter present; the outputs are compared
with the reference in float precision.
"""

from __future__ import annotations

import concurrent.futures
import functools
import os
import re
import tempfile
from pathlib import Path

import numpy as np

from pgagen.verify.compare import compare
from pgagen.verify.model import (AlgebraInfo, CheckedKernel, VerifyRow, batch_sym, fail_row,
                                 member, plain)
from pgagen.verify.runner import Run, Runner, register_runner
from pgagen.verify.toolchain import attributed_rows, build_attributed, first_lines, usable_kernels

#: the manifest's batch symbols the batch check needs
BATCH_KEYS = ("file", "setup_entry", "batch_entry", "coefs_binding", "in_binding",
              "out_binding", "setup_in_binding", "workgroup_size")
#: invocations per workgroup of the harness
GROUP = 64
#: kernels per harness shader: lavapipe's compile time grows faster than the shader's size
#: (3D, under load: 8 kernels 1 s, 40 kernels 15 s, 80 kernels 66 s)
CHUNK = 8
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
WGPU_MISSING = ("toolchain missing: the wgpu package (pip install 'pgagen[wgsl]') with a "
                "Vulkan driver (Debian: mesa-vulkan-drivers, adapter llvmpipe)")


def in_own_thread(fn):
    """``fn`` run in a thread of its own: Vulkan's start in wgpu leaves the calling thread's
    EGL context (the GLSL runner's moderngl one) no longer current, so wgpu never runs on
    the thread that runs GL."""
    @functools.wraps(fn)
    def run(*args, **kwargs):
        with concurrent.futures.ThreadPoolExecutor(max_workers=1) as pool:
            return pool.submit(fn, *args, **kwargs).result()
    return run


@functools.lru_cache(maxsize=1)
@in_own_thread
def devices() -> tuple[list[tuple[str, object]], str | None]:
    """([(adapter name, device)], error): the CPU adapter first, then every GPU adapter;
    an error (and no devices) where wgpu or a CPU adapter is missing."""
    try:
        import wgpu  # noqa: PLC0415
    except ImportError as exc:
        return [], f"{WGPU_MISSING} ({exc})"
    if not os.environ.get("XDG_RUNTIME_DIR"):
        # Mesa's Vulkan loader prints an error line to stderr without one (a headless
        # machine, a service's minimal environment); a private folder of this process's
        os.environ["XDG_RUNTIME_DIR"] = tempfile.mkdtemp(prefix="pgagen-xdg-")
    try:
        adapters = wgpu.gpu.enumerate_adapters_sync()
    except Exception as exc:  # noqa: BLE001
        return [], f"{WGPU_MISSING}: {type(exc).__name__}: {exc}"
    cpu = [a for a in adapters if a.info.get("adapter_type") == "CPU"]
    gpus = [a for a in adapters if "GPU" in str(a.info.get("adapter_type"))]
    if not cpu:
        return [], f"{WGPU_MISSING}: no CPU adapter among {len(adapters)}"
    out = []
    for a in cpu[:1] + gpus:
        try:
            out.append((str(a.info.get("device") or a.info.get("vendor")),
                        a.request_device_sync(required_limits={})))
        except Exception as exc:  # noqa: BLE001
            if a is cpu[0]:
                return [], f"{WGPU_MISSING}: no device: {exc}"
    return out, None


def naga_error(device, source: str) -> str | None:
    """naga's message where ``source`` is not valid WGSL (None: valid)."""
    try:
        device.create_shader_module(code=source)
    except Exception as exc:  # noqa: BLE001
        lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
        errors = [ln for ln in lines if "error" in ln and ln != "Validation Error"][:2]
        where = [ln.lstrip("┌─ ") for ln in lines if "wgsl:" in ln][:1]
        text = " | ".join(errors + where) or first_lines(str(exc))
        return text if len(text) < 600 else text[:600] + "..."
    return None


def _ident(*names) -> bool:
    return all(isinstance(n, str) and _IDENT.fullmatch(n) for n in names)


def _symbols_ok(k: CheckedKernel, sym: dict) -> str | None:
    """Why the manifest's WGSL symbols cannot go into a shader (identifiers only), or None."""
    if not _ident(sym["function"], sym["output_type"], *sym["input_types"]):
        return "WGSL symbols in the manifest are not identifiers"
    return None


def vec4_form(k: CheckedKernel) -> dict | None:
    """The kernel's manifest ``vec4`` form if it names a WGSL function, from_vec4 and one
    to_vec4 conversion per input, all identifiers (they go into the shader), else None."""
    e = k.forms.get("vec4")
    if not isinstance(e, dict) or "wgsl" not in e:
        return None
    names = [e.get("wgsl"), e.get("from_vec4")] + list(e.get("to_vec4") or [])
    return e if len(names) == len(k.inputs) + 2 and _ident(*names) else None


def slots(kernels: list[CheckedKernel]) -> list[tuple[CheckedKernel, str, dict | None]]:
    """(kernel, row name, vec4 form or None) per harness row: each kernel, then its vec4
    form where it has one (rows ``<k>_vec4``)."""
    out = []
    for k in kernels:
        out.append((k, k.name, None))
        if vec4_form(k) is not None:
            out.append((k, f"{k.name}_vec4", vec4_form(k)))
    return out


def harness(kernels: list[CheckedKernel], alg: AlgebraInfo) -> str:
    """The entry point running every row of :func:`slots` in one dispatch: invocation (x, y)
    evaluates row y on sample x (a vec4 form on the inputs packed by the library's to_vec4,
    the result unpacked by from_vec4); per row a top-level ``if`` (depth 1 however many)."""
    rows = slots(kernels)
    stride = max([k.in_stride for k in kernels] + [1])
    ostride = max([len(k.out_fields) for k in kernels] + [1])
    lines = ["", "// ---- pgagen verify harness ----",
             "@group(0) @binding(0) var<storage, read> pgv__in: array<f32>;",
             "@group(0) @binding(1) var<storage, read_write> pgv__out: array<f32>;",
             f"@compute @workgroup_size({GROUP})",
             "fn pgv__main(@builtin(global_invocation_id) gid: vec3<u32>) {",
             f"    let n = arrayLength(&pgv__out) / {len(rows) * ostride}u;",
             "    if (gid.x >= n) {", "        return;", "    }",
             f"    let b = (gid.y * n + gid.x) * {stride}u;",
             f"    let o = (gid.y * n + gid.x) * {ostride}u;"]
    for y, (k, name, form) in enumerate(rows):
        sym = k.raw["symbols"]["wgsl"]
        lines.append(f"    if (gid.y == {y}u) {{  // {name}")
        col, args = 0, []
        for a, (t, inp) in enumerate(zip(sym["input_types"], k.inputs)):
            reads = [f"pgv__in[b + {col + j}u]" for j in range(len(inp.fields))]
            col += len(inp.fields)
            value = reads[0] if plain(inp.kind) else f"{t}({', '.join(reads)})"
            lines.append(f"        let a{a} = {value};")
            args.append(f"a{a}" if form is None else f"{form['to_vec4'][a]}(a{a})")
        call = f"{sym['function']}({', '.join(args)})" if form is None else \
            f"{form['from_vec4']}({form['wgsl']}({', '.join(args)}))"
        lines.append(f"        let r = {call};")
        lines += [f"        pgv__out[o + {q}u] = r{member(k.out_kind, alg, f)};"
                  for q, f in enumerate(k.out_fields)]
        lines.append("    }")
    return "\n".join(lines + ["}"]) + "\n"


def dispatch(device, source: str, entry: str, bindings: dict, groups: tuple) -> None:
    """One compute pass of ``entry`` with ``bindings`` (binding -> buffer), submitted; the
    caller reads the buffers back."""
    module = device.create_shader_module(code=source)
    pipe = device.create_compute_pipeline(layout="auto",
                                          compute={"module": module, "entry_point": entry})
    group = device.create_bind_group(layout=pipe.get_bind_group_layout(0), entries=[
        {"binding": b, "resource": {"buffer": buf}} for b, buf in bindings.items()])
    enc = device.create_command_encoder()
    cp = enc.begin_compute_pass()
    cp.set_pipeline(pipe)
    cp.set_bind_group(0, group)
    cp.dispatch_workgroups(*groups)
    cp.end()
    device.queue.submit([enc.finish()])


def storage(device, data: np.ndarray):
    """A storage buffer holding ``data`` as f32 (at least 4 bytes), readable back."""
    import wgpu  # noqa: PLC0415
    data = np.ascontiguousarray(data, dtype=np.float32).ravel()
    if data.size == 0:
        data = np.zeros(1, dtype=np.float32)
    return device.create_buffer_with_data(
        data=data, usage=wgpu.BufferUsage.STORAGE | wgpu.BufferUsage.COPY_SRC |
        wgpu.BufferUsage.COPY_DST)


def read(device, buf, shape) -> np.ndarray:
    """A buffer back as float64 of ``shape``."""
    return np.frombuffer(device.queue.read_buffer(buf), dtype=np.float32).reshape(shape) \
        .astype(np.float64)


def run_kernels(device, library: str, kernels: list[CheckedKernel], alg: AlgebraInfo) -> dict:
    """{row name: (fields, n) outputs} of one harness dispatch (rows: :func:`slots`)."""
    rows = slots(kernels)
    stride = max([k.in_stride for k in kernels] + [1])
    ostride = max([len(k.out_fields) for k in kernels] + [1])
    n = max([k.n for k in kernels] + [1])
    inp = np.zeros((len(rows), n, stride))
    for y, (k, _, _) in enumerate(rows):
        if k.n and k.in_stride:
            inp[y, :k.n, :k.in_stride] = k.packed_inputs()
    bin_ = storage(device, inp)
    bout = storage(device, np.full((len(rows), n, ostride), np.nan))
    dispatch(device, library + harness(kernels, alg), "pgv__main", {0: bin_, 1: bout},
             ((n + GROUP - 1) // GROUP, len(rows), 1))
    res = read(device, bout, (len(rows), n, ostride))
    return {name: res[y, :k.n, :len(k.out_fields)].T for y, (k, name, _) in enumerate(rows)}


def check_kernels(device, library: str, kernels: list[CheckedKernel], alg: AlgebraInfo) -> dict:
    """Rows by kernel name: naga on library + harness (attributed to the kernels that break
    it), then one dispatch of the kernels that validate."""
    rows: dict[str, VerifyRow] = {}
    usable_rows, usable = usable_kernels(kernels, "wgsl", "WGSL", "wgsl", _symbols_ok)
    rows.update(usable_rows)

    def build(ks: list[CheckedKernel], _syntax_only: bool) -> str | None:
        return naga_error(device, library + harness(ks, alg))

    good = attributed_rows(rows, usable, "wgsl", build_attributed(usable, build),
                           "harness fails naga: ")
    for at in range(0, len(good), CHUNK):
        chunk = good[at:at + CHUNK]
        try:
            got = run_kernels(device, library, chunk, alg)
        except Exception as exc:  # noqa: BLE001
            rows.update({name: fail_row(k, "wgsl", f"wgpu run failed: {exc}")._replace(
                kernel=name) for k, name, _ in slots(chunk)})
            continue
        for k, name, _ in slots(chunk):
            rows[name] = compare(k, "wgsl", "float", got[name], k.out_fields, alg
                                 )._replace(kernel=name)
    for k in kernels:
        if "wgsl" in (k.forms.get("vec4") or {}) and vec4_form(k) is None:
            rows[f"{k.name}_vec4"] = fail_row(k, "wgsl", "vec4 form: the manifest needs a "
                                              "function, from_vec4 and one to_vec4 per input "
                                              "(identifiers)")._replace(kernel=f"{k.name}_vec4")
    return rows


def _elements(k: CheckedKernel, soa: dict | None) -> tuple[np.ndarray, int]:
    """(element buffer, floats per output element): array of structs (every field of each
    element input, per element), or the SoA form's streams, one after another."""
    if soa is None:
        cols = [k.values[k.inputs[a].name][b] for a in k.batch.element
                for b in k.inputs[a].fields]
        return np.stack(cols, axis=1), len(k.out_fields)
    cols = [k.values[s.split(".", 1)[0]][s.split(".", 1)[1]] for s in soa["inputs"]]
    return np.stack(cols, axis=0), len(soa["outputs"])


def run_batch(device, source: str, k: CheckedKernel, sym: dict, entry: str, soa: dict | None
              ) -> np.ndarray:
    """(output fields, n): per sample i, the setup entry point on sample i's setup inputs,
    then ``entry`` on every sample's element; output i kept."""
    n, module = k.n, device.create_shader_module(code=source)
    pipes = [device.create_compute_pipeline(layout="auto", compute={
        "module": module, "entry_point": e}) for e in (sym["setup_entry"], entry)]
    elems, width = _elements(k, soa)
    coefs = storage(device, np.zeros(len(k.batch.raw.get("setup_fields") or [1])))
    bin_, bout = storage(device, elems), storage(device, np.full((n, width), np.nan))
    keep = storage(device, np.full((n, width), np.nan))
    main = device.create_bind_group(layout=pipes[1].get_bind_group_layout(0), entries=[
        {"binding": int(sym[key]), "resource": {"buffer": buf}} for key, buf in
        (("coefs_binding", coefs), ("in_binding", bin_), ("out_binding", bout))])
    enc = device.create_command_encoder()
    for i in range(n):
        sin = storage(device, [k.values[k.inputs[a].name][b][i] for a in k.batch.setup
                               for b in k.inputs[a].fields])
        setup = device.create_bind_group(layout=pipes[0].get_bind_group_layout(0), entries=[
            {"binding": int(sym["coefs_binding"]), "resource": {"buffer": coefs}},
            {"binding": int(sym["setup_in_binding"]), "resource": {"buffer": sin}}])
        for pipe, group, count in ((pipes[0], setup, 1), (pipes[1], main,
                                                          -(-n // int(sym["workgroup_size"])))):
            cp = enc.begin_compute_pass()
            cp.set_pipeline(pipe)
            cp.set_bind_group(0, group)
            cp.dispatch_workgroups(count)
            cp.end()
        if soa is None:
            enc.copy_buffer_to_buffer(bout, i * width * 4, keep, i * width * 4, width * 4)
        else:
            for q in range(width):
                enc.copy_buffer_to_buffer(bout, (q * n + i) * 4, keep, (q * n + i) * 4, 4)
    device.queue.submit([enc.finish()])
    got = read(device, keep, (n, width) if soa is None else (width, n))
    return got.T if soa is None else _with_constants(k, soa, got)


def _with_constants(k: CheckedKernel, soa: dict, got: np.ndarray) -> np.ndarray:
    """The stored outputs of the SoA form in the kernel's output fields, the constants
    (``e123 = 1``) filled in."""
    consts = {c.split(" = ")[0]: float(c.split(" = ")[1]) for c in soa.get("constants") or []}
    stored = list(soa["outputs"])
    return np.stack([got[stored.index(b)] if b in stored else
                     np.full(k.n, consts.get(b, 0.0)) for b in k.out_fields])


def check_batches(device, folder: Path, library: str, kernels: list[CheckedKernel],
                  alg: AlgebraInfo) -> dict:
    """Rows ``<k>_batch`` (array of structs) and ``<k>_batch_soa`` (the SoA form's entry)
    of every kernel with WGSL batch symbols: naga on library + batch file, then the runs."""
    rows: dict[str, VerifyRow] = {}
    for k in kernels:
        sym = batch_sym(k, "wgsl", BATCH_KEYS)
        if not sym:
            continue
        soa = (k.forms.get("batch_soa") or {})
        runs = [(f"{k.name}_batch", sym["batch_entry"], None)]
        if soa.get("wgsl"):
            runs.append((f"{k.name}_batch_soa", soa["wgsl"], soa))
        path = folder / str(sym["file"])
        text = path.read_text() if path.is_file() else None
        err = (f"WGSL batch file {sym['file']} missing" if text is None else
               "WGSL batch symbols are not identifiers" if not _ident(
                   sym["setup_entry"], *[e for _, e, _ in runs]) else
               naga_error(device, library + text))
        for name, entry, form in runs:
            if err is not None:
                rows[name] = fail_row(k, "wgsl", err)._replace(kernel=name)
                continue
            try:
                got = run_batch(device, library + text, k, sym, entry, form)
                rows[name] = compare(k, "wgsl", "float", got, k.out_fields, alg
                                     )._replace(kernel=name)
            except Exception as exc:  # noqa: BLE001
                rows[name] = fail_row(k, "wgsl", f"wgpu run of {entry} failed: "
                                      f"{type(exc).__name__}: {exc}")._replace(kernel=name)
    return rows


def _merge(rows: dict, more: dict, adapter: str) -> dict:
    """The CPU adapter's rows with a GPU adapter's: failing where either fails."""
    out = dict(rows)
    for name, row in more.items():
        base = out.get(name)
        if base is None or not base.ok:
            continue
        if row.ok:
            out[name] = base._replace(message=f"{base.message}; also on {adapter}",
                                      max_abs_err=max(base.max_abs_err, row.max_abs_err),
                                      max_rel_err=max(base.max_rel_err, row.max_rel_err))
        else:
            out[name] = row._replace(message=f"on {adapter}: {row.message}")
    return out


def _fail_all(kernels: list[CheckedKernel], message: str) -> dict:
    """The same failure for every kernel and its batch entry points."""
    rows = {}
    for k in kernels:
        for name in (k.name, f"{k.name}_batch", f"{k.name}_batch_soa", f"{k.name}_vec4"):
            rows[name] = fail_row(k, "wgsl", message)._replace(kernel=name)
    return rows


@in_own_thread
def check(run: Run, kernels: list[CheckedKernel], built, gl) -> dict:
    """The WGSL rows of a folder: naga on the library, then the kernels and the batch entry
    points on every adapter (:func:`devices`)."""
    rel = (run.manifest.get("files") or {}).get("wgsl")
    path = run.folder / str(rel)
    if not path.is_file():
        return _fail_all(kernels, f"WGSL file {rel} missing")
    found, error = devices()
    if error:
        return _fail_all(kernels, error)
    library = path.read_text()
    err = naga_error(found[0][1], library)
    if err:
        return _fail_all(kernels, f"library fails naga: {err}")
    rows: dict = {}
    for i, (adapter, device) in enumerate(found):
        got = {**check_kernels(device, library, kernels, run.alg),
               **check_batches(device, run.folder, library, kernels, run.alg)}
        rows = got if i == 0 else _merge(rows, got, adapter)
    return rows


RUNNER = register_runner(Runner("wgsl", "wgsl", check, run_rank=5, precision="float",
                                batch=True, batch_keys=BATCH_KEYS))

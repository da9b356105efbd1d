"""Verify stage: ``pgagen verify DIR`` runs every emitted kernel in every language against the
reference evaluator.

The folder is described by its ``manifest.json`` (docs/design.md §7).  For every kernel and every
emitted language (and GLSL variant) the verifier

1. draws random inputs that honour the kernel's kinds and assumptions
   (:func:`pgagen.verify.sampling.sample_inputs`), including hard cases (see below);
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
     and inside the generated harness shader (:func:`.run_glsl.glsl_harness`: every
     kernel of the variant in one compute shader); then exactly that harness runs under moderngl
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
failure that names it, never a skip.  :func:`.cli.main_verify` returns 0 iff everything
passed, 1 if something failed and 2 if the folder or the options are unusable.

Speed.  gcc, rustc and glslangValidator run as separate processes in worker threads
(:data:`.toolchain.TOOL_WORKERS`), all started before the samples are drawn; meanwhile the
main thread samples, evaluates the reference once per kernel and precision (shared by
every language), runs the GLSL harnesses and the Python module, and last calls the C and
Rust libraries.
``timings=`` of :func:`.driver.verify_dir` (and bench/bench_verify.py) reports the phases.

Modules: ``model`` (manifest data, report rows), ``sampling``, ``compare``, ``toolchain`` and
``native`` (shared by the runners), one runner per language (``run_c``, ``run_rust``,
``run_glsl``, ``run_python``), ``driver`` (:func:`verify_dir`) and ``cli``.  Mesa/llvmpipe
findings behind the GLSL harness's shape: docs/verification.md.
"""

from pgagen.verify.cli import main_verify
from pgagen.verify.driver import verify_dir
from pgagen.verify.model import VerifyError, VerifyReport, VerifyRow
from pgagen.verify.sampling import divided_inputs, sample_inputs

__all__ = ["main_verify", "verify_dir", "VerifyError", "VerifyReport", "VerifyRow",
           "divided_inputs", "sample_inputs"]

"""Verify stage: reference cases for generated tests — each kernel of a manifest on inputs
drawn by the verifier's sampler (fixed seed), with the reference evaluator's outputs.

:mod:`pgagen.emit.packages` bakes them into a Rust crate's test, so the crate checks itself
with ``cargo test`` and no pgagen at hand.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pgagen.verify.model import (AlgebraInfo, CheckedKernel, TOLERANCES, inputs_of, output_of,
                                 precision)
from pgagen.verify.sampling import prepare


@dataclass
class Case:
    """One kernel call: the inputs (input name -> {field name: value}), the reference's value
    of every output field, and the scale of the tolerance max(1, max |reference|)."""

    kernel: str
    inputs: dict[str, dict[str, float]]
    want: dict[str, float]
    scale: float


def reference_cases(manifest: dict, samples: int, seed: int) -> tuple[list[Case], tuple]:
    """(cases, (rtol, atol)): up to ``samples`` cases per kernel (samples the reference
    cannot evaluate are left out) and the verifier's tolerances for the manifest's scalar."""
    alg = AlgebraInfo.from_manifest(manifest["algebra"])
    prec = precision(manifest)
    kernels = []
    for i, raw in enumerate(manifest["kernels"]):
        blades, fields, _ = output_of(raw)
        kernels.append(CheckedKernel(i, raw["name"], raw["expr"], raw,
                              inputs_of(raw, manifest.get("kinds")), blades, fields))
    prepare(kernels, alg, samples, seed, {prec}, manifest.get("kinds"))
    cases = []
    for k in kernels:
        if k.ref_error:
            continue
        for j in range(k.n):
            if not k.valid[prec][j]:
                continue
            want = k.want[prec][:, j]
            cases.append(Case(
                k.name,
                {i.name: {alg.field(b): float(k.values[i.name][b][j]) for b in i.fields}
                 for i in k.inputs},
                {alg.field(b): float(want[alg.basis.index(b)]) for b in k.out_fields},
                max(1.0, float(np.max(np.abs(want))))))
    return cases, TOLERANCES[prec]

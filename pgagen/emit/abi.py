"""Emit: the one ABI of an emitted library — which type each kind is in every language.

A kind is its ordered blades (storage order, docs/design.md §5).  Kinds with the same blades in a
dimension are ONE type (3D ``line`` = ``bivector`` = ``grade2``), named after the first kind
of :data:`TYPE_NAMES` that has those blades; the other kind names are aliases of it.  So
``exp(log(M))`` and every other chain compose without casts.  A ``scalar`` is a plain number
(C ``double``/``float``, Rust ``f64``/``f32``, GLSL ``float``, Python float or array); every
other kind is a struct (C, GLSL), a ``#[repr(C)]`` struct (Rust) or a ``NamedTuple`` (Python)
with one field per blade, in order (``s`` for the scalar blade).  A unit point keeps its
weight field: ignored on input, 1 on output.  Smaller kinds convert for free to larger ones
whose blades contain theirs (rotor → motor): ``<prefix>_<a>_to_<b>`` / ``From``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pgagen.core.algebra import Algebra
from pgagen.core.kinds import BASE_KINDS, field_name, kind_blades, kind_names
from pgagen.core.targets import RUST, camel
from pgagen.frontend.names import GENERATOR, LOOP_NAMES

#: the kind that names a type, first match wins
TYPE_NAMES = ["point", "direction", "line", "plane", "space", "motor", "rotor", "translator",
              "flector", "multivector", "pseudoscalar", "bivector", "hyperplane", "vector",
              "even", "odd"]


@dataclass
class TypeDef:
    """One struct type of the library."""
    key: str                    # the naming kind (or '<kernel>_out' for a custom output)
    blades: list[str]
    aliases: list[str] = field(default_factory=list)   # other kinds with these blades

    @property
    def fields(self) -> list[str]:
        """The struct fields (blade '1' is 's')."""
        return [field_name(b) for b in self.blades]


@dataclass
class ABI:
    """The types of one library, with their names in each language."""
    prefix: str
    scalar: str                                  # 'double' or 'float'
    types: dict[tuple, TypeDef] = field(default_factory=dict)   # blades -> type
    kind_key: dict[str, str] = field(default_factory=dict)       # kind -> type key

    # -- names ---------------------------------------------------------------------------
    def c(self, kind: str) -> str:
        """C/GLSL type of a kind (the scalar type for 'scalar')."""
        return self.scalar if kind == "scalar" else f"{self.prefix}_{self.kind_key[kind]}"

    def glsl(self, kind: str, scalar: str) -> str:
        """GLSL type of a kind for the given scalar type (float or double)."""
        return scalar if kind == "scalar" else f"{self.prefix}_{self.kind_key[kind]}"

    def rust(self, kind: str) -> str:
        """Rust type of a kind (f32/f64 for a scalar)."""
        if kind == "scalar":
            return "f32" if self.scalar == "float" else "f64"
        return camel(self.kind_key[kind])

    def python(self, kind: str) -> str:
        """Python type of a kind ('float' for a scalar)."""
        return "float" if kind == "scalar" else camel(self.kind_key[kind])

    def type_of(self, kind: str) -> TypeDef:
        """The struct type of a (non-scalar) kind."""
        key = self.kind_key[kind]
        return next(t for t in self.types.values() if t.key == key)

    def is_scalar(self, kind: str) -> bool:
        """True for the scalar kind (a plain number in every language)."""
        return kind == "scalar"

    def conversions(self) -> list[tuple[TypeDef, TypeDef]]:
        """(smaller, larger) type pairs where the larger's blades contain the smaller's."""
        ts = sorted(self.types.values(), key=lambda t: t.key)
        kinds = [t for t in ts if not t.key.endswith(("_out", "_coefs"))]
        return [(a, b) for a in kinds for b in kinds
                if a is not b and set(a.blades) < set(b.blades)]


def build_abi(alg: Algebra, prefix: str, scalar: str,
              used: list[tuple[str | None, list[str], str]]) -> ABI:
    """The ABI of a library whose kernels use ``used``: (kind or None, blades, custom key)
    for every input and output."""
    abi = ABI(prefix, scalar)
    by_blades: dict[tuple, list[str]] = {}
    for k in BASE_KINDS + [n for n in kind_names(alg.d) if n.startswith("grade")]:
        if k == "scalar" or k not in kind_names(alg.d):
            continue
        by_blades.setdefault(tuple(b.name for b in kind_blades(alg, k)), []).append(k)
    for kind, blades, custom in used:
        if kind == "scalar":
            continue
        names = by_blades.get(tuple(blades), [])
        # kinds with the same blades share one type; a custom type (a batch setup struct,
        # an output no kind covers) is its own
        key = tuple(blades) if kind in names else ("custom", custom)
        if key not in abi.types:
            if kind not in names:
                abi.types[key] = TypeDef(custom, list(blades))
            else:
                ranked = [n for n in TYPE_NAMES if n in names] or names
                abi.types[key] = TypeDef(ranked[0], list(blades),
                                         [n for n in names if n != ranked[0]
                                          and not n.startswith("grade")])
        abi.kind_key[kind or custom] = abi.types[key].key
        for n in names:
            abi.kind_key.setdefault(n, abi.types[key].key)
    abi.types = dict(sorted(abi.types.items(), key=lambda kv: kv[1].key))
    return abi


@dataclass
class ParamNames:
    """Source names of a kernel's inputs in one language (Rust parameters are snake_case)."""
    params: dict[str, str]

    @classmethod
    def rust(cls, inputs) -> "ParamNames":
        """snake_case: lower-case names; 'cap_p' for P beside a p; a trailing underscore where
        the lower-case name is reserved in Rust or used by the generated code (R -> r_; the
        identifier rule forbids trailing underscores in user names, so none collides)."""
        lower = [i.name.lower() for i in inputs]
        params = {}
        for i in inputs:
            name = (f"cap_{i.name.lower()}" if lower.count(i.name.lower()) > 1
                    and i.name != i.name.lower() else i.name.lower())
            params[i.name] = name + "_" if name in RUST or name in GENERATOR or \
                name in LOOP_NAMES else name
        return cls(params)

    @classmethod
    def same(cls, inputs) -> "ParamNames":
        """The spec's input names unchanged (C, GLSL, Python)."""
        return cls({i.name: i.name for i in inputs})


def kernel_out_key(kernel) -> str:
    """The type key of a kernel's result: its kind, or '<kernel>_out' for none."""
    return kernel.out_kind or f"{kernel.spec.name}_out"

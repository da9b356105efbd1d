"""The frontend's identifier policy: one rule for every name that reaches emitted code
(docs/design.md §8).

**The rule.**  A library name (prefix), kernel name or input name matches
``[A-Za-z][A-Za-z0-9]*(_[A-Za-z0-9]+)*`` and has at most 63 characters: an ASCII letter,
then letters and digits, with single underscores only *between* them (no leading, trailing
or double underscore: C reserves ``_X``/``__``, C++ and GLSL reserve ``__`` anywhere).  A
name is never a path.  Then, per kind of name:

* **Kernel names** are emitted bare in Rust and Python (``pub fn k``, ``def k``) and with
  the prefix in C and GLSL (``<prefix>_k``).  A kernel name that is a reserved word of Rust
  (strict, reserved and weak keywords) or of Python (keywords, the builtins) gets a
  trailing underscore *in that language*: ``move`` -> ``pub fn move_``, ``def`` -> ``def
  def_``; the manifest records each language's symbol.  The rule's pattern forbids
  trailing underscores, so a renamed symbol never meets a user's name.
* **Input names** keep their spelling in C, GLSL and Python; Rust parameters are their
  snake_case (lower-case) form, with a trailing underscore where that form is reserved in
  Rust or used by the generated code (``R`` -> ``r_``, ``Self`` -> ``self_``).  Input names
  become parameters and are read in the function bodies, so one that is
  reserved anywhere — a word of :data:`RESERVED` in any target language, a generator
  temporary or helper (:data:`GENERATOR`), a blade, a kind, an expression function, or any
  type or function name the library generates — is refused with an error saying why; the
  loops' names (:data:`LOOP_NAMES`: ``n``, ``i``, …) only where the kernel may get loops.
* **Library names / prefixes** become file stems, the Python module and Rust crate name, and
  the start of every C/GLSL symbol: a reserved word, a Rust crate of the toolchain, a Python
  standard-library module (the ``.py`` would shadow it) or a name starting with ``gl`` + ``_``
  is refused.
* **Collisions.**  Every generated name of the library — C/GLSL types and functions (one
  namespace), Rust types, Rust functions, Python functions, the C include guard, the batch
  forms ``<k>_setup``/``<k>_apply``/``<k>_batch``/``<k>_coefs``, the vectorizing forms
  (:data:`VECTOR_FORMS`: ``<k>_soa``, ``<k>_simd``, ``<k>_vec4``, …) and the batch loops' locals
  — is collected per language before anything is written; two equal names, or a generated
  name that is reserved in its language, are refused with both origins named.

The languages' data (which emit kernel names bare, the namespaces and which languages share
one, the forms' namespaces) is in :mod:`pgagen.core.targets`; this module holds the rule.
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass

from pgagen.core.kinds import lookup
from pgagen.core.targets import (BARE_KERNEL_NAMES, CONVERSIONS, FUNCTION_NAMESPACES,
                                 MACRO_NAMESPACE, NAMESPACES, RESERVED, RESERVED_PREFIXES,
                                 TITLES, TYPE_NAMESPACES, VECTOR_FORMS, camel, words)
from pgagen.frontend.expr import ALIASES, FUNCTIONS
from pgagen.frontend.problems import Problems

IDENT_RE = re.compile(r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*\Z")
#: kernel and library names are also Rust function / crate names: snake_case
LOWER_RE = re.compile(r"[a-z][a-z0-9]*(?:_[a-z0-9]+)*\Z")
MAX_LEN = 63
RULE = ("letters, digits and single underscores between them, starting with a letter "
        f"(pattern [A-Za-z][A-Za-z0-9]*(_[A-Za-z0-9]+)*, at most {MAX_LEN} characters)")
LOWER_RULE = ("lower-case letters, digits and single underscores between them, starting "
              f"with a letter (pattern [a-z][a-z0-9]*(_[a-z0-9]+)*, at most {MAX_LEN} "
              "characters)")


class NameError_(Problems):
    """A name refused by the identifier policy (one line per problem); ``problems``: each
    refused name's own line, where one error reports several."""

    def __init__(self, message: str | list[str], problems: list[str] | None = None):
        super().__init__(problems or message)
        if isinstance(message, str) and problems:
            self.args = (message,)

    @property
    def problems(self) -> list[str]:
        """Each problem's line."""
        return self.lines



#: names the generator itself uses inside every function body: the C result ``r``, the
#: compute shader's buffers; every temporary (``_t12``, ``_d12``) and helper (``_np``,
#: ``_out``, ``_ieee``) starts with an underscore, which the rule excludes from user names
GENERATOR = words("r pga_in pga_out PgaIn PgaOut")
#: names the loops of the batch and vectorizing forms use: ``S`` (setup), ``i``, ``n``,
#: ``o`` and ``out``; refused only as inputs of a kernel that may get such forms
#: (:func:`has_loop_forms`), so that ``n`` may name a normal vector
LOOP_NAMES = words("S i n o out")


def has_loop_forms(k: "KernelNames") -> bool:
    """True when kernel k may get a loop over elements: a batch split, or two inputs one of
    which is a versor (the structure-of-arrays and SIMD forms of sandwiches and versor
    products, :mod:`pgagen.emit.forms`)."""
    return k.batch is not None or len(k.inputs) == 2 and any(_is_versor(kd) for kd in k.kinds)


def _is_versor(kind: str) -> bool:
    entry = lookup(kind, 8)             # any dimension: the registry's versor flag
    return entry is not None and entry.versor


def _is_temporary(name: str) -> bool:
    return name.startswith("_")


def check_identifier(name: object, what: str, lower: bool = False) -> str:
    """name if it follows the rule (``lower``: the lower-case rule of kernel and library
    names), else NameError_ naming ``what``."""
    pattern, rule = (LOWER_RE, LOWER_RULE) if lower else (IDENT_RE, RULE)
    if not isinstance(name, str) or not pattern.match(name) or len(name) > MAX_LEN:
        raise NameError_(f"{what} {name!r} is not an identifier: use {rule}")
    return name


def _reserved_in(name: str) -> list[str]:
    return [lang for lang, table in RESERVED.items() if name in table]


def check_prefix(name: object, what: str = "library name") -> str:
    """A library name / prefix: the lower-case rule, and nothing it would shadow or break."""
    check_identifier(name, what, lower=True)
    why = _reserved_in(name)
    if why:
        raise NameError_(f"{what} '{name}' is reserved in "
                         f"{', '.join(TITLES[x] for x in why)}: choose another")
    if name.startswith("gl_") or name == "gl" or name.lower() in _PY_MODULES:
        raise NameError_(f"{what} '{name}' would shadow a GLSL built-in or a Python "
                         "module: choose another")
    return name


_PY_MODULES = frozenset(getattr(sys, "stdlib_module_names", ())) | {"numpy", "pgagen",
                                                                    "sympy", "jinja2"}


def symbol(lang: str, name: str) -> str:
    """The symbol of a bare kernel name in a language that emits it bare (Rust, Python:
    :data:`BARE_KERNEL_NAMES`): a trailing underscore if the name is reserved there (C and
    GLSL symbols carry the prefix and are used unchanged)."""
    if lang in BARE_KERNEL_NAMES and name in RESERVED[lang]:
        return name + "_"
    return name


def renamed(name: str) -> dict[str, str]:
    """{language: symbol} for the languages where kernel ``name`` is renamed."""
    return {lang: symbol(lang, name) for lang in BARE_KERNEL_NAMES
            if symbol(lang, name) != name}


def check_input(name: object, blades: set[str] = frozenset(),
                kinds: set[str] = frozenset()) -> str:
    """An input name: the rule, not reserved anywhere, not a blade, kind or function."""
    check_identifier(name, "input name")
    langs = _reserved_in(name)
    why = [f"reserved in {', '.join(TITLES[x] for x in langs)}"] if langs else []
    if name in GENERATOR:
        why.append("a name the generated code uses")
    if name in blades:
        why.append("a blade of the algebra")
    if name in kinds:
        why.append("a kind")
    if name in FUNCTIONS or name in ALIASES:
        why.append("a function of the expression language")
    if why:
        raise NameError_(f"input name '{name}' is {' and '.join(why)}: choose another")
    return name


@dataclass(frozen=True)
class KernelNames:
    """What the collision check needs of one kernel (before or after compiling)."""
    name: str
    inputs: tuple[str, ...]
    kinds: tuple[str, ...]            # the inputs' kinds (their struct types)
    out_key: str | None = None        # output type key: kind or "<name>_out" (after compile)
    batch: tuple[tuple[str, ...], tuple[str, ...]] | None = None   # (setup, element) inputs


def function_name(space: str, prefix: str, name: str) -> str:
    """A generated function's name in a namespace: ``<prefix>_<name>`` where its names
    carry the prefix, else the name itself."""
    return f"{prefix}_{name}" if NAMESPACES[space].prefixed else name


def type_name(space: str, prefix: str, key: str) -> str:
    """A generated type's name in a namespace: ``<prefix>_<key>`` where its names carry the
    prefix, else the key's CamelCase."""
    return f"{prefix}_{key}" if NAMESPACES[space].prefixed else camel(key)


def kernel_symbol(space: str, prefix: str, name: str) -> str:
    """A kernel's own function in a namespace: prefixed, or bare and renamed where reserved
    in the namespace's language (:func:`symbol`)."""
    if NAMESPACES[space].prefixed:
        return function_name(space, prefix, name)
    return symbol(NAMESPACES[space].languages[0], name)


def _kernel_names(prefix: str, k: "KernelNames") -> list[tuple[str, str, str]]:
    """(namespace, name, origin) of every name kernel k generates: its function, output
    type, vectorizing forms and batch parts."""
    origin = f"kernel '{k.name}'"
    out = [(space, kernel_symbol(space, prefix, k.name), origin)
           for space in FUNCTION_NAMESPACES]
    if k.out_key is not None:
        what = f"the output type of {origin}" if k.out_key.endswith("_out") \
            else f"kind {k.out_key}"
        out += [(space, type_name(space, prefix, k.out_key), what)
                for space in TYPE_NAMESPACES]
    for form, spaces_of in VECTOR_FORMS.items():        # emitted where the kernel has them
        out += [(space, function_name(space, prefix, f"{k.name}_{form}"),
                 f"the {form} form of {origin}") for space in spaces_of]
    if k.batch is not None:
        for part in ("setup", "apply", "batch"):
            out += [(space, function_name(space, prefix, f"{k.name}_{part}"),
                     f"the {part} form of {origin}") for space in FUNCTION_NAMESPACES]
        out += [(space, type_name(space, prefix, f"{k.name}_coefs"),
                 f"the setup type of {origin}") for space in TYPE_NAMESPACES]
    return out


def library_names(prefix: str, kernels: list[KernelNames]) -> dict[str, dict[str, str]]:
    """namespace -> {generated name: its origin} for the whole library; raises NameError_
    with every collision and reserved generated name found (one line each)."""
    spaces: dict[str, dict[str, str]] = {space: {} for space in NAMESPACES}
    found: list[str] = []
    pairs: set[tuple[str, str]] = set()

    def add(space: str, name: str, origin: str) -> None:
        have, ns = spaces[space], NAMESPACES[space]
        if name in have and have[name] != origin:
            if (origin, have[name]) not in pairs:       # one line per pair of origins
                pairs.add((origin, have[name]))
                found.append(f"generated name '{name}' of {origin} collides with "
                             f"{have[name]}: rename one of them")
            return
        taken = frozenset().union(*(RESERVED[lang] for lang in ns.languages))
        if name in taken or any(name.startswith(RESERVED_PREFIXES[lang])
                                for lang in ns.languages if lang in RESERVED_PREFIXES):
            found.append(f"generated name '{name}' of {origin} is reserved in "
                         f"{ns.title}: rename it")
        have[name] = origin

    add(MACRO_NAMESPACE, f"{prefix.upper()}_H", "the C include guard")
    for k in kernels:
        for kind in k.kinds:
            for space in TYPE_NAMESPACES:
                add(space, type_name(space, prefix, kind), f"kind {kind}")
            for block, space in CONVERSIONS.items():     # the GLSL vec4 blocks' conversions
                for way in ("to", "from"):
                    add(space, function_name(space, prefix, f"{kind}_{way}_{block}"),
                        f"the {block} conversion of kind {kind}")
    for k in kernels:
        for space, name, origin in _kernel_names(prefix, k):
            add(space, name, origin)
    globals_ = {n for space in spaces.values() for n in space}
    for k in kernels:
        if has_loop_forms(k):
            found.extend(f"input '{inp}' of kernel '{k.name}' is a name the loops of its "
                         "batch and vectorizing forms use: choose another"
                         for inp in k.inputs if inp in LOOP_NAMES)
        found.extend(f"input '{inp}' of kernel '{k.name}' is also a generated name of the "
                     "library: choose another" for inp in k.inputs if inp in globals_)
        if k.batch is not None:             # the Rust loop binds <element>_i for each element
            locals_ = set(k.inputs) | GENERATOR | LOOP_NAMES
            for e in k.batch[1]:
                loop_var = f"{e.lower()}_i"
                if loop_var in locals_:
                    found.append(f"kernel '{k.name}': the batch loop variable "
                                 f"'{loop_var}' of input '{e}' collides with another "
                                 "name: rename the input")
                locals_.add(loop_var)
    if found:
        raise NameError_(found)
    return spaces


def check_kernels(prefix: str, kernels, batches=()) -> None:
    """The collision check on compiled kernels (:class:`pgagen.optimize.kernel.Kernel`)
    and batch kernels, run before anything is rendered or written."""
    batch_of = {bk.kernel.spec.name: (tuple(bk.setup_inputs), tuple(bk.element))
                for bk in batches}
    rows = []
    for k in kernels:
        inputs = list(k.ctx.inputs.values())
        rows.append(KernelNames(k.spec.name, tuple(i.name for i in inputs),
                                tuple(i.kind for i in inputs),
                                k.out_kind or f"{k.spec.name}_out",
                                batch_of.get(k.spec.name)))
    library_names(prefix, rows)

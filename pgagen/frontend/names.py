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
  type or function name the library generates — is refused with an error saying why.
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
"""

from __future__ import annotations

import re
import sys
from dataclasses import dataclass

from pgagen.frontend.expr import ALIASES, FUNCTIONS

IDENT_RE = re.compile(r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*\Z")
#: kernel and library names are also Rust function / crate names: snake_case
LOWER_RE = re.compile(r"[a-z][a-z0-9]*(?:_[a-z0-9]+)*\Z")
MAX_LEN = 63
RULE = ("letters, digits and single underscores between them, starting with a letter "
        f"(pattern [A-Za-z][A-Za-z0-9]*(_[A-Za-z0-9]+)*, at most {MAX_LEN} characters)")
LOWER_RULE = ("lower-case letters, digits and single underscores between them, starting "
              f"with a letter (pattern [a-z][a-z0-9]*(_[a-z0-9]+)*, at most {MAX_LEN} "
              "characters)")


class NameError_(ValueError):
    """A name refused by the identifier policy (one line)."""


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


#: C99/C11/C23 keywords, C++ keywords and alternative tokens, names of the headers pgagen
#: includes (<math.h>, <stddef.h>) and GNU predefined macros (g++ defines ``linux``, ``unix``)
C = _words("""
auto break case char const continue default do double else enum extern float for goto if
inline int long register restrict return short signed sizeof static struct switch typedef
union unsigned void volatile while _Bool _Complex _Imaginary _Alignas _Alignof _Atomic
_Generic _Noreturn _Static_assert _Thread_local bool true false nullptr static_assert alignas
alignof thread_local typeof typeof_unqual constexpr _BitInt _Decimal32 _Decimal64 _Decimal128
alignas and and_eq asm atomic_cancel atomic_commit atomic_noexcept bitand bitor catch char8_t
char16_t char32_t class compl concept consteval constinit const_cast co_await co_return
co_yield decltype delete dynamic_cast explicit export friend module import mutable namespace
new noexcept not not_eq operator or or_eq private protected public reflexpr
reinterpret_cast requires static_cast synchronized template this throw try typeid typename
using virtual wchar_t xor xor_eq final override
NULL offsetof size_t ptrdiff_t max_align_t nullptr_t float_t double_t HUGE_VAL HUGE_VALF
HUGE_VALL INFINITY NAN FP_INFINITE FP_NAN FP_NORMAL FP_SUBNORMAL FP_ZERO FP_FAST_FMA
FP_FAST_FMAF FP_FAST_FMAL FP_ILOGB0 FP_ILOGBNAN MATH_ERRNO MATH_ERREXCEPT math_errhandling
errno fpclassify isfinite isinf isnan isnormal signbit isgreater isgreaterequal isless
islessequal islessgreater isunordered acos asin atan atan2 cos sin tan acosh asinh atanh cosh
sinh tanh exp exp2 expm1 frexp ilogb ldexp log log10 log1p log2 logb modf scalbn scalbln cbrt
fabs hypot pow sqrt erf erfc lgamma tgamma ceil floor nearbyint rint lrint llrint round lround
llround trunc fmod remainder remquo copysign nan nextafter nexttoward fdim fmax fmin fma
acosf asinf atanf atan2f cosf sinf tanf expf logf powf sqrtf fabsf acosl asinl atanl atan2l
cosl sinl tanl expl logl powl sqrtl fabsl main linux unix i386 assert
M_E M_LOG2E M_LOG10E M_LN2 M_LN10 M_PI M_PI_2 M_PI_4 M_1_PI M_2_PI M_2_SQRTPI M_SQRT2
M_SQRT1_2 M_El M_LOG2El M_LOG10El M_LN2l M_LN10l M_PIl M_PI_2l M_PI_4l M_1_PIl M_2_PIl
M_2_SQRTPIl M_SQRT2l M_SQRT1_2l MAXFLOAT HUGE DOMAIN SING OVERFLOW UNDERFLOW TLOSS PLOSS
X_TLOSS FP_INT_UPWARD FP_INT_DOWNWARD FP_INT_TOWARDZERO FP_INT_TONEARESTFROMZERO
FP_INT_TONEAREST FP_LLOGB0 FP_LLOGBNAN SNAN SNANF SNANL EOF
""")

#: Rust strict, reserved (2015-2024) and weak keywords, prelude patterns, primitive types and
#: the toolchain's crates
RUST = _words("""
as break const continue crate else enum extern false fn for if impl in let loop match mod
move mut pub ref return self Self static struct super trait true type unsafe use where while
async await dyn abstract become box do final macro override priv typeof unsized virtual yield
try gen union macro_rules raw safe
Some None Ok Err Option Result Vec String Box
bool char str i8 i16 i32 i64 i128 isize u8 u16 u32 u64 u128 usize f32 f64
std core alloc proc_macro test
""")

#: GLSL 4.30 / ES 3.10 keywords, reserved words, built-in types and the built-in functions
GLSL = _words("""
attribute const uniform varying buffer shared coherent volatile restrict readonly writeonly
atomic_uint layout centroid flat smooth noperspective patch sample break continue do for while
switch case default if else subroutine in out inout float double int void bool true false
invariant precise discard return lowp mediump highp precision struct uint
vec2 vec3 vec4 dvec2 dvec3 dvec4 bvec2 bvec3 bvec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4
mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4
dmat2 dmat3 dmat4 dmat2x2 dmat2x3 dmat2x4 dmat3x2 dmat3x3 dmat3x4 dmat4x2 dmat4x3 dmat4x4
sampler1D sampler2D sampler3D samplerCube sampler1DShadow sampler2DShadow samplerCubeShadow
sampler1DArray sampler2DArray sampler1DArrayShadow sampler2DArrayShadow isampler1D isampler2D
isampler3D isamplerCube isampler1DArray isampler2DArray usampler1D usampler2D usampler3D
usamplerCube usampler1DArray usampler2DArray sampler2DRect sampler2DRectShadow isampler2DRect
usampler2DRect samplerBuffer isamplerBuffer usamplerBuffer sampler2DMS isampler2DMS
usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray samplerCubeArray
samplerCubeArrayShadow isamplerCubeArray usamplerCubeArray image1D iimage1D uimage1D image2D
iimage2D uimage2D image3D iimage3D uimage3D image2DRect iimage2DRect uimage2DRect imageCube
iimageCube uimageCube imageBuffer iimageBuffer uimageBuffer image1DArray iimage1DArray
uimage1DArray image2DArray iimage2DArray uimage2DArray imageCubeArray iimageCubeArray
uimageCubeArray image2DMS iimage2DMS uimage2DMS image2DMSArray iimage2DMSArray
uimage2DMSArray
common partition active asm class union enum typedef template this resource goto inline
noinline public static extern external interface long short half fixed unsigned superp input
output hvec2 hvec3 hvec4 fvec2 fvec3 fvec4 sampler3DRect filter sizeof cast namespace using
radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log exp2
log2 sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod modf min max clamp
mix step smoothstep isnan isinf fma frexp ldexp length distance dot cross normalize
faceforward reflect refract matrixCompMult outerProduct transpose determinant inverse
lessThan lessThanEqual greaterThan greaterThanEqual equal notEqual any all not main
""")

#: Python keywords (soft ones too) and the builtins
PYTHON = _words("""
False None True and as assert async await break class continue def del elif else except
finally for from global if import in is lambda nonlocal not or pass raise return try while
with yield match case type _
abs aiter all anext any ascii bin bool breakpoint bytearray bytes callable chr classmethod
compile complex copyright credits delattr dict dir divmod enumerate eval exec exit filter
float format frozenset getattr globals hasattr hash help hex id input int isinstance
issubclass iter len license list locals map max memoryview min next object oct open ord pow
print property quit range repr reversed round set setattr slice sorted staticmethod str sum
super tuple vars zip NotImplemented Ellipsis NamedTuple typing numpy np math
""")

RESERVED = {"c": C, "glsl": GLSL, "rust": RUST, "python": PYTHON}
_LANG_NAMES = {"c": "C/C++", "glsl": "GLSL", "rust": "Rust", "python": "Python"}

#: names the generator itself uses inside function bodies: the C result ``r``, the batch
#: loops' ``S`` (setup), ``i``, ``n``, ``o`` and ``out``, the compute shader's buffers; every
#: temporary (``_t12``, ``_d12``) and helper (``_np``, ``_out``, ``_ieee``) starts with an
#: underscore, which the rule excludes from user names
GENERATOR = _words("r S i n o out pga_in pga_out PgaIn PgaOut")


#: the vectorizing forms a kernel may get (emit/batch_forms, simd_forms, simd_linear,
#: glsl_vec4) and the namespaces they take a name in
VECTOR_FORMS = {"soa": ("c", "rust_fn"), "batch_soa": ("c", "rust_fn", "python"),
                "simd": ("c", "rust_fn"), "batch_simd": ("c",), "fold_simd": ("c",),
                "vec4": ("c",), "affine": ("python",)}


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
    return [lang for lang, words in RESERVED.items() if name in words]


def check_prefix(name: object, what: str = "library name") -> str:
    """A library name / prefix: the lower-case rule, and nothing it would shadow or break."""
    check_identifier(name, what, lower=True)
    why = _reserved_in(name)
    if why:
        raise NameError_(f"{what} '{name}' is reserved in "
                         f"{', '.join(_LANG_NAMES[x] for x in why)}: choose another")
    if name.startswith("gl_") or name == "gl" or name.lower() in _PY_MODULES:
        raise NameError_(f"{what} '{name}' would shadow a GLSL built-in or a Python "
                         "module: choose another")
    return name


_PY_MODULES = frozenset(getattr(sys, "stdlib_module_names", ())) | {"numpy", "pgagen",
                                                                    "sympy", "jinja2"}


def symbol(lang: str, name: str) -> str:
    """The symbol of a bare kernel name in Rust or Python: a trailing underscore if the name
    is reserved there (C and GLSL symbols carry the prefix and are used unchanged)."""
    if lang in ("rust", "python") and name in RESERVED[lang]:
        return name + "_"
    return name


def renamed(name: str) -> dict[str, str]:
    """{language: symbol} for the languages where kernel ``name`` is renamed."""
    return {lang: symbol(lang, name) for lang in ("rust", "python")
            if symbol(lang, name) != name}


def check_input(name: object, blades: set[str] = frozenset(),
                kinds: set[str] = frozenset()) -> str:
    """An input name: the rule, not reserved anywhere, not a blade, kind or function."""
    check_identifier(name, "input name")
    langs = _reserved_in(name)
    why = [f"reserved in {', '.join(_LANG_NAMES[x] for x in langs)}"] if langs else []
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


def camel(name: str) -> str:
    """Rust type name of a kind or type key (as the emitter spells it)."""
    return "".join(part[:1].upper() + part[1:] for part in name.split("_") if part)


def _kernel_names(prefix: str, k: "KernelNames") -> list[tuple[str, str, str]]:
    """(namespace, name, origin) of every name kernel k generates: its function, output
    type, vectorizing forms and batch parts."""
    origin = f"kernel '{k.name}'"
    out = [("c", f"{prefix}_{k.name}", origin), ("rust_fn", symbol("rust", k.name), origin),
           ("python", symbol("python", k.name), origin)]
    if k.out_key is not None:
        what = f"the output type of {origin}" if k.out_key.endswith("_out") \
            else f"kind {k.out_key}"
        out += [("c", f"{prefix}_{k.out_key}", what), ("rust_type", camel(k.out_key), what)]
    for form, spaces_of in VECTOR_FORMS.items():        # emitted where the kernel has them
        out += [(space, f"{prefix}_{k.name}_{form}" if space == "c" else f"{k.name}_{form}",
                 f"the {form} form of {origin}") for space in spaces_of]
    if k.batch is not None:
        for part in ("setup", "apply", "batch"):
            out += [(space, f"{prefix}_{k.name}_{part}" if space == "c" else f"{k.name}_{part}",
                     f"the {part} form of {origin}") for space in ("c", "rust_fn", "python")]
        out += [("c", f"{prefix}_{k.name}_coefs", f"the setup type of {origin}"),
                ("rust_type", camel(f"{k.name}_coefs"), f"the setup type of {origin}")]
    return out


def library_names(prefix: str, kernels: list[KernelNames]) -> dict[str, dict[str, str]]:
    """namespace -> {generated name: its origin} for the whole library; raises NameError_
    on any collision or reserved generated name."""
    spaces: dict[str, dict[str, str]] = {"c": {}, "rust_type": {}, "rust_fn": {},
                                         "python": {}}
    lang_of = {"c": "c", "rust_type": "rust", "rust_fn": "rust", "python": "python"}

    def add(space: str, name: str, origin: str) -> None:
        have = spaces[space]
        if name in have and have[name] != origin:
            raise NameError_(f"generated name '{name}' of {origin} collides with "
                             f"{have[name]}: rename one of them")
        words = RESERVED[lang_of[space]] | (GLSL if space == "c" else frozenset())
        if name in words or (space == "c" and name.startswith("gl_")):
            raise NameError_(f"generated name '{name}' of {origin} is reserved in "
                             f"{'C/GLSL' if space == 'c' else lang_of[space]}: rename it")
        have[name] = origin

    add("c", f"{prefix.upper()}_H", "the C include guard")
    for k in kernels:
        for kind in k.kinds:
            add("c", f"{prefix}_{kind}", f"kind {kind}")
            add("rust_type", camel(kind), f"kind {kind}")
            for way in ("to", "from"):      # the GLSL vec4 blocks' conversions
                add("c", f"{prefix}_{kind}_{way}_vec4", f"the vec4 conversion of kind {kind}")
    for k in kernels:
        for space, name, origin in _kernel_names(prefix, k):
            add(space, name, origin)
    globals_ = {n for space in spaces.values() for n in space}
    for k in kernels:
        for inp in k.inputs:
            if inp in globals_:
                raise NameError_(f"input '{inp}' of kernel '{k.name}' is also a generated "
                                 "name of the library: choose another")
        if k.batch is not None:             # the Rust loop binds <element>_i for each element
            locals_ = set(k.inputs) | GENERATOR
            for e in k.batch[1]:
                loop_var = f"{e.lower()}_i"
                if loop_var in locals_:
                    raise NameError_(f"kernel '{k.name}': the batch loop variable "
                                     f"'{loop_var}' of input '{e}' collides with another "
                                     "name: rename the input")
                locals_.add(loop_var)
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

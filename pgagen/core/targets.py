"""Core: the target languages of the emitter, in one place (docs/design.md §7): their names,
titles, output variants (the GLSL float, double and ES libraries), scalar types, reserved
words, and the namespaces of generated names the identifier policy checks (docs/design.md
§8).  CUDA's header carries the C names (its structs and functions are the C header's, made
``__host__ __device__``), so it shares C's namespace as GLSL does.  The frontend (identifier
policy), the emitter's targets (:mod:`pgagen.emit.targets`), verify, serve and the command
line read the language list from here.
"""

from __future__ import annotations

from dataclasses import dataclass

#: the target languages, in emission order
LANGUAGES = ("c", "rust", "glsl", "python", "cuda", "wgsl")
#: the languages of a library that names none (``pgagen gen``, a spec without ``langs``, a
#: service request): those whose verification needs no optional toolchain (CUDA's needs the
#: NVRTC and ptxas wheels, WGSL's wgpu and a Vulkan driver)
DEFAULT_LANGUAGES = ("c", "rust", "glsl", "python")
#: the ready packages ``pgagen build`` can write beside the sources (a target's
#: ``package``, :mod:`pgagen.emit.packages`)
PACKAGES = ("rust", "cmake", "python")
#: the scalar types a library may use
SCALARS = ("float", "double")
#: language -> its title in messages
TITLES = {"c": "C/C++", "glsl": "GLSL", "rust": "Rust", "python": "Python", "cuda": "CUDA",
          "wgsl": "WGSL"}
#: language -> its output variants (the keys of the manifest's "files"); one per language
#: except GLSL: float #version 430, double #version 430, float #version 310 es
VARIANTS = {"c": ("c",), "rust": ("rust",), "glsl": ("glsl", "glsl_double", "glsl_es"),
            "python": ("python",), "cuda": ("cuda",), "wgsl": ("wgsl",)}
#: the GLSL variants (``glsl`` selects all three)
GLSL_VARIANTS = VARIANTS["glsl"]
#: output -> its file name after the library's prefix (``cpp``: the C++ operator header
#: beside the C header; the GLSL batch compute shaders are ``_<kernel>_batch.comp``)
FILE_SUFFIXES = {"c": ".h", "cpp": ".hpp", "rust": ".rs", "glsl": ".glsl",
                 "glsl_double": "_double.glsl", "glsl_es": "_es.glsl", "python": ".py",
                 "cuda": ".cuh", "wgsl": ".wgsl", "wgsl_batch": "_batch.wgsl"}
#: (file suffix, output) of each output with a suffix of its own (a variant like the GLSL
#: double library shares its language's), in the order of FILE_SUFFIXES
PRIMARY_SUFFIXES = tuple((s, o) for o, s in FILE_SUFFIXES.items() if s.startswith("."))

#: output variant -> the scalar type it fixes whatever the library's (GLSL's variants; WGSL
#: is f32: WebGPU has no f64)
FIXED_SCALARS = {"glsl": "float", "glsl_double": "double", "glsl_es": "float",
                 "wgsl": "float"}

#: the calls every GLSL double library has (a kernel calling others is in the float ones only)
DOUBLE_CALLS = frozenset({"sqrt", "abs"})


#: the languages whose kernel symbols are the bare kernel name (``pub fn k``, ``def k``),
#: renamed where reserved there; the others carry the library's prefix (``<prefix>_k``)
BARE_KERNEL_NAMES = ("rust", "python")


@dataclass(frozen=True)
class Namespace:
    """One namespace of generated names (docs/design.md §8): the languages whose reserved
    words it excludes, its title in messages, whether its names carry the library's prefix
    (else bare: a kernel's symbol, a type's CamelCase)."""
    languages: tuple[str, ...]
    title: str
    prefixed: bool


#: the namespaces the collision check fills: C, GLSL, CUDA and WGSL types and functions (one
#: namespace, GLSL, CUDA and WGSL sharing C's), Rust types, Rust functions, Python functions
NAMESPACES = {"c": Namespace(("c", "glsl", "cuda", "wgsl"), "C/GLSL/CUDA/WGSL", True),
              "rust_type": Namespace(("rust",), "rust", False),
              "rust_fn": Namespace(("rust",), "rust", False),
              "python": Namespace(("python",), "python", False)}
#: the namespaces of a kernel's functions (and its batch parts) and of the library's types
FUNCTION_NAMESPACES = ("c", "rust_fn", "python")
TYPE_NAMESPACES = ("c", "rust_type")
#: the namespace of the C header's macros (its include guard ``<PREFIX>_H``)
MACRO_NAMESPACE = "c"
#: language -> the prefix its built-in names take (none may start a generated name)
RESERVED_PREFIXES = {"glsl": "gl_", "wgsl": "__"}
#: the vectorizing forms a kernel may get (the form registry, emit/forms) and the
#: namespaces they take a name in
VECTOR_FORMS = {"soa": ("c", "rust_fn"), "batch_soa": ("c", "rust_fn", "python"),
                "simd": ("c", "rust_fn"), "batch_simd": ("c",), "fold_simd": ("c",),
                "vec4": ("c",), "affine": ("python",),
                "batch_setup": ("c",)}
#: block type -> the namespace of each kind's conversions ``<prefix>_<kind>_{to,from}_<block>``
#: (the GLSL vec4 blocks)
CONVERSIONS = {"vec4": "c"}


def file_name(output: str, prefix: str) -> str:
    """The file of an output (a key of :data:`FILE_SUFFIXES`) in a library of ``prefix``."""
    return prefix + FILE_SUFFIXES[output]


def camel(name: str) -> str:
    """snake_case -> CamelCase (the Rust and Python type name of a kind or type key)."""
    return "".join(part[:1].upper() + part[1:] for part in name.split("_") if part)


def variant_scalar(variant: str, scalar: str) -> str:
    """The scalar type of an output variant in a library of ``scalar`` (GLSL's variants and
    WGSL fix their own, :data:`FIXED_SCALARS`)."""
    return FIXED_SCALARS.get(variant, scalar)


def words(text: str) -> frozenset[str]:
    """The whitespace-separated words of text."""
    return frozenset(text.split())


#: C99/C11/C23 keywords, C++ keywords and alternative tokens, names of the headers pgagen
#: includes (<math.h>, <stddef.h>) and GNU predefined macros (g++ defines ``linux``, ``unix``)
C = words("""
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
RUST = words("""
as break const continue crate else enum extern false fn for if impl in let loop match mod
move mut pub ref return self Self static struct super trait true type unsafe use where while
async await dyn abstract become box do final macro override priv typeof unsized virtual yield
try gen union macro_rules raw safe
Some None Ok Err Option Result Vec String Box
bool char str i8 i16 i32 i64 i128 isize u8 u16 u32 u64 u128 usize f32 f64
std core alloc proc_macro test
""")

#: GLSL 4.30 / ES 3.10 keywords, reserved words, built-in types and the built-in functions
GLSL = words("""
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
PYTHON = words("""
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

#: WGSL (W3C WebGPU Shading Language) keywords, reserved words, predeclared types, type
#: generators, enumerants and built-in functions, and the entry point names the verifier uses
WGSL = words("""
alias break case const const_assert continue continuing default diagnostic discard else
enable false fn for if let loop override requires return struct switch true var while
NULL Self abstract active alignas alignof as asm asm_fragment async attribute auto await
become binding_array cast catch class co_await co_return co_yield coherent column_major
common compile compile_fragment concept const_cast consteval constexpr constinit crate
debugger decltype delete demote demote_to_helper do dynamic_cast enum explicit export
extends extern external fallthrough filter final finally friend from fxgroup get goto
groupshared highp impl implements import inline instanceof interface layout lowp macro
macro_rules match mediump meta mod module move mut mutable namespace new nil noexcept
noinline nointerpolation noperspective null nullptr of operator package packoffset partition
pass patch pixelfragment precise precision premerge priv protected pub public readonly ref
regardless register reinterpret_cast require resource restrict self set shared sizeof smooth
snorm static static_assert static_cast std subroutine super target template this
thread_local throw trait try type typedef typeid typename typeof union unless unorm unsafe
unsized use using varying virtual volatile wgsl where with writeonly yield
bool f16 f32 i32 u32 vec2 vec3 vec4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3
mat4x4 vec2f vec3f vec4f vec2i vec3i vec4i vec2u vec3u vec4u vec2h vec3h vec4h mat2x2f
mat2x3f mat2x4f mat3x2f mat3x3f mat3x4f mat4x2f mat4x3f mat4x4f array atomic ptr sampler
sampler_comparison texture_1d texture_2d texture_2d_array texture_3d texture_cube
texture_cube_array texture_multisampled_2d texture_depth_2d texture_depth_2d_array
texture_depth_cube texture_depth_cube_array texture_depth_multisampled_2d texture_external
texture_storage_1d texture_storage_2d texture_storage_2d_array texture_storage_3d
read write read_write function private workgroup uniform storage handle
abs acos acosh all any arrayLength asin asinh atan atan2 atanh bitcast ceil clamp cos cosh
countLeadingZeros countOneBits countTrailingZeros cross degrees determinant distance dot exp
exp2 extractBits faceForward firstLeadingBit firstTrailingBit floor fma fract frexp
insertBits inverseSqrt ldexp length log log2 max min mix modf normalize pow quantizeToF16
radians reflect refract reverseBits round saturate select sign sin sinh smoothstep sqrt step
tan tanh transpose trunc workgroupBarrier storageBarrier textureBarrier main
""")

#: CUDA C++ beyond C and C++: the execution space and memory qualifiers, the built-in
#: variables and vector types, the device runtime's functions and intrinsics a kernel may
#: meet (CUDA C++ Programming Guide, "C++ Language Extensions"; the math API's names)
CUDA = C | words("""
dim3 threadIdx blockIdx blockDim gridDim warpSize cudaError_t cudaStream_t cudaEvent_t
char1 char2 char3 char4 uchar1 uchar2 uchar3 uchar4 short1 short2 short3 short4 ushort1
ushort2 ushort3 ushort4 int1 int2 int3 int4 uint1 uint2 uint3 uint4 long1 long2 long3 long4
ulong1 ulong2 ulong3 ulong4 longlong1 longlong2 longlong3 longlong4 ulonglong1 ulonglong2
ulonglong3 ulonglong4 float1 float2 float3 float4 double1 double2 double3 double4 half half2
nv_bfloat16 nv_bfloat162 make_float2 make_float3 make_float4 make_double2 make_double3
make_double4 make_int2 make_int3 make_int4 make_uint2 make_uint3 make_uint4
texture surface cudaTextureObject_t cudaSurfaceObject_t printf malloc free memcpy memset
assert clock clock64 atomicAdd atomicSub atomicExch atomicMin atomicMax atomicInc atomicDec
atomicCAS atomicAnd atomicOr atomicXor rsqrt rsqrtf rcbrt rcbrtf rhypot rhypotf sincos sincosf
sincospi sincospif sinpi sinpif cospi cospif norm normf norm3d norm3df norm4d norm4df rnorm
rnormf rnorm3d rnorm3df rnorm4d rnorm4df saturate min max umin umax llmin llmax fminf fmaxf
fmaf fdividef normcdf normcdff erfinv erfinvf exp10 exp10f j0 j1 jn y0 y1 yn cyl_bessel_i0
cyl_bessel_i1 isfinite signbit cudaMalloc cudaFree cudaMemcpy cudaDeviceSynchronize
grid_group thread_block cooperative_groups cub thrust cuda nvcuda
""")

#: language -> the words an identifier must not be in it
RESERVED = {"c": C, "glsl": GLSL, "rust": RUST, "python": PYTHON, "cuda": CUDA, "wgsl": WGSL}

"""Conventions stage: ``pgagen conventions``, sign-convention identities across dimensions
and profiles.

For every dimension d and profile (:mod:`pgagen.core.profiles`) the checks below compute, with the
symbolic engine on exact integer blades (and with the independent reference evaluator for the
numeric ones), the identities of the guided tour (Dorst & De Keninck 2022) and report their signs:

``double_dual``      ⋆⋆S = (−1)^(grade(S)·d) S (eq. 131), undual ∘ dual = 1 (eq. 132)
``join_balanced``    the profile's join against (B* ∧ A*)^(−*) built in the balanced algebra
                     R(d+1, 1) with the reciprocal e0ʳ (e0ʳ·e0 = 1), A* = A ⌋ 𝓘ʳ,
                     𝓘ʳ = Ĩ_d ∧ e0ʳ, X^(−*) = X ⌋ 𝓘 (eq. 30-35); equal in the guided tour (eq. 151)
``join_swap``        A ∨ B = (−1)^((n−a)(n−b)) B ∨ A (eq. 116, Table 3), n = d + 1
``points_swap``      P ∨ Q = −Q ∨ P for points (eq. 116; Lengyel: P ∧ Q = −Q ∧ P)
``point_formula``    the point at p is (1 − e0 p) I_d (eq. 137): its coefficients on the
                     profile's point blades (Lengyel: p + e(d+1), the complement of it)
``common_factor``    (A∧B) ∨ (B∧C) = (A∧B∧C) ∨ B = B ∨ (A∧B∧C) for blades with
                     grade(A∧B∧C) = n (eq. 139)
``pseudoscalar``     𝓘 ∨ A = A = A ∨ 𝓘 (𝓘 the named pseudoscalar, Lengyel's 𝟙)
``reflection``       reflect(V, X) against V X̂ V⁻¹ (eq. 76-77; Table 2's −pXp⁻¹, −XpX⁻¹,
                     XLX⁻¹, −XPX⁻¹ in 3D) for a hyperplane and a point reflector, and the
                     mirrored position of a point reflected in x1 = 0
``rotation``         exp(−φL/2) (the profile's exp and sandwich, reference evaluator) turns the
                     point (1, 0, …) towards +x2 (right-handed about L) for L the meet of the
                     hyperplanes x1 = 0 and x2 = 0 and, in 3D, for L = O ∨ (0, 0, 1)
``engine_reference`` the symbolic engine and the reference evaluator agree on the profile's
                     dual, join and sandwich

Each check is ``pass`` (the guided tour's identity holds), ``differs`` (the profile's published rule
gives other signs — reported, not an error) or ``fail`` (an identity every profile must keep
is broken, a guided-tour-rule profile breaks a guided tour identity, or engine and reference disagree);
``pgagen conventions`` exits with status 1 if any check fails.

``compare(P, Q, d)`` gives, for each geometric operation (meet, join, gp, dual, sandwich), the
sign of Q's result relative to P's by pair of grades where they differ, and the coefficient
map between their kinds (Q coefficient = ± P coefficient) for converting data.

Modules: ``engine`` (exact elements through the symbolic engine), ``balanced`` (the
balanced algebra R(d+1, 1)), ``checks``, ``report`` and ``compare``.
"""

from pgagen.conventions.checks import CHECK_FUNCTIONS, CHECKS, run_checks
from pgagen.conventions.compare import compare, format_compare
from pgagen.conventions.report import format_report, format_summary, parse_dims, report
from pgagen.core.profiles import PROFILES

__all__ = ["CHECKS", "CHECK_FUNCTIONS", "run_checks", "report", "format_report",
           "format_summary", "compare",
           "format_compare", "parse_dims", "PROFILES"]

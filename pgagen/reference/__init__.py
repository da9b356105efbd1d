"""Reference stage: the independent numeric evaluator for PGA R(d,0,1) (numpy only).

This module is what the verifier and the tests trust, so it shares **no** product code with
the symbolic engine (it never imports ``pgagen.core.algebra``, ``pgagen.symbolic.multivector`` or
``pgagen.core.kinds``); it only uses the expression tree of :mod:`pgagen.frontend.expr` and
the operation registry's names and arities (:mod:`pgagen.core.ops`).

Conventions (docs/design.md §2; Dorst & De Keninck, *A Guided Tour to the Plane-Based
Geometric Algebra PGA*):

* Basis vectors e0..ed; the vector with index ``degenerate`` squares to 0, the others to +1
  (guided tour Table 1, eq. 4-5).
* A multivector is a float64 array of shape ``(2**(d+1), *batch)``; the leading axis runs over
  this module's own blade enumeration (grade by grade, ascending index tuples within a grade,
  see :attr:`RefAlgebra.blades`).  Batch dimensions broadcast numpy-style.
* Blade *names* are self-describing: ``"1"`` is the scalar and ``"e"`` + digits is the ordered
  product of those basis vectors, so ``"e021" = e0 e2 e1 = -e012`` and ``"e31" = -e13``.
* Basis-blade products are found by concatenating the two index lists and bubble-sorting them
  (odd-even transposition, vectorised over all pairs), counting the swaps of distinct vectors
  and contracting equal neighbours with the metric.  No bitmask/popcount sign trick is used.

Modules: ``blades`` (basis enumeration, blade products by sorting), ``matrix`` (matrix
inverse, square root and logarithm), ``algebra`` (:class:`RefAlgebra`, the guided tour's rules),
``profiled`` (the other sign-convention profiles, restated from their sources) and
``evaluator`` (expression evaluation: :func:`evaluate`, :func:`evaluate_named`).
"""

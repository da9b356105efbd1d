"""Emit: the targets, one module per language (c, cpp, rust, glsl, python), each defining one
:class:`~pgagen.emit.targets.base.Target`: its printer of the program IR, how a kernel returns
its result, its template rows, files and manifest symbols (docs/design.md §7).  The registry
of them is :mod:`pgagen.emit.targets.registry`.
"""

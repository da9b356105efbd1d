"""Emit: the target registry (docs/design.md §7) — :data:`TARGETS` maps a language's name
to its :class:`~pgagen.emit.targets.base.Target`, in the order of
:data:`pgagen.core.targets.LANGUAGES`; :func:`register` adds one (a plug-in language).
"""

from __future__ import annotations

from pgagen.emit.targets import c, cuda, glsl, python, rust, wgsl
from pgagen.emit.targets.base import Target

#: language name -> its target, in emission order
TARGETS: dict[str, Target] = {}


def register(target: Target) -> Target:
    """Add ``target`` to the registry under its language's name (replacing one of that
    name); returns it."""
    if not target.language:
        raise ValueError("a target needs a language name")
    TARGETS[target.language] = target
    return target


for _module in (c, rust, glsl, python, cuda, wgsl):
    register(_module.TARGET)


def targets_for(langs) -> list[Target]:
    """The registered targets of ``langs``, in registry order."""
    return [t for name, t in TARGETS.items() if name in langs]

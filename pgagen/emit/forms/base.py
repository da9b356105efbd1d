"""Emit: what every kernel form shares (docs/design.md §7) — the base :class:`Form`, what a
target prints of one (:class:`FormPrint`) and how that goes into the manifest.

A form (structure of arrays, explicit SIMD, vec4 blocks) is language-neutral: it says which
kernels get it and what it executes; each target prints it (``Target.print_form``) or has no
such form.  The library asks every registered form of every target
(:mod:`pgagen.emit.forms.registry`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pgagen.emit.manifest import form_entry


@dataclass
class FormPrint:
    """What one target printed of one form: its own files (the manifest's ``files`` key ->
    (file name, text)), the text appended to its library file, and its manifest keys per
    (kernel, form) (the symbol under the language's or variant's name, ``executes`` where
    the target accounts for it)."""
    files: dict[str, tuple[str, str]] = field(default_factory=dict)
    text: str = ""
    symbols: dict[tuple[str, str], dict] = field(default_factory=dict)


class Form:
    """One kernel form: ``name`` and how its prints by the targets join the library."""

    #: the form's name (the registry's key)
    name = ""

    def rows(self, em):
        """The form's language-neutral rows, built once before the targets render
        (``em.form_rows[name]``); none by default."""
        return []

    def add(self, em, data: dict, targets: list) -> dict[str, str]:
        """Print this form by every target of ``targets`` that has it, add the texts to
        ``em.files`` and the entries to the manifest ``data``; returns the form's own files
        (name -> text)."""
        prints = [(t, t.print_form(self.name, em)) for t in targets]
        prints = [(t, p) for t, p in prints if p is not None]
        for _, p in prints:
            merge_symbols(data, p)
        return take_files(em, data, prints)


def take_files(em, data: dict, prints: list) -> dict[str, str]:
    """Append each print's text to its target's library file, record its own files in the
    manifest's ``files``; returns those files (name -> text)."""
    own: dict[str, str] = {}
    for target, p in prints:
        if p.text:
            em.files[em.file_names[target.language]] += p.text
        for key, (name, text) in p.files.items():
            data["files"][key] = name
            own[name] = text
    return own


def merge_symbols(data: dict, p: FormPrint) -> None:
    """Each (kernel, form)'s keys into its manifest "forms" entry: the symbols, and what the
    form executes where no earlier target said so."""
    for (name, form), keys in p.symbols.items():
        entry = form_entry(data, name, form)
        entry.update({k: v for k, v in keys.items() if k != "executes"})
        if "executes" in keys:
            entry.setdefault("executes", keys["executes"])

"""rustfmt item by item (pgagen.emit.targets.rust_format, docs/design.md §15): the pieces,
formatted apart and joined, are byte for byte rustfmt's layout of the whole file; a second
formatting reads every piece from the disk cache and starts no rustfmt; a changed item is
the only one formatted again."""

from __future__ import annotations

import shutil

import pytest

from pgagen.emit.library import render_library
from pgagen.emit.targets import rust_format
from pgagen.frontend.spec import kernel_spec
from pgagen.optimize.kernel import compile_kernel

pytestmark = pytest.mark.skipif(shutil.which("rustfmt") is None, reason="needs rustfmt")

KERNELS = (("motor_on_point", "M >> P", ["M:motor", "P:point"]),
           ("join_points", "P & Q", ["P:point", "Q:point"]),
           ("exp_line", "exp(B)", ["B:line"]),
           ("gp_motor_motor", "A * B", ["A:motor", "B:motor"]))


@pytest.fixture(scope="module")
def raw() -> str:
    """A library's Rust file as pgagen writes it before rustfmt."""
    kernels = [compile_kernel(kernel_spec(n, e, 3, ins, [])) for n, e, ins in KERNELS]
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(rust_format, "formatted", lambda text: text)
        return render_library(kernels, "pgar", ["rust"], "double", "test")["pgar.rs"]


@pytest.fixture
def runs(monkeypatch, tmp_path) -> list[str]:
    """The texts handed to rustfmt, with the disk cache in a fresh folder."""
    monkeypatch.setenv("PGAGEN_CACHE_DIR", str(tmp_path))
    seen: list[str] = []
    run = rust_format._Processes.run

    def counted(self, exe, text):
        seen.append(text)
        return run(self, exe, text)
    monkeypatch.setattr(rust_format._Processes, "run", counted)
    return seen


def test_pieces_give_the_layout_of_the_whole_file(raw, runs):
    whole = rust_format._run(shutil.which("rustfmt"), raw)
    assert whole is not None and whole != raw
    assert len(rust_format.items(raw)) > 20
    assert rust_format.formatted(raw) == whole


def test_a_second_formatting_reads_every_piece_back(raw, runs):
    first = rust_format.formatted(raw)
    runs.clear()
    assert rust_format.formatted(raw) == first
    assert runs == []


def test_a_changed_item_is_the_only_one_formatted_again(raw, runs):
    rust_format.formatted(raw)
    runs.clear()
    changed = raw.replace("pub fn join_points(", "pub fn  join_points(", 1)
    assert changed != raw
    got = rust_format.formatted(changed)
    assert len(runs) == 1 and "join_points" in runs[0]
    assert rust_format.items(runs[0]) == \
        [p for p in rust_format.items(changed) if "pub fn  join_points(" in p]
    assert got == rust_format.formatted(raw)       # rustfmt drops the extra blank

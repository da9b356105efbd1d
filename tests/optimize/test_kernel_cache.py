"""The disk cache of compiled kernels (pgagen.optimize.kernel_cache, docs/design.md §15): a
second build reads every kernel back and writes the same bytes as a build without the
cache; a changed kernel is the only one derived again; a damaged or foreign entry is
ignored and the kernel derived again; a folder others may write is not used."""

from __future__ import annotations

import os
import pickle

import pytest

from pgagen import build
from pgagen.core import cache as disk
from pgagen.frontend.spec import load_spec
from pgagen.optimize import kernel_cache
from pgagen.optimize.kernel_cache import NAMESPACE, KernelCache, request_key

SPEC = """[library]
name = "cached"
dim = 3
langs = ["c", "python"]
out = "cached"

[[kernel]]
name = "motor_on_point"
expr = "M >> P"
in = ["M:motor", "P:point"]
assume = ["M:normalized", "P:unit"]
batch = true

[[kernel]]
name = "join_points"
expr = "P & Q"
in = ["P:point", "Q:point"]

[[kernel]]
name = "log_motor"
expr = "log(M)"
in = ["M:motor"]
assume = ["M:normalized"]

[[products]]
ops = ["gp"]
kinds = ["rotor", "translator"]
"""


@pytest.fixture
def derivations(monkeypatch) -> list[str]:
    """The names of the kernels derived (build._compile called), in order."""
    seen: list[str] = []
    compile_one = build._compile

    def counted(item):
        seen.append(item[0].name)
        return compile_one(item)
    monkeypatch.setattr(build, "_compile", counted)
    return seen


def _files(tmp_path, text: str, cache: KernelCache | None) -> dict[str, str]:
    path = tmp_path / "spec.toml"
    path.write_text(text)
    files, _ = build.library_files(load_spec(path), "build spec.toml", jobs=1, cache=cache)
    return files


def test_second_build_reads_every_kernel_back_with_the_same_bytes(tmp_path, derivations,
                                                                monkeypatch):
    splits: list[str] = []
    split = kernel_cache.compile_batch

    def counted(spec, *args, **kw):
        splits.append(spec.name)
        return split(spec, *args, **kw)
    monkeypatch.setattr(kernel_cache, "compile_batch", counted)
    cache = KernelCache(tmp_path / "cache")
    first = _files(tmp_path, SPEC, cache)
    n = len(derivations)
    assert n == 7 and cache.misses == n and cache.hits == 0
    assert len(list((tmp_path / "cache" / NAMESPACE).glob("*.bin"))) == n
    assert splits == ["motor_on_point"]
    second = _files(tmp_path, SPEC, cache)
    assert len(derivations) == n                       # nothing derived again
    assert cache.hits == n and splits == ["motor_on_point"]    # the batch split read back
    assert second == first
    spec = load_spec(_write(tmp_path, SPEC)).kernels[0][0]
    kernel, _ = cache.load(spec)                  # the derivation's working memory left out
    assert kernel.derivation.ctx.memo == {} and kernel.program.ctx.memo == {}
    assert _files(tmp_path, SPEC, None) == first       # the cache changes no byte


def test_a_changed_kernel_is_the_only_one_derived(tmp_path, derivations):
    cache = KernelCache(tmp_path / "cache")
    _files(tmp_path, SPEC, cache)
    changed = SPEC.replace('expr = "P & Q"', 'expr = "Q & P"')
    derivations.clear()
    got = _files(tmp_path, changed, cache)
    assert derivations == ["join_points"]
    fresh = _files(tmp_path, changed, None)
    assert got == fresh and "Q & P" in got["manifest.json"]


def _entry(cache_dir, spec_text: str, tmp_path, name: str):
    spec = next(s for s, _ in load_spec(_write(tmp_path, spec_text)).kernels if s.name == name)
    return cache_dir / NAMESPACE / f"{request_key(spec)}.bin"


def _write(tmp_path, text: str):
    path = tmp_path / "spec.toml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("damage", ["truncated", "flipped", "foreign"])
def test_a_damaged_entry_is_derived_again(tmp_path, derivations, damage):
    folder = tmp_path / "cache"
    cache = KernelCache(folder)
    first = _files(tmp_path, SPEC, cache)
    entry = _entry(folder, SPEC, tmp_path, "log_motor")
    data = entry.read_bytes()
    if damage == "truncated":
        entry.write_bytes(data[: len(data) // 2])
    elif damage == "flipped":
        entry.write_bytes(data[:-10] + bytes([data[-10] ^ 1]) + data[-9:])
    else:           # a well-formed entry of another request: the key inside differs
        payload = pickle.dumps(("0" * 64, None, "some other kernel's error"))
        disk.store_bytes(NAMESPACE, entry.stem, payload, folder)
    derivations.clear()
    again = _files(tmp_path, SPEC, cache)
    assert derivations == ["log_motor"]
    assert again == first
    assert entry.read_bytes() == data                  # stored again, as it was


def test_a_folder_others_may_write_is_not_used(tmp_path, derivations):
    folder = tmp_path / "cache"
    folder.mkdir()
    os.chmod(folder, 0o777)
    cache = KernelCache(folder)
    _files(tmp_path, SPEC, cache)
    _files(tmp_path, SPEC, cache)
    assert cache.hits == 0 and len(derivations) == 14
    assert not list(folder.rglob("*.bin"))


def test_errors_are_kept_and_budget_errors_are_not(tmp_path):
    cache = KernelCache(tmp_path / "cache")
    bad = SPEC + '[[kernel]]\nname = "bad"\nexpr = "log(M)"\nin = ["M:motor"]\n'
    for _ in range(2):
        with pytest.raises(build.SpecError, match="kernel 'bad'"):
            _files(tmp_path, bad, cache)
    assert cache.hits == 8                              # the error read back too
    spec = load_spec(_write(tmp_path, SPEC)).kernels[0][0]
    cache.store(spec, (None, "\0time budget of 1 s exceeded"))     # not kept
    assert cache.load(spec)[0] is not None

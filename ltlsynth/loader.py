"""Load a specification file, choosing the parser by the file's suffix.

>>> sorted(LOADERS)
['.slugsin', '.spec', '.structuredslugs', '.structureslugs']

Other formats register themselves with :func:`register_loader` (for example
LTLMoP's ``.spec``). A missing file raises :class:`FileNotFoundError`; anything
wrong with a file's contents raises :class:`~ltlsynth.errors.SpecError`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from ltlsynth.errors import Pos, SpecError
from ltlsynth.slugsin import read_slugsin
from ltlsynth.spec import Spec
from ltlsynth.structuredslugs import read_structuredslugs

__all__ = ["LOADERS", "load_spec", "read_text", "register_loader"]

Loader = Callable[[Path], Spec]


def read_ltlmop(path: Path) -> Spec:
    """An LTLMoP project (``.spec``); imported on first use, since maps need shapely and lark."""
    from ltlsynth.ltlmop import load

    return load(path)


#: suffix (lower case, with the dot) -> loader; ``.structureslugs`` is a misspelling
#: that occurs in slugs' own examples.
LOADERS: dict[str, Loader] = {
    ".structuredslugs": read_structuredslugs,
    ".structureslugs": read_structuredslugs,
    ".slugsin": read_slugsin,
    ".spec": read_ltlmop,
}


def register_loader(suffix: str, loader: Loader) -> None:
    """Make :func:`load_spec` read files ending in ``suffix`` (e.g. ``".spec"``) with ``loader``."""
    if not suffix.startswith("."):
        suffix = "." + suffix
    LOADERS[suffix.lower()] = loader


def load_spec(path: str | Path) -> Spec:
    """The checked specification in the file at ``path``; its suffix picks the format."""
    path = Path(path)
    loader = LOADERS.get(path.suffix.lower())
    if loader is None:
        known = ", ".join(sorted(LOADERS))
        raise SpecError(f"unknown specification format {path.suffix or '(no suffix)'!r}; "
                        f"expected one of {known}", file=str(path))
    return loader(path)


def read_text(path: str | Path) -> str:
    """The UTF-8 text of a file; a byte that is not UTF-8 is a :class:`SpecError` at its place."""
    data = Path(path).read_bytes()
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[: exc.start]
        line = before.count(b"\n") + 1
        col = len(before) - (before.rfind(b"\n") + 1) + 1
        raise SpecError(f"byte 0x{data[exc.start]:02x} is not UTF-8 text",
                        Pos(line, col, str(path))) from None

"""OpenFOAM dictionary and field files: pycolloid's own writer and reader.

No PyFoam or foamlib: :func:`dumps` is one ``match`` over Python value types,
so every syntax rule the writer knows is visible in one place, and the reader
is a small recursive-descent parser that hands the bulk of big numeric lists
to NumPy.  The syntax is OpenFOAM v1912's (``ISstream.C``, ``UListIO.C``,
``particleIO.C``, ``IOPosition.C``).

Python value            OpenFOAM text
======================  ==================================================
``dict``                ``key value;`` entries, ``key { ... }`` sub-dicts
``list`` / ``tuple``    ``(a b c)``; a 3-tuple of numbers is a vector
``numpy.ndarray``       1-D: ``(a b c)``; N x k: ``((x y z) (x y z) ...)``
``bool``                ``true`` / ``false``
``int`` / ``float``     ``1`` / ``1.5``, ``1e-06``: ``repr``
``str``                 a word if it is a valid word, else ``"quoted"``
``Word`` / ``String``   force a word / a quoted string
``Tokens``              several values in one entry: ``Gauss linear``
``DimensionSet``        ``[0 2 -1 0 0 0 0]``
``Dimensioned``         ``nu [0 2 -1 0 0 0 0] 1e-06``
``Uniform``             ``uniform 0`` / ``uniform (0 0 0)``
``NonUniform``          ``nonuniform List<scalar> N(...)`` (vector, label, ...)
``None``                an entry without value: ``key;``

Rules the writer enforces, each because OpenFOAM v1912 would otherwise
misread or abort: floats are finite and 0 or 1e-300 < |x| <= 1e300
(``ScalarRead``); every float text reads back as exactly the same double,
in Python and in OpenFOAM, whose strtold-then-cast reader needs a few
more digits than ``repr`` for about 1 value in 10,000 (``_exact_texts``);
keywords are words, or :class:`String` for a quoted keyword (OpenFOAM
treats those as regular expressions) without whitespace or quotes;
strings hold at most 1024 characters.  A label just before a list reads
as that list's length (``3 (1 2 3)``), in OpenFOAM as here, unless the
count does not match (blockMesh's ``arc 1 5 (1 0 0)``).

The reader (:func:`loads`, :func:`read_foam_file`) parses that and real
OpenFOAM output: ``//`` and ``/* */`` comments; words with parentheses
(``div(phi,U)``); quoted strings (``\\"`` escapes); counted lists ``N(...)``,
the uniform-list shorthand ``N{value}``; ``uniform`` / ``nonuniform List<T>``
fields; lagrangian field files (``scalarField``, ``vectorField``,
``labelField``); the cloud ``positions`` file (old plain format
``N ( (x y z) celli ... )``) and ``coordinates`` file (barycentric
``(a b c d) celli tetFacei tetPti``); ``format binary`` files, whose
contiguous lists are raw bytes ``N(<bytes>)`` sized by the header's
``arch "LSB;label=32;scalar=64"`` (binary cloud files hold one
``(<bytes>)`` record per particle: position and celli, 28 bytes, or
coordinates, celli, tetFacei and tetPti, 44 bytes); and gzip-compressed
``*.gz`` files.  ``#include`` and other ``#`` directives are not supported.

What the reader returns: dicts for dictionaries; words as ``str`` (``$var``
as :class:`Word`), quoted strings as :class:`String` (a ``str``); ``true``
and ``false`` as ``bool`` (other switch words such as ``on`` stay ``str``);
numeric lists as NumPy arrays, ``float64`` if any element is written as a
float and ``int64`` otherwise (binary labels are widened to ``int64`` too),
lists of equal-length numeric lists as 2-D arrays; other lists as Python
lists; an entry of several values as :class:`Tokens`, or as
:class:`Dimensioned` / :class:`Uniform` / :class:`NonUniform` when it has
that shape.  Errors are :class:`pycolloid.errors.FoamFileError` naming the
file, the line and what was expected.
"""

from __future__ import annotations

import gzip
import math
import os
import re
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple, TypeVar

import numpy as np

from pycolloid.errors import FoamFileError

__all__ = [
    "Coordinates",
    "DimensionSet",
    "Dimensioned",
    "NonUniform",
    "Positions",
    "String",
    "Tokens",
    "Uniform",
    "Word",
    "dumps",
    "foam_file_text",
    "loads",
    "read_coordinates",
    "read_foam_file",
    "read_lagrangian_field",
    "read_positions",
    "write_foam_file",
    "write_lagrangian_field",
    "write_positions",
]

# Debian's OpenFOAM v1912 is built with 32-bit labels and double scalars.
ARCH = "LSB;label=32;scalar=64"

# --------------------------------------------------------------------------
# Value types
# --------------------------------------------------------------------------


class Word(str):
    """A string written as an OpenFOAM word (never quoted); invalid words raise."""

    __slots__ = ()


class String(str):
    """A string written in double quotes; the reader returns quoted strings as this."""

    __slots__ = ()


_TokensT = TypeVar("_TokensT", bound="Tokens")
_DimsT = TypeVar("_DimsT", bound="DimensionSet")


class Tokens(tuple):  # type: ignore[type-arg]
    """Several values in one entry, written space-separated: ``Gauss linear``."""

    __slots__ = ()

    def __new__(cls: type[_TokensT], *items: Any) -> _TokensT:  # noqa: PYI019 (no typing.Self in 3.10)
        return super().__new__(cls, items)

    def __getnewargs__(self) -> tuple[Any, ...]:
        return tuple(self)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, tuple) and _equal(tuple(self), tuple(other))

    def __ne__(self, other: object) -> bool:
        return not self == other

    __hash__ = tuple.__hash__

    def __repr__(self) -> str:
        return f"Tokens{tuple.__repr__(self)}"


class DimensionSet(tuple):  # type: ignore[type-arg]
    """Exponents of mass, length, time, temperature, moles, current, luminosity.

    Missing trailing exponents are 0: ``DimensionSet(0, 2, -1)`` is m^2/s.
    """

    __slots__ = ()

    def __new__(cls: type[_DimsT], *exponents: float | Sequence[float]) -> _DimsT:  # noqa: PYI019
        if len(exponents) == 1 and isinstance(exponents[0], (list, tuple, np.ndarray)):
            exponents = tuple(exponents[0])
        if not 1 <= len(exponents) <= 7:
            raise FoamFileError(f"a dimension set has 1 to 7 exponents, got {len(exponents)}")
        values: list[float] = []
        for e in exponents:
            if isinstance(e, (bool, np.bool_)) or not isinstance(e, (int, float, np.number)):
                raise FoamFileError(f"dimension exponents must be numbers, got {e!r}")
            values.append(int(e) if float(e).is_integer() else float(e))
        return super().__new__(cls, values + [0] * (7 - len(values)))

    def __repr__(self) -> str:
        return f"DimensionSet{tuple.__repr__(self)}"


@dataclass(frozen=True, eq=False)
class Dimensioned:
    """A dimensioned constant: ``name [dims] value``; ``name=None`` writes ``[dims] value``."""

    name: str | None
    dims: DimensionSet | tuple[float, ...] | list[float]
    value: Any

    def __post_init__(self) -> None:
        if not isinstance(self.dims, DimensionSet):
            object.__setattr__(self, "dims", DimensionSet(*self.dims))

    def __eq__(self, other: object) -> bool:
        return (
            isinstance(other, Dimensioned)
            and self.name == other.name
            and tuple(self.dims) == tuple(other.dims)
            and _equal(self.value, other.value)
        )


@dataclass(frozen=True, eq=False)
class Uniform:
    """A uniform field value: ``uniform 0`` or ``uniform (0 0 0)``."""

    value: Any

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Uniform) and _equal(self.value, other.value)


@dataclass(frozen=True, eq=False)
class NonUniform:
    """A non-uniform field: ``nonuniform List<scalar|vector|label|...> N(...)``.

    The element type follows the array: integers are labels, a 1-D float
    array is scalars, N x 3 vectors (N x 2 vector2D, N x 6 symmTensor,
    N x 9 tensor).
    """

    values: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "values", np.asarray(self.values))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, NonUniform) and _equal(self.values, other.values)


class Positions(NamedTuple):
    """A cloud's ``positions`` file (old plain format)."""

    points: np.ndarray  #: (N, 3) float64
    cells: np.ndarray  #: (N,) int64, -1 = "search for the cell"


class Coordinates(NamedTuple):
    """A cloud's ``coordinates`` file (barycentric, v1712 and later)."""

    barycentric: np.ndarray  #: (N, 4) float64
    cells: np.ndarray  #: (N,) int64
    tet_faces: np.ndarray  #: (N,) int64
    tet_points: np.ndarray  #: (N,) int64


def _equal(a: Any, b: Any) -> bool:
    """Structural equality that treats arrays, lists and tuples as sequences."""
    if isinstance(a, dict) or isinstance(b, dict):
        return (
            isinstance(a, dict)
            and isinstance(b, dict)
            and a.keys() == b.keys()
            and all(_equal(a[k], b[k]) for k in a)
        )
    seq = (list, tuple, np.ndarray)
    if isinstance(a, seq) or isinstance(b, seq):
        if not (isinstance(a, seq) and isinstance(b, seq)):
            return False
        if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
            try:
                aa, bb = np.asarray(a), np.asarray(b)
                if aa.dtype != object and bb.dtype != object:
                    return aa.size == bb.size == 0 or (
                        aa.shape == bb.shape and bool(np.array_equal(aa, bb))
                    )
            except ValueError:
                pass
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    return bool(a == b)


# --------------------------------------------------------------------------
# Writer
# --------------------------------------------------------------------------

# A word may not start with what the tokenizer takes for punctuation, a
# number, a string or a directive, and may not contain what ends a word
# (word::valid); parentheses must balance (ISstream::read(word&)).
_WORD_FIRST_BAD = set(";(){}[]:,=+*/\"'#$-.0123456789")
_WORD_CHARS_RE = re.compile(r"[^\s\"'/;{}]+\Z")
_MAX_TOKEN = 1024  # ISstream's buffer: longer words and strings are fatal


def _is_word(s: str) -> bool:
    if not s or s[0] in _WORD_FIRST_BAD or not _WORD_CHARS_RE.match(s) or len(s) > _MAX_TOKEN:
        return False
    depth = 0
    for c in s:
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth < 0:
                return False
    return depth == 0


def _word(s: str) -> str:
    ok = _is_word(s[1:]) if s[:1] == "$" else _is_word(s)
    if not ok:
        raise FoamFileError(f"{s!r} is not a valid OpenFOAM word (use String to quote it)")
    return s


def _quote(s: str) -> str:
    # ISstream::read(string&): a backslash escapes '"' and a newline (and is
    # dropped); any other backslash is kept. So a run of backslashes just
    # before '"', a newline or the closing quote must have even length.
    if len(s) > _MAX_TOKEN:
        raise FoamFileError(f"OpenFOAM reads strings of at most {_MAX_TOKEN} characters")
    if re.search(r'(?<!\\)(?:\\\\)*\\(?=["\n]|\Z)', s):
        raise FoamFileError(f"{s!r}: a string cannot hold an odd run of backslashes before '\"', a newline or its end")
    return '"' + s.replace('"', '\\"').replace("\n", "\\\n") + '"'


# v1912 ScalarRead: |x| > VGREAT is fatal, |x| <= VSMALL (subnormals too) reads as 0.
_VGREAT = 1e300
_VSMALL = 1e-300
_RANGE = "OpenFOAM reads 0 and magnitudes above 1e-300 up to 1e300 only"


def _exact_texts(values: np.ndarray, texts: list[str]) -> list[str]:
    """Make every text read back as exactly its double in OpenFOAM too.

    repr() is the shortest text that a correctly rounding reader maps back
    to the same double, but v1912 reads numbers with strtold and then casts
    to double: the double rounding misses by one ulp for about 1 value in
    10,000.  NumPy's longdouble parser is the same strtold, so those few are
    found here and written with more digits (the fewest that both read).
    """
    back = np.array(texts, dtype=np.longdouble).astype(np.float64)
    for i in np.flatnonzero(back != values).tolist():
        v = float(values[i])
        for digits in range(17, 26):
            t = f"{v:.{digits}g}"
            if float(np.longdouble(t)) == v and float(t) == v:
                texts[i] = t
                break
    return texts


def _float(x: float) -> str:
    if not math.isfinite(x):
        raise FoamFileError(f"cannot write {x!r}: OpenFOAM files hold finite numbers only")
    if x != 0 and not _VSMALL < abs(x) <= _VGREAT:
        raise FoamFileError(f"cannot write {x!r}: {_RANGE}")
    return _exact_texts(np.array([x]), [repr(float(x))])[0]


def _key(k: Any) -> str:
    if not isinstance(k, str):
        raise FoamFileError(f"dictionary keys must be strings, got {k!r}")
    if isinstance(k, String):  # a quoted keyword is a regular expression to OpenFOAM
        if re.search(r"[\s\"']", k):
            # OpenFOAM names sub-entries like files: Debian's debug switch
            # fileName 2 makes whitespace or quotes in a keyword fatal.
            raise FoamFileError(f"keyword {k!r}: OpenFOAM keywords cannot hold whitespace or quotes")
        return _quote(k)
    if k[:1] == "$" or isinstance(k, Word):
        return _word(k)
    if not _is_word(k):
        raise FoamFileError(
            f"keyword {k!r} is not an OpenFOAM word; pass String({k!r}) for a quoted (regular expression) keyword"
        )
    return k


def _array_items(a: np.ndarray) -> list[str]:
    """Text of every element of a numeric array, in C order."""
    if a.dtype.kind == "b":
        return ["true" if v else "false" for v in a.ravel().tolist()]
    if a.dtype.kind in "iu":
        return [str(v) for v in a.ravel().tolist()]
    if a.dtype.kind == "f":
        if not np.isfinite(a).all():
            raise FoamFileError("cannot write an array holding nan or inf: OpenFOAM files hold finite numbers only")
        mag = np.abs(a)
        bad = (mag > _VGREAT) | ((mag <= _VSMALL) & (a != 0))
        if bad.any():
            raise FoamFileError(f"cannot write {a[bad].flat[0]!r} in an array: {_RANGE}")
        flat = a.ravel().astype(np.float64)
        return _exact_texts(flat, [repr(v) for v in flat.tolist()])
    raise FoamFileError(f"cannot write a numpy array of dtype {a.dtype}")


def _rows(a: np.ndarray) -> list[str]:
    """One text per row: numbers for 1-D, ``(x y z)`` for 2-D arrays."""
    items = _array_items(a)
    if a.ndim == 1:
        return items
    if a.ndim != 2:
        raise FoamFileError(f"cannot write a {a.ndim}-D array (1-D or N x k only)")
    k = a.shape[1]
    it = iter(items)
    return ["(" + " ".join(row) + ")" for row in zip(*[it] * k)]


# Element type of a field list: (name, components) by array shape.
_FIELD_KINDS = {1: "scalar", 2: "vector2D", 3: "vector", 6: "symmTensor", 9: "tensor"}


def _field_kind(a: np.ndarray) -> str:
    if a.dtype.kind in "iu" and a.ndim == 1:
        return "label"
    if a.dtype.kind not in "iuf" or a.ndim not in (1, 2):
        raise FoamFileError(f"a field is a 1-D or N x k numeric array, got dtype {a.dtype}, shape {a.shape}")
    k = 1 if a.ndim == 1 else a.shape[1]
    if k not in _FIELD_KINDS or (a.ndim == 2 and k == 1):
        raise FoamFileError(f"no OpenFOAM field type has {k} components (shape {a.shape})")
    return _FIELD_KINDS[k]


def _raw_text(b: bytes) -> str:
    # Raw bytes travel inside the text as surrogate escapes; the file writer
    # encodes with 'surrogateescape', which restores them byte for byte.
    return b.decode("ascii", "surrogateescape")


def _field_list(a: np.ndarray, kind: str, binary: bool) -> str:
    """``N(...)`` as OpenFOAM's UList::writeList writes it (short lists inline)."""
    n = len(a)
    if binary:
        if n == 0:
            return "0"
        if kind == "label":
            if a.size and (a.min() < -(2**31) or a.max() >= 2**31):
                raise FoamFileError("labels do not fit the 32-bit labels of label=32")
            raw = a.astype("<i4").tobytes()
        else:
            if not np.isfinite(a).all():
                raise FoamFileError("cannot write nan or inf: OpenFOAM files hold finite numbers only")
            raw = np.ascontiguousarray(a, dtype="<f8").tobytes()
        return f"\n{n}\n({_raw_text(raw)})"
    rows = _rows(a)
    if n <= 10:
        return f"{n}(" + " ".join(rows) + ")"
    return f"\n{n}\n(\n" + "\n".join(rows) + "\n)\n"


def _block(d: dict[Any, Any], indent: int, binary: bool) -> str:
    pad = " " * indent
    return "{\n" + _dumps(d, indent + 4, binary) + pad + "}"


def _dumps(value: Any, indent: int, binary: bool) -> str:
    """The writer: one case per Python value type (see the module docstring)."""
    pad = " " * indent
    match value:
        case dict():
            out = []
            for k, v in value.items():
                if k is None:  # a bare value, as loads returns a list file's body
                    out.append(pad + _dumps(v, indent, binary) + "\n")
                    continue
                key = _key(k)
                if isinstance(v, dict):
                    out.append(f"{pad}{key}\n{pad}{_block(v, indent, binary)}\n")
                elif v is None:
                    out.append(f"{pad}{key};\n")
                else:
                    text = _dumps(v, indent, binary)
                    if text.startswith("(\n"):  # a long list: OpenFOAM style
                        out.append(f"{pad}{key}\n{pad}{text};\n")
                    else:
                        out.append(f"{pad}{key}{' ' * max(1, 12 - len(key))}{text};\n")
            return "".join(out)
        case Tokens():
            return " ".join(_block(v, indent, binary) if isinstance(v, dict) else _dumps(v, indent, binary) for v in value)
        case DimensionSet():
            return "[" + " ".join(_dumps(e, indent, binary) for e in value) + "]"
        case Dimensioned(name=name, dims=dims, value=v):
            head = "" if name is None else _word(name) + " "
            return f"{head}{_dumps(dims, indent, binary)} {_dumps(v, indent, binary)}"
        case Uniform(value=v):
            return "uniform " + _dumps(v, indent, binary)
        case NonUniform(values=a):
            kind = _field_kind(a)
            body = _field_list(a, kind, binary)
            return f"nonuniform List<{kind}>" + ("" if body.startswith("\n") else " ") + body
        case bool() | np.bool_():
            return "true" if value else "false"
        case int() | np.integer():
            return str(int(value))
        case float() | np.floating():
            return _float(float(value))
        case String():
            return _quote(value)
        case Word():
            return _word(value)
        case str():
            return value if _is_word(value) and value not in ("true", "false") else _quote(value)
        case np.ndarray():
            if value.ndim == 0:
                return _dumps(value.item(), indent, binary)
            rows = _rows(value)
            if value.size <= 10:
                return "(" + " ".join(rows) + ")"
            inner = "\n".join(pad + "    " + r for r in rows)
            return f"(\n{inner}\n{pad})"
        case list() | tuple():
            items = [
                _block(v, indent + 4, binary) if isinstance(v, dict) else _dumps(v, indent + 4, binary)
                for v in value
            ]
            one_line = "(" + " ".join(items) + ")"
            if len(one_line) <= 80 and "\n" not in one_line and not any(isinstance(v, dict) for v in value):
                return one_line
            inner = "\n".join(pad + "    " + t for t in items)
            return f"(\n{inner}\n{pad})"
        case None:
            return ""
        case _:
            raise FoamFileError(f"cannot write a {type(value).__name__} ({value!r:.60}) to an OpenFOAM file")


def dumps(value: Any, *, indent: int = 0) -> str:
    """OpenFOAM text of ``value``: a dict becomes ``key value;`` entries."""
    return _dumps(value, indent, False)


_BANNER = (
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  Written by pycolloid\n"
    "\\*---------------------------------------------------------------------------*/\n"
)
_SEPARATOR = "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
_END = "\n// ************************************************************************* //\n"


def _header(foam_class: str, object_name: str, location: str | None, format: str, note: str | None = None) -> str:
    if format not in ("ascii", "binary"):
        raise ValueError(f"format must be 'ascii' or 'binary', got {format!r}")
    header: dict[str, Any] = {"version": 2.0, "format": Word(format)}
    if format == "binary":
        header["arch"] = String(ARCH)
    header["class"] = Word(foam_class)
    if note is not None:
        header["note"] = String(note)
    if location is not None:
        header["location"] = String(location)
    header["object"] = Word(object_name)
    return _BANNER + "FoamFile\n" + _block(header, 0, False) + "\n" + _SEPARATOR + "\n"


def _object_name(path: str | os.PathLike[str], object_name: str | None) -> str:
    if object_name is not None:
        return object_name
    return Path(path).name.removesuffix(".gz")


def _file_text(content: Any, foam_class: str, object_name: str, location: str | None, format: str) -> str:
    head = _header(foam_class, object_name, location, format)
    return head + _dumps(content, 0, format == "binary") + _END


def foam_file_text(
    content: Any,
    *,
    foam_class: str = "dictionary",
    object_name: str,
    location: str | None = None,
) -> str:
    """Text of an ascii OpenFOAM file: FoamFile header, ``dumps(content)``, end line."""
    return _file_text(content, foam_class, object_name, location, "ascii")


def foam_body_file_text(
    body: str,
    *,
    foam_class: str,
    object_name: str,
    location: str | None = None,
    note: str | None = None,
) -> str:
    """Text of an ascii OpenFOAM file whose body is written already (a mesh list): header, body, end line.

    ``note`` is the header's note (blockMesh puts the mesh sizes in owner's).
    """
    return _header(foam_class, object_name, location, "ascii", note) + body + _END


def _write_atomic(path: str | os.PathLike[str], text: str) -> Path:
    """Write text (raw bytes as surrogate escapes) via a temp file and os.replace."""
    p = Path(path)
    data = text.encode("utf-8", "surrogateescape")
    if p.name.endswith(".gz"):
        data = gzip.compress(data, mtime=0)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=".tmp", dir=p.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)
        os.replace(tmp, p)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return p


def write_foam_file(
    path: str | os.PathLike[str],
    content: Any,
    *,
    foam_class: str = "dictionary",
    object_name: str | None = None,
    location: str | None = None,
    format: str = "ascii",
) -> Path:
    """Write an OpenFOAM file atomically (gzip if ``path`` ends in ``.gz``).

    ``content`` is normally a dict of entries; ``object_name`` defaults to
    the file name.  With ``format="binary"`` the header gets ``arch`` and
    NonUniform lists are written as raw bytes; everything else stays text.
    """
    text = _file_text(content, foam_class, _object_name(path, object_name), location, format)
    return _write_atomic(path, text)


_LAGRANGIAN_CLASSES = {
    "scalarField": ("scalar", 1),
    "vectorField": ("vector", 3),
    "labelField": ("label", 1),
    "symmTensorField": ("symmTensor", 6),
    "tensorField": ("tensor", 9),
}


def write_lagrangian_field(
    path: str | os.PathLike[str],
    values: Any,
    *,
    foam_class: str,
    object_name: str | None = None,
    location: str | None = None,
    format: str = "ascii",
) -> Path:
    """Write a cloud's per-particle field file: header and body ``N(...)``.

    ``foam_class`` is ``scalarField`` (shape (N,)), ``vectorField`` (N, 3),
    ``labelField`` (N,) of integers, ``symmTensorField`` (N, 6) or
    ``tensorField`` (N, 9).
    """
    if foam_class not in _LAGRANGIAN_CLASSES:
        raise FoamFileError(f"{path}: foam_class must be one of {sorted(_LAGRANGIAN_CLASSES)}, got {foam_class!r}")
    kind, ncomp = _LAGRANGIAN_CLASSES[foam_class]
    a = np.asarray(values)
    if a.size == 0:
        a = np.empty((0,) if ncomp == 1 else (0, ncomp), dtype=np.int64 if kind == "label" else np.float64)
    if kind == "label":
        if a.dtype.kind == "f" and np.array_equal(a, np.round(a)):
            a = a.astype(np.int64)
        if a.dtype.kind not in "iu":
            raise FoamFileError(f"{path}: a labelField needs integer values, got dtype {a.dtype}")
    elif a.dtype.kind in "iu":
        a = a.astype(np.float64)
    if a.shape[1:] != (() if ncomp == 1 else (ncomp,)) or a.dtype.kind not in "iuf":
        raise FoamFileError(f"{path}: a {foam_class} needs numbers of shape (N{', ' + str(ncomp) if ncomp > 1 else ''}), got {a.dtype} {a.shape}")
    head = _header(foam_class, _object_name(path, object_name), location, format)
    body = _field_list(a, kind, format == "binary")
    return _write_atomic(path, head + body.lstrip("\n") + "\n" + _END)


def write_positions(
    path: str | os.PathLike[str],
    points: Any,
    cells: Any = None,
    *,
    foam_class: str = "Cloud<passiveParticle>",
    location: str | None = None,
    format: str = "ascii",
) -> Path:
    """Write a cloud's ``positions`` file in the old plain format.

    ``N ( (x y z) celli ... )`` (binary: one ``(<3 doubles><int32>)``
    record per particle).  ``cells`` defaults to -1: OpenFOAM then searches
    the cell (a point outside the mesh is fatal).  v1912 reads this file
    only if the time's ``uniform/lagrangian/<cloud>/cloudProperties`` says
    ``geometry positions;``; the solver checks ``foam_class`` against its
    particle type (``Cloud<solidParticle>``, ...).
    """
    pts = np.asarray(points, dtype=np.float64)
    if pts.size == 0:
        pts = pts.reshape(0, 3)
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise FoamFileError(f"{path}: points must have shape (N, 3), got {pts.shape}")
    n = len(pts)
    c = np.full(n, -1, dtype=np.int64) if cells is None else np.asarray(cells)
    if c.size == 0:
        c = c.astype(np.int64).reshape(0)
    if c.shape != (n,) or c.dtype.kind not in "iu":
        raise FoamFileError(f"{path}: cells must be {n} integers, got {c.dtype} {c.shape}")
    if not np.isfinite(pts).all():
        raise FoamFileError(f"{path}: positions hold nan or inf")
    head = _header(foam_class, _object_name(path, "positions"), location, format)
    if format == "binary":
        if n and (c.min() < -(2**31) or c.max() >= 2**31):
            raise FoamFileError(f"{path}: cell labels do not fit label=32")
        rec = np.zeros(n, dtype=_position_record_dtype(8, 4, "<", newline=True))
        rec["open"], rec["close"], rec["nl"] = ord("("), ord(")"), ord("\n")
        rec["position"] = pts
        rec["celli"] = c.reshape(n, 1)
        body = f"{n}\n(\n{_raw_text(rec.tobytes())})\n"
    else:
        xyz = _rows(pts)
        body = f"{n}\n(\n" + "".join(f"{p} {ci}\n" for p, ci in zip(xyz, c.tolist())) + ")\n"
    return _write_atomic(path, head + body + _END)


# --------------------------------------------------------------------------
# Reader
# --------------------------------------------------------------------------

_SKIP_RE = re.compile(r"(?:\s+|//[^\n]*|/\*.*?\*/)*", re.DOTALL)
_NUMBER_RE = re.compile(r"[-.0-9][-+.0-9eE]*")
_LABEL_RE = re.compile(r"-?[0-9]+\Z")
_STRING_RE = re.compile(r'"((?:[^"\\\n]|\\[\s\S])*)"')
_STRING_ESC_RE = re.compile(r"\\([\s\S])")
_WORD_PART_RE = re.compile(r"[^\s\"'/;{}()]+")
_FLAT_RE = re.compile(r"\(([\s0-9eE+\-.]*)\)")
_CLOSE2_RE = re.compile(r"\)\s*\)")
_NOT_NUMERIC_RE = re.compile(r"[^\s0-9eE+\-.()]")
_FLOATISH_RE = re.compile(r"[.eE]")
_LIST_TAG_RE = re.compile(r"List<(\w+)>\Z")
_PARENS_TO_SPACE = str.maketrans("()", "  ")

# Element types of contiguous lists: components and kind (f scalar, i label, b bool).
_ELEMENTS: dict[str, tuple[int, str]] = {
    "scalar": (1, "f"),
    "label": (1, "i"),
    "bool": (1, "b"),
    "vector": (3, "f"),
    "point": (3, "f"),
    "vector2D": (2, "f"),
    "symmTensor": (6, "f"),
    "tensor": (9, "f"),
    "sphericalTensor": (1, "f"),
    "diagTensor": (3, "f"),
}


def _class_element(foam_class: str) -> tuple[int, str] | None:
    """Element type of a file whose body is one contiguous list (by header class)."""
    if foam_class == "faceCompactList":
        return _ELEMENTS["label"]
    m = re.fullmatch(r"(\w+?)(?:IO)?(?:Field|List)", foam_class)
    return _ELEMENTS.get(m.group(1)) if m else None


def _record_dtype(
    floats: str, nfloats: int, labels: str, nlabels: int, scalar: int, label: int, endian: str, newline: bool
) -> np.dtype[Any]:
    """One binary particle record as particle::writePosition/writeCoordinates write it:
    '(' then the struct's bytes (floats, alignment padding, labels) then ')'."""
    fields: list[tuple[Any, ...]] = [("open", "u1"), (floats, f"{endian}f{scalar}", (nfloats,))]
    pad = -(nfloats * scalar) % label
    if pad:
        fields.append(("pad", f"V{pad}"))
    fields += [(labels, f"{endian}i{label}", (nlabels,)), ("close", "u1")]
    if newline:
        fields.append(("nl", "u1"))
    return np.dtype(fields)


def _position_record_dtype(scalar: int, label: int, endian: str, newline: bool = False) -> np.dtype[Any]:
    """positionsCompat1706 up to facei: position, celli (28 bytes for label=32, scalar=64)."""
    return _record_dtype("position", 3, "celli", 1, scalar, label, endian, newline)


def _coordinate_record_dtype(scalar: int, label: int, endian: str, newline: bool = False) -> np.dtype[Any]:
    """particle up to facei_: coordinates, celli, tetFacei, tetPti (44 bytes)."""
    return _record_dtype("coordinates", 4, "cells", 3, scalar, label, endian, newline)


class _CountMismatch(FoamFileError):
    """A label before '(' was not that list's length (e.g. blockMesh's ``arc 1 5 (x y z)``)."""


class _Parser:
    """Recursive descent over the file text; big numeric lists go to NumPy."""

    def __init__(self, data: bytes | str, where: str) -> None:
        if isinstance(data, str):
            self.text = data
            # a binary file's text decoded as latin-1: one character per byte
            self.raw = data.encode("latin-1", "replace") if _looks_binary(data) else b""
        else:
            if data[:2] == b"\x1f\x8b":
                try:
                    data = gzip.decompress(data)
                except (OSError, EOFError) as e:
                    raise FoamFileError(f"{where}: not a valid gzip file ({e})") from None
            binary = _looks_binary(data[:8192].decode("latin-1"))
            self.raw = data if binary else b""
            self.text = data.decode("latin-1") if binary else data.decode("utf-8", "surrogateescape")
        self.where = where
        self.pos = 0
        self.binary = False
        self.endian = "<"
        self.label_size = 4
        self.scalar_size = 8
        self.body_element: tuple[int, str] | None = None
        self.cloud: str | None = None  # "positions" or "coordinates"

    # ---- errors and low-level scanning ----------------------------------

    def error(self, expected: str, pos: int | None = None) -> FoamFileError:
        pos = self.pos if pos is None else pos
        line = self.text.count("\n", 0, pos) + 1
        found = self.text[pos : pos + 30].split("\n")[0] if pos < len(self.text) else ""
        found_text = f"found {found!r}" if found else "found the end of the file"
        return FoamFileError(f"{self.where}:{line}: expected {expected}, {found_text}")

    def count_error(self, announced: int, held: int, noun: str, pos: int) -> FoamFileError:
        """A list whose length differs from the count written before it."""
        line = self.text.count("\n", 0, pos) + 1
        return FoamFileError(f"{self.where}:{line}: the list announces {announced} {noun} but holds {held}")

    def skip(self) -> None:
        self.pos = _SKIP_RE.match(self.text, self.pos).end()  # type: ignore[union-attr]
        if self.text.startswith("/*", self.pos):
            raise self.error("'*/' closing the comment opened here")

    def peek(self) -> str:
        self.skip()
        return self.text[self.pos] if self.pos < len(self.text) else ""

    def expect(self, c: str, what: str) -> None:
        if self.peek() != c:
            raise self.error(what)
        self.pos += 1

    # ---- tokens ---------------------------------------------------------

    def read_word(self) -> str:
        text, start = self.text, self.pos
        end, depth = start, 0
        while True:
            m = _WORD_PART_RE.match(text, end)
            if m:
                end = m.end()
            if end < len(text) and text[end] == "(":
                depth += 1
            elif end < len(text) and text[end] == ")" and depth:
                depth -= 1
            else:
                break
            end += 1
        if depth:
            raise self.error("a word with balanced parentheses", start)
        if end == start:
            raise self.error("a word")
        self.pos = end
        return text[start:end]

    def read_string(self) -> String:
        m = _STRING_RE.match(self.text, self.pos)
        if not m:
            raise self.error('a string closed by \'"\' on the same line (escape newlines with \\)')
        self.pos = m.end()
        s = _STRING_ESC_RE.sub(lambda e: e.group(1) if e.group(1) in '"\n' else e.group(0), m.group(1))
        if self.raw and not s.isascii():
            s = s.encode("latin-1").decode("utf-8", "replace")
        return String(s)

    def read_number(self) -> int | float:
        m = _NUMBER_RE.match(self.text, self.pos)
        assert m is not None
        s = m.group(0)
        try:
            value: int | float = int(s) if _LABEL_RE.match(s) else float(s)
        except ValueError:
            raise self.error("a number") from None
        self.pos = m.end()
        return value

    # ---- values ---------------------------------------------------------

    def value(self, element: tuple[int, str] | None = None) -> Any:
        """One value: number, word, string, list, N(...), N{...}, [dims] or {dict}."""
        c = self.peek()
        if c == "(":
            return self.read_list(None, element)
        if c == "{":
            self.pos += 1
            return self.dictionary("}")
        if c == "[":
            return self.dimensions()
        if c == '"':
            return self.read_string()
        if c and c in "-.0123456789":
            start = self.pos
            number = self.read_number()
            if isinstance(number, int) and number >= 0:
                nxt = self.peek()
                if nxt == "(":
                    if element is not None:
                        return self.read_list(number, element)
                    try:
                        return self.read_list(number, None)
                    except _CountMismatch:  # a plain label followed by a list
                        self.pos = start
                        self.read_number()
                        return number
                if nxt == "{":
                    if element is not None:
                        return self.uniform_list(number, element)
                    try:
                        return self.uniform_list(number, None)
                    except FoamFileError:  # a plain label followed by a dictionary
                        self.pos = start
                        self.read_number()
                        return number
                if number == 0 and self.binary and element is not None:
                    return _empty(element)  # binary empty lists have no parentheses
            return number
        if not c:
            raise self.error("a value")
        if c in _WORD_FIRST_BAD and c not in "#$":
            raise self.error("a value (number, word, string, list or dictionary)")
        if c == "#":
            raise self.error("no '#' directive (#include, #calc, ... are not supported)")
        word = self.read_word()
        if word == "true":
            return True
        if word == "false":
            return False
        return Word(word) if word[0] == "$" else word

    def dimensions(self) -> DimensionSet:
        self.pos += 1
        exps: list[float] = []
        while self.peek() != "]":
            c = self.peek()
            if not c or c not in "-.0123456789":
                raise self.error("a dimension exponent or ']'")
            exps.append(self.read_number())
        self.pos += 1
        try:
            return DimensionSet(*exps)
        except FoamFileError as e:
            raise self.error(f"1 to 7 dimension exponents ({e})") from None

    def uniform_list(self, count: int, element: tuple[int, str] | None) -> Any:
        self.pos += 1  # '{'
        item = self.value()
        self.expect("}", "'}' closing the uniform list N{value}")
        if isinstance(item, (bool, int, float)):
            dtype = bool if isinstance(item, bool) else _dtype_for([item], element)
            return np.full(count, item, dtype=dtype)
        if isinstance(item, np.ndarray) and item.ndim == 1:
            dtype = _dtype_for(list(item.tolist()), element)
            return np.tile(item.astype(dtype), (count, 1))
        return [item] * count

    def read_list(self, count: int | None, element: tuple[int, str] | None) -> Any:
        """A list starting at '(' (the count, if any, already read)."""
        if self.binary and count is not None:
            if element is not None:
                return self.raw_list(count, element)
            start = self.pos
            try:
                result = self.ascii_list(count, None)
                if _length(result) == count:
                    return result
            except FoamFileError:
                pass
            self.pos = start
            for guess in ("scalar", "label", "vector"):
                n, kind = _ELEMENTS[guess]
                end = start + 1 + count * n * (self.label_size if kind == "i" else self.scalar_size)
                if self.text[end : end + 1] == ")":
                    return self.raw_list(count, _ELEMENTS[guess])
            raise self.error(f"a binary list of {count} elements (scalars, labels or vectors)")
        return self.ascii_list(count, element)

    def ascii_list(self, count: int | None, element: tuple[int, str] | None) -> Any:
        text, start = self.text, self.pos
        result = self.fast_list(element)
        if result is None:
            self.pos += 1
            items = []
            while self.peek() != ")":
                if self.peek() in ("", ";", "}"):
                    raise self.error(f"')' closing the list opened on line {text.count(chr(10), 0, start) + 1}")
                inner = None if element is None or element[0] == 1 else (1, element[1])
                items.append(self.value(inner))
            self.pos += 1
            result = _pack(items, element)
            if result is None:
                raise self.error(f"a list of {'labels' if element[1] == 'i' else 'numbers'}", start)  # type: ignore[index]
        if count is not None and _length(result) != count and not _is_entry_list(result, count):
            err = self.count_error(count, _length(result), "elements", start)
            raise _CountMismatch(str(err))
        return result

    def fast_list(self, element: tuple[int, str] | None) -> np.ndarray | None:
        """A flat or one-level nested numeric list, parsed by NumPy; None if not one."""
        text, pos = self.text, self.pos
        m = _FLAT_RE.match(text, pos)
        if m:
            body = m.group(1)
            if element is not None and element[0] > 1 and body.strip():
                return None
            if not body.strip():
                if element is None:
                    return None  # '()' is an empty Python list
                self.pos = m.end()
                return _empty(element)
            arr = _numbers(body, element)
            if arr is None:
                return None
            self.pos = m.end()
            return arr
        # One level of nesting, ((x y z) (x y z) ...): find the first "))",
        # check the characters and the token layout, and hand the columns to NumPy.
        first = _SKIP_RE.match(text, pos + 1).end()  # type: ignore[union-attr]
        if text.startswith("(", first) and not (element and element[0] == 1):
            m = _CLOSE2_RE.search(text, pos + 1)
            if m is None or _NOT_NUMERIC_RE.search(text, pos + 1, m.end() - 1):
                return None
            table = _table(text[pos + 1 : m.end() - 1], element[0] if element else None, 0, element)
            if table is None:
                return None
            self.pos = m.end()
            return table[0]
        return None

    def raw_list(self, count: int, element: tuple[int, str]) -> np.ndarray:
        ncomp, kind = element
        if self.peek() != "(":
            raise self.error("'(' opening a binary list")
        size = {"f": self.scalar_size, "i": self.label_size, "b": 1}[kind]
        start = self.pos + 1
        end = start + count * ncomp * size
        if self.text[end : end + 1] != ")":
            raise self.error(f"{count * ncomp * size} bytes of binary data and ')' ({count} x {ncomp} x {size} bytes)")
        dtype = {"f": f"{self.endian}f{size}", "i": f"{self.endian}i{size}", "b": "u1"}[kind]
        arr = np.frombuffer(self.raw, dtype=dtype, count=count * ncomp, offset=start)
        self.pos = end + 1
        out = arr.astype({"f": np.float64, "i": np.int64, "b": bool}[kind])
        return out.reshape(count, ncomp) if ncomp > 1 else out

    # ---- dictionaries and entries --------------------------------------

    def key(self) -> str:
        c = self.peek()
        if c == '"':
            return self.read_string()
        if c == "#":
            raise self.error("a keyword ('#' directives such as #include are not supported)")
        if not c or c in _WORD_FIRST_BAD and c != "$":
            raise self.error("a keyword")
        return self.read_word()

    def entry_value(self) -> Any:
        """Values after a keyword up to ';', interpreted (Uniform, Dimensioned, ...)."""
        values: list[Any] = []
        element: tuple[int, str] | None = None
        while self.peek() != ";":
            if self.peek() in ("", "}"):
                raise self.error("';' ending the entry")
            v = self.value(element)
            values.append(v)
            tag = _LIST_TAG_RE.match(v) if type(v) is str else None
            element = _ELEMENTS.get(tag.group(1)) if tag else None
        self.pos += 1
        return _interpret(values)

    def dictionary(self, close: str | None) -> dict[str, Any]:
        """Entries up to '}' (or the end of the text for close=None)."""
        d: dict[str, Any] = {}
        while True:
            c = self.peek()
            if not c:
                if close:
                    raise self.error("'}' closing the dictionary")
                return d
            if c == close:
                self.pos += 1
                return d
            key = self.key()
            if self.peek() == "{":
                self.pos += 1
                d[key] = self.dictionary("}")
            else:
                d[key] = self.entry_value()

    # ---- whole files ----------------------------------------------------

    def apply_header(self, header: dict[str, Any]) -> None:
        self.binary = header.get("format") == "binary"
        arch = str(header.get("arch", ARCH))
        self.endian = ">" if arch.startswith("MSB") else "<"
        m = re.search(r"label=(\d+)", arch)
        self.label_size = int(m.group(1)) // 8 if m else 4
        m = re.search(r"scalar=(\d+)", arch)
        self.scalar_size = int(m.group(1)) // 8 if m else 8
        foam_class = str(header.get("class", ""))
        self.body_element = _class_element(foam_class)
        obj = str(header.get("object", ""))
        if foam_class.startswith("Cloud<") and obj in ("positions", "coordinates"):
            self.cloud = obj

    def file(self) -> tuple[dict[str, Any], list[Any]]:
        """Top level: entries and bare values (a list file's body)."""
        entries: dict[str, Any] = {}
        bare: list[Any] = []
        while True:
            c = self.peek()
            if not c:
                return entries, bare
            if c == '"' or c == "$" or c not in _WORD_FIRST_BAD:
                key = self.key()
                if self.peek() == "{":
                    self.pos += 1
                    entries[key] = self.dictionary("}")
                    if key == "FoamFile" and not entries.keys() - {"FoamFile"} and not bare:
                        self.apply_header(entries[key])
                else:
                    entries[key] = self.entry_value()
            elif self.cloud:
                bare.append(self.cloud_records())
            else:
                bare.append(self.value(self.body_element))

    def cloud_records(self) -> Positions | Coordinates:
        """The body of a positions or coordinates file."""
        start = self.pos
        count: int | None = None
        if self.peek() != "(":
            number = self.read_number() if self.peek() and self.peek() in "0123456789" else None
            if not isinstance(number, int):
                raise self.error("the number of particles", start)
            count = number
        if self.peek() != "(":
            raise self.error("'(' opening the list of particles")
        if self.binary:
            if count is None:
                raise self.error("the number of particles before a binary list", start)
            return self.binary_records(count)
        width = 4 if self.cloud == "coordinates" else 3  # floats per record
        nlabels = 3 if self.cloud == "coordinates" else 1
        floats, labels = self.fast_records(width, nlabels)
        if floats is None or labels is None:  # comments or odd spacing: one particle at a time
            shape = "(a b c d) celli tetFacei tetPti" if self.cloud == "coordinates" else "(x y z) celli"
            self.pos += 1
            vecs: list[np.ndarray] = []
            labs: list[int] = []
            while self.peek() != ")":
                if self.peek() != "(":
                    raise self.error(f"a particle written as {shape}, or ')' closing the list")
                v = self.value()
                if not (isinstance(v, np.ndarray) and v.shape == (width,)):
                    raise self.error(f"a particle written as {shape}")
                vecs.append(v)
                for _ in range(nlabels):
                    c = self.peek()
                    x = self.read_number() if c and c in "-0123456789" else None
                    if not isinstance(x, int):
                        raise self.error(f"a label in a particle written as {shape}")
                    labs.append(x)
            self.pos += 1
            floats = np.array(vecs, dtype=np.float64).reshape(-1, width)
            labels = np.array(labs, dtype=np.int64).reshape(-1, nlabels)
        if count is not None and len(floats) != count:
            raise self.count_error(count, len(floats), "particles", start)
        return _cloud_result(self.cloud, floats, labels)

    def fast_records(self, width: int, nlabels: int) -> tuple[np.ndarray, np.ndarray] | tuple[None, None]:
        """``( (x y z) celli ... )`` in one go; (None, None) if the layout is irregular."""
        text, pos = self.text, self.pos
        limit = _NOT_NUMERIC_RE.search(text, pos + 1)
        close = text.rfind(")", pos + 1, limit.start() if limit else len(text))
        if close < 0:
            return None, None
        body = text[pos + 1 : close]
        if not body.strip():
            self.pos = close + 1
            return np.empty((0, width)), np.empty((0, nlabels), np.int64)
        table = _table(body, width, nlabels, (1, "f"))
        if table is None:
            return None, None
        self.pos = close + 1
        return table

    def binary_records(self, count: int) -> Positions | Coordinates:
        make = _coordinate_record_dtype if self.cloud == "coordinates" else _position_record_dtype
        dt = make(self.scalar_size, self.label_size, self.endian)
        self.pos += 1  # outer '('
        self.skip()
        start = self.pos
        # OpenFOAM writes one record per line: try that layout in one go.
        dt_nl = make(self.scalar_size, self.label_size, self.endian, newline=True)
        end = start + count * dt_nl.itemsize
        rec = None
        if end <= len(self.raw):
            r = np.frombuffer(self.raw, dtype=dt_nl, count=count, offset=start)
            if (r["open"] == 40).all() and (r["close"] == 41).all() and (r["nl"] == 10).all():
                rec, self.pos = r, end
        if rec is None:  # other whitespace between records: one at a time
            parts = []
            for i in range(count):
                if self.peek() != "(" or self.text[self.pos + dt.itemsize - 1 : self.pos + dt.itemsize] != ")":
                    raise self.error(f"binary particle record {i} of {count}: '(' {dt.itemsize - 2} bytes ')'")
                parts.append(self.raw[self.pos : self.pos + dt.itemsize])
                self.pos += dt.itemsize
            rec = np.frombuffer(b"".join(parts), dtype=dt, count=count)
        self.expect(")", "')' closing the list of particles")
        if self.cloud == "coordinates":
            return _cloud_result(self.cloud, rec["coordinates"].astype(np.float64), rec["cells"].astype(np.int64))
        return _cloud_result(self.cloud, rec["position"].astype(np.float64), rec["celli"].astype(np.int64))


def _looks_binary(head: str) -> bool:
    return bool(re.search(r"FoamFile\s*\{[^}]*\bformat\s+binary\s*;", head[:8192]))


def _cloud_result(kind: str | None, floats: np.ndarray, labels: np.ndarray) -> Positions | Coordinates:
    if kind == "coordinates":
        labels = labels.reshape(-1, 3)
        return Coordinates(floats.reshape(-1, 4), labels[:, 0].copy(), labels[:, 1].copy(), labels[:, 2].copy())
    return Positions(floats.reshape(-1, 3), labels.reshape(-1).copy())


def _table(
    body: str, width: int | None, nlabels: int, element: tuple[int, str] | None
) -> tuple[np.ndarray, np.ndarray] | None:
    """Rows ``(n1 .. nk) l1 .. lm`` (k = width, or the first row's; m = nlabels).

    Returns the (N, k) numbers and (N, m) int64 labels, or None when the text
    is not exactly that layout.  The checks and conversions are C-level
    (str.split, list.count, numpy), never a Python loop over rows.
    """
    toks = body.replace("(", " ( ").replace(")", " ) ").split()
    if not toks or toks[0] != "(":
        return None
    k = toks.index(")") - 1 if ")" in toks else -1
    if k < 1 or (width is not None and k != width):
        return None
    w = k + 2 + nlabels
    n = len(toks) // w
    if (
        len(toks) != n * w
        or body.count("(") != n
        or toks[0::w].count("(") != n
        or toks[k + 1 :: w].count(")") != n
    ):
        return None
    kind = element[1] if element else ("f" if _FLOATISH_RE.search(body) else "i")
    try:
        numbers = np.array([toks[j::w] for j in range(1, k + 1)], dtype=np.float64 if kind == "f" else np.int64)
        labels = np.array([toks[j::w] for j in range(k + 2, w)], dtype=np.int64).reshape(nlabels, n)
    except (ValueError, OverflowError):
        return None
    return np.ascontiguousarray(numbers.T), np.ascontiguousarray(labels.T)


def _numbers(body: str, element: tuple[int, str] | None) -> np.ndarray | None:
    """Whitespace-separated numbers as an int64 or float64 array; None if not numbers."""
    parts = body.split()
    kind = element[1] if element else ("f" if _FLOATISH_RE.search(body) else "i")
    try:
        if kind == "i":
            return np.array(parts, dtype=np.int64)
        if kind == "f":
            return np.array(parts, dtype=np.float64)
    except (ValueError, OverflowError):
        return None
    return None


def _empty(element: tuple[int, str]) -> np.ndarray:
    ncomp, kind = element
    dtype = {"f": np.float64, "i": np.int64, "b": bool}[kind]
    return np.empty((0, ncomp) if ncomp > 1 else 0, dtype=dtype)


def _length(v: Any) -> int:
    return len(v) if isinstance(v, (list, np.ndarray)) else -1


def _is_entry_list(v: Any, count: int) -> bool:
    """``N(name {...} name {...})``: N keyword-dictionary pairs (polyMesh/boundary)."""
    return (
        isinstance(v, list)
        and len(v) == 2 * count
        and all(isinstance(k, str) for k in v[0::2])
        and all(isinstance(d, dict) for d in v[1::2])
    )


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _dtype_for(items: list[Any], element: tuple[int, str] | None) -> type:
    if element is not None:
        return {"f": np.float64, "i": np.int64, "b": np.bool_}[element[1]]
    return np.float64 if any(isinstance(v, float) for v in items) else np.int64


def _pack(items: list[Any], element: tuple[int, str] | None) -> Any:
    """Slow-path list items to an array when they are numbers or equal numeric rows."""
    if not items:
        return _empty(element) if element else []
    if element is not None:
        ncomp, kind = element
        try:
            if kind == "b" and all(isinstance(v, bool) for v in items):
                return np.array(items, dtype=bool)
            if kind == "i" and not all(isinstance(v, int) and not isinstance(v, bool) for v in items):
                return None
            arr = np.array(items, dtype=np.float64 if kind == "f" else np.int64)
        except (ValueError, TypeError, OverflowError):
            return None
        if (ncomp == 1 and arr.ndim != 1) or (ncomp > 1 and arr.shape[1:] != (ncomp,)):
            return None
        return arr
    if all(_is_number(v) for v in items):
        try:
            return np.array(items, dtype=_dtype_for(items, None))
        except OverflowError:
            return items
    rows = all(isinstance(v, np.ndarray) and v.ndim == 1 and v.dtype.kind in "if" for v in items)
    if rows and len({len(v) for v in items}) == 1 and len(items[0]):
        return np.stack(items)
    return items


def _interpret(values: list[Any]) -> Any:
    """An entry's values: None, one value, Uniform, NonUniform, Dimensioned or Tokens."""
    if not values:
        return None
    if len(values) == 1:
        return values[0]
    first = values[0]
    if type(first) is str:
        if first == "uniform" and len(values) == 2:
            return Uniform(values[1])
        if first == "nonuniform":
            rest = values[1:]
            if len(rest) == 2 and type(rest[0]) is str and _LIST_TAG_RE.match(rest[0]):
                rest = rest[1:]
            if len(rest) == 1 and isinstance(rest[0], (np.ndarray, list)):
                return NonUniform(rest[0] if isinstance(rest[0], np.ndarray) else np.asarray(rest[0], dtype=float))
        if len(values) == 3 and isinstance(values[1], DimensionSet):
            return Dimensioned(first, values[1], values[2])
    if len(values) == 2 and isinstance(first, DimensionSet):
        return Dimensioned(None, first, values[1])
    return Tokens(*values)


def _parse(data: bytes | str, where: str) -> tuple[dict[str, Any], dict[str, Any], list[Any]]:
    """Parse a whole text: (header, other entries, bare values)."""
    parser = _Parser(data, where)
    entries, bare = parser.file()
    header = entries.pop("FoamFile", None)
    if header is not None and not isinstance(header, dict):
        raise FoamFileError(f"{where}: FoamFile must be a dictionary")
    return header or {}, entries, bare


def _bare(bare: list[Any]) -> Any:
    return bare[0] if len(bare) == 1 else Tokens(*bare)


def loads(text: str | bytes) -> Any:
    """Parse OpenFOAM text (a whole file or a fragment).

    Returns a dict of entries (a ``FoamFile`` header stays an entry); text
    that is only a value (a list file's body, ``3(1 2 3)``) returns that
    value (several: :class:`Tokens`); entries and a bare value together
    return the dict with the value under the key ``None``.
    """
    header, entries, bare = _parse(text, "<string>")
    if header:
        entries = {"FoamFile": header, **entries}
    if not bare:
        return entries
    if not entries:
        return _bare(bare)
    return {**entries, None: _bare(bare)}


def read_foam_file(path: str | os.PathLike[str]) -> tuple[dict[str, Any], Any]:
    """Read an OpenFOAM file: ``(header, body)``; reads ``path.gz`` if ``path`` is missing.

    The body is a dict of entries for dictionaries, an array for field and
    list files, :class:`Positions` / :class:`Coordinates` for a cloud's
    ``positions`` / ``coordinates`` file, :class:`Tokens` for files holding
    several lists (``faceCompactList``).
    """
    p = Path(path)
    if not p.exists() and Path(str(p) + ".gz").exists():
        p = Path(str(p) + ".gz")
    try:
        data = p.read_bytes()
    except OSError as e:
        raise FoamFileError(f"{path}: cannot read ({e.strerror})") from None
    header, entries, bare = _parse(data, str(p))
    if not bare:
        return header, entries
    if not entries:
        return header, _bare(bare)
    return header, {**entries, None: _bare(bare)}


def read_lagrangian_field(path: str | os.PathLike[str]) -> np.ndarray:
    """A cloud's per-particle field (scalarField, vectorField, labelField, ...) as an array."""
    header, body = read_foam_file(path)
    if not isinstance(body, np.ndarray):
        raise FoamFileError(f"{path}: expected a field file holding one list, found {type(body).__name__} (class {header.get('class')})")
    return body


def read_positions(path: str | os.PathLike[str]) -> Positions:
    """A cloud's ``positions`` file (ascii or binary)."""
    header, body = read_foam_file(path)
    if not isinstance(body, Positions):
        raise FoamFileError(f"{path}: expected a Cloud<...> positions file, found class {header.get('class')!r}, object {header.get('object')!r}")
    return body


def read_coordinates(path: str | os.PathLike[str]) -> Coordinates:
    """A cloud's barycentric ``coordinates`` file (ascii or binary)."""
    header, body = read_foam_file(path)
    if not isinstance(body, Coordinates):
        raise FoamFileError(f"{path}: expected a Cloud<...> coordinates file, found class {header.get('class')!r}, object {header.get('object')!r}")
    return body

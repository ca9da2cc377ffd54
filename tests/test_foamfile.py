"""pycolloid.foamfile: plain-string cases, round-trip properties, real OpenFOAM files.

The OpenFOAM tests run Debian's v1912 tools (foamDictionary, blockMesh,
foamFormatConvert), which are installed wherever these tests run.
"""

from __future__ import annotations

import gzip
import itertools
import math
import os
import shutil
import subprocess
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from pycolloid.errors import FoamFileError
from pycolloid.foamfile import (
    Coordinates,
    Dimensioned,
    DimensionSet,
    NonUniform,
    Positions,
    String,
    Tokens,
    Uniform,
    Word,
    dumps,
    foam_file_text,
    loads,
    read_coordinates,
    read_foam_file,
    read_lagrangian_field,
    read_positions,
    write_foam_file,
    write_lagrangian_field,
    write_positions,
)

FOAM_ENV = {**os.environ, "WM_PROJECT_DIR": "/usr/share/openfoam"}


def same(actual: Any, expected: Any) -> bool:
    """Equality that is exact for numbers (type and bits) but lets a list
    compare with the array the reader returns for it."""
    if expected is None:
        return actual is None
    if isinstance(expected, dict):
        return (
            isinstance(actual, dict)
            and list(actual) == list(expected)
            and all(same(actual[k], expected[k]) for k in expected)
        )
    if isinstance(expected, (Uniform, NonUniform, Dimensioned)):
        return type(actual) is type(expected) and actual == expected
    if isinstance(expected, (Tokens, DimensionSet)):
        return type(actual) is type(expected) and len(actual) == len(expected) and all(map(same, actual, expected))
    seq = (list, tuple, np.ndarray)
    if isinstance(expected, seq) or isinstance(actual, seq):
        if not (isinstance(expected, seq) and isinstance(actual, seq)):
            return False
        if len(actual) == 0 and len(expected) == 0:
            return True
        if isinstance(actual, np.ndarray) or isinstance(expected, np.ndarray):
            try:
                a, e = np.asarray(actual), np.asarray(expected)
            except ValueError:
                a = e = np.empty(0, dtype=object)
            if a.dtype.kind in "iuf" and e.dtype.kind in "iuf":
                kind = {"u": "i"}
                return (
                    a.shape == e.shape
                    and kind.get(a.dtype.kind, a.dtype.kind) == kind.get(e.dtype.kind, e.dtype.kind)
                    and bool(np.array_equal(a, e))
                )
        return len(actual) == len(expected) and all(map(same, actual, expected))
    if isinstance(expected, bool) or isinstance(actual, bool):
        return actual is expected
    if isinstance(expected, float):
        return type(actual) is float and repr(actual) == repr(expected)
    if isinstance(expected, int):
        return type(actual) is int and actual == expected
    if isinstance(expected, String):
        return isinstance(actual, String) and actual == expected
    return bool(type(actual) in (str, String, Word) and actual == expected)


# --------------------------------------------------------------------------
# Writer: tiny cases
# --------------------------------------------------------------------------

WRITE_CASES: list[tuple[Any, str]] = [
    (1, "1"),
    (-3, "-3"),
    (0, "0"),
    (1.5, "1.5"),
    (2.0, "2.0"),
    (1e-6, "1e-06"),
    (0.1, "0.1"),
    (1e16, "1e+16"),
    (1e300, "1e+300"),
    (math.nextafter(-1e-300, -1), "-1.0000000000000002e-300"),
    (-0.0, "-0.0"),
    (1 / 3, "0.3333333333333333"),
    (True, "true"),
    (False, "false"),
    (np.float64(0.25), "0.25"),
    (np.float32(0.5), "0.5"),
    (np.int32(7), "7"),
    (np.bool_(True), "true"),
    ("word", "word"),
    ("div(phi,U)", "div(phi,U)"),
    ("List<scalar>", "List<scalar>"),
    ("a.b:c", "a.b:c"),
    ("two words", '"two words"'),
    ("1abc", '"1abc"'),
    ("-x", '"-x"'),
    ("", '""'),
    ("a;b", '"a;b"'),
    ("a/b", '"a/b"'),
    ("a{b", '"a{b"'),
    ("a(b", '"a(b"'),
    ("a)b", '"a)b"'),
    ("it's", '"it\'s"'),
    ("true", '"true"'),
    ("$x", '"$x"'),
    ("#include", '"#include"'),
    (Word("$x"), "$x"),
    (Word("abc"), "abc"),
    (String("abc"), '"abc"'),
    ('say "hi"', '"say \\"hi\\""'),
    ("line1\nline2", '"line1\\\nline2"'),
    ("back\\slash", "back\\slash"),  # a backslash is a word character
    ("back\\ slash", '"back\\ slash"'),
    ("two\\\\ x", '"two\\\\ x"'),
    ("µm", "µm"),
    ([1, 2, 3], "(1 2 3)"),
    ((0.0, 0.0, -9.81), "(0.0 0.0 -9.81)"),
    ((0, 0, 0), "(0 0 0)"),
    ([], "()"),
    (["a", "b c"], '(a "b c")'),
    ([[1, 2], [3]], "((1 2) (3))"),
    ([True, False], "(true false)"),
    (np.array([1, 2, 3]), "(1 2 3)"),
    (np.array([1.5, 2]), "(1.5 2.0)"),
    (np.array([[1, 2, 3]], dtype=np.int32), "((1 2 3))"),
    (np.array([0.5], dtype=np.float32), "(0.5)"),
    (np.array([0.1], dtype=np.float32), "(0.10000000149011612)"),
    (np.array(3.5), "3.5"),
    (np.empty(0), "()"),
    (np.arange(11), "(\n    0\n    1\n    2\n    3\n    4\n    5\n    6\n    7\n    8\n    9\n    10\n)"),
    (DimensionSet(0, 2, -1), "[0 2 -1 0 0 0 0]"),
    (DimensionSet(0, 0.5, 0, 0, 0), "[0 0.5 0 0 0 0 0]"),
    (Dimensioned("nu", [0, 2, -1, 0, 0, 0, 0], 1e-6), "nu [0 2 -1 0 0 0 0] 1e-06"),
    (Dimensioned(None, (0, 1, -2), (0, 0, -9.81)), "[0 1 -2 0 0 0 0] (0 0 -9.81)"),
    (Uniform(0), "uniform 0"),
    (Uniform(1.5), "uniform 1.5"),
    (Uniform((0, 0, 0)), "uniform (0 0 0)"),
    (Uniform(np.zeros(3)), "uniform (0.0 0.0 0.0)"),
    (NonUniform(np.array([1.0, 2.0])), "nonuniform List<scalar> 2(1.0 2.0)"),
    (NonUniform(np.array([[1.0, 2.0, 3.0]])), "nonuniform List<vector> 1((1.0 2.0 3.0))"),
    (NonUniform(np.array([1, 2, 3])), "nonuniform List<label> 3(1 2 3)"),
    (NonUniform(np.zeros((1, 6))), "nonuniform List<symmTensor> 1((0.0 0.0 0.0 0.0 0.0 0.0))"),
    (NonUniform(np.empty(0)), "nonuniform List<scalar> 0()"),
    (NonUniform(np.arange(11.0)), "nonuniform List<scalar>\n11\n(\n" + "\n".join(f"{i}.0" for i in range(11)) + "\n)\n"),
    (Tokens("Gauss", "linear"), "Gauss linear"),
    (Tokens("Gauss", "limitedLinear", 1), "Gauss limitedLinear 1"),
    (Tokens("a", {"b": 1}), "a {\n    b           1;\n}"),
    ({}, ""),
    ({"a": 1}, "a           1;\n"),
    ({"a": {"b": 1}}, "a\n{\n    b           1;\n}\n"),
    ({"a": {}}, "a\n{\n}\n"),
    ({"a": None}, "a;\n"),
    ({String("(U|k)"): 1}, '"(U|k)"     1;\n'),
    ({"$p": None}, "$p;\n"),
    ({"a|b": 1}, "a|b         1;\n"),
    ({"longKeywordName": 1}, "longKeywordName 1;\n"),
    ({String("p"): 1}, '"p"         1;\n'),
    ({"v": np.zeros((4, 3))}, "v\n(\n" + "    (0.0 0.0 0.0)\n" * 4 + ");\n"),
    ({None: np.array([1, 2])}, "(1 2)\n"),
    ([{"a": 1}], "(\n    {\n        a           1;\n    }\n)"),
    (["walls", {"type": "wall"}], "(\n    walls\n    {\n        type        wall;\n    }\n)"),
    ({"a": {"b": {"c": [1, 2]}}}, "a\n{\n    b\n    {\n        c           (1 2);\n    }\n}\n"),
]


@pytest.mark.parametrize(("value", "text"), WRITE_CASES, ids=[repr(c[1])[:40] for c in WRITE_CASES])
def test_dumps(value: Any, text: str) -> None:
    assert dumps(value) == text


def test_dumps_indent() -> None:
    assert dumps({"a": 1}, indent=4) == "    a           1;\n"


def test_long_list_of_words_breaks_lines() -> None:
    text = dumps({"names": [f"patch{i}" for i in range(20)]})
    assert text.startswith("names\n(\n    patch0\n    patch1\n")
    assert text.endswith("    patch19\n);\n")


BAD_VALUES: list[tuple[Any, str]] = [
    (math.nan, "finite"),
    (math.inf, "finite"),
    (-math.inf, "finite"),
    ({"a": [1.0, math.nan]}, "finite"),
    (np.array([1.0, np.nan]), "finite"),
    (np.array([[np.inf, 0, 0]]), "finite"),
    (Uniform(math.nan), "finite"),
    (NonUniform(np.array([math.inf])), "finite"),
    (1e301, "1e-300 up to 1e300"),
    (-2e300, "1e-300 up to 1e300"),
    (1e-300, "1e-300 up to 1e300"),
    (5e-324, "1e-300 up to 1e300"),
    (np.array([1.0, -1e-310]), "1e-300 up to 1e300"),
    (NonUniform(np.array([1e301])), "1e-300 up to 1e300"),
    (Word("a b"), "not a valid OpenFOAM word"),
    (Word("1a"), "not a valid OpenFOAM word"),
    (Word("a(b"), "not a valid OpenFOAM word"),
    (Word(""), "not a valid OpenFOAM word"),
    ("ends with backslash\\", "backslashes"),
    ('backslash before quote\\"', "backslashes"),
    ("x" * 1025, "1024"),
    (object(), "cannot write a object"),
    (1j, "cannot write a complex"),
    ({1: 2}, "keys must be strings"),
    ({"a b": 2}, "not an OpenFOAM word; pass String"),
    ({"(U|k)": 2}, "not an OpenFOAM word; pass String"),
    ({"": 2}, "not an OpenFOAM word"),
    ({String("a b"): 2}, "whitespace or quotes"),
    ({String('a"'): 2}, "whitespace or quotes"),
    ({String("a\n"): 2}, "whitespace or quotes"),
    (np.zeros((2, 2, 2)), "3-D"),
    (np.array(["a"]), "dtype"),
    (NonUniform(np.zeros((2, 4))), "4 components"),
    (NonUniform(np.array([True])), "numeric"),
    (Dimensioned("two words", [0], 1), "not a valid OpenFOAM word"),
]


@pytest.mark.parametrize(("value", "message"), BAD_VALUES, ids=[m for _, m in BAD_VALUES])
def test_dumps_rejects(value: Any, message: str) -> None:
    with pytest.raises(FoamFileError, match=message):
        dumps(value)


@pytest.mark.parametrize("dims", [(), (0,) * 8, ("m",), (True,)])
def test_bad_dimension_sets(dims: tuple[Any, ...]) -> None:
    with pytest.raises(FoamFileError):
        DimensionSet(*dims)


def test_value_types_compare_and_copy() -> None:
    import copy
    import pickle

    t = Tokens("Gauss", "linear")
    assert t == ("Gauss", "linear") and copy.copy(t) == t and pickle.loads(pickle.dumps(t)) == t
    assert type(copy.deepcopy(t)) is Tokens and repr(t) == "Tokens('Gauss', 'linear')"
    d = DimensionSet(0, 2, -1)
    assert d == (0, 2, -1, 0, 0, 0, 0) and pickle.loads(pickle.dumps(d)) == d
    assert DimensionSet([0, 2, -1]) == d and DimensionSet(0.0, 2.0) == (0, 2, 0, 0, 0, 0, 0)
    assert Uniform((0, 0, 0)) == Uniform(np.zeros(3)) and Uniform(1) != Uniform(2)
    assert NonUniform(np.array([1, 2])) == NonUniform(np.array([1.0, 2.0]))
    assert Dimensioned("nu", (0, 2, -1), 1e-6).dims == DimensionSet(0, 2, -1)
    assert Dimensioned("nu", (0, 2, -1), 1e-6) != Dimensioned(None, (0, 2, -1), 1e-6)


# --------------------------------------------------------------------------
# Reader: tiny cases
# --------------------------------------------------------------------------

READ_CASES: list[tuple[str, Any]] = [
    ("", {}),
    ("a 1;", {"a": 1}),
    ("a 1.0;", {"a": 1.0}),
    ("a -1e-3;", {"a": -0.001}),
    ("a .5;", {"a": 0.5}),
    ("a 5.;", {"a": 5.0}),
    ("a 1E+5;", {"a": 100000.0}),
    ("a 12345678901234567890;", {"a": 12345678901234567890}),
    ("a true; b false;", {"a": True, "b": False}),
    ("a on; b yes; c none;", {"a": "on", "b": "yes", "c": "none"}),
    ("a word;", {"a": "word"}),
    ('a "str";', {"a": String("str")}),
    ('a "x\\"y";', {"a": String('x"y')}),
    ('a "l1\\\nl2";', {"a": String("l1\nl2")}),
    ('a "back\\\\slash";', {"a": String("back\\\\slash")}),
    ('a "c:\\dir";', {"a": String("c:\\dir")}),
    ('a "";', {"a": String("")}),
    ('a "(" ;', {"a": String("(")}),
    ("a $b;", {"a": Word("$b")}),
    ("div(phi,U) Gauss linear;", {"div(phi,U)": Tokens("Gauss", "linear")}),
    ("div((nuEff*dev2(T(grad(U))))) Gauss linear;", {"div((nuEff*dev2(T(grad(U)))))": Tokens("Gauss", "linear")}),
    ("a (1 2 3);", {"a": np.array([1, 2, 3])}),
    ("a (1 2.5);", {"a": np.array([1.0, 2.5])}),
    ("a ( 1  2\n 3 );", {"a": np.array([1, 2, 3])}),
    ("a ();", {"a": []}),
    ("a (());", {"a": [[]]}),
    ("a 3(1 2 3);", {"a": np.array([1, 2, 3])}),
    ("a 3 (1 2 3);", {"a": np.array([1, 2, 3])}),
    ("a 0();", {"a": []}),
    ("a 3{0.5};", {"a": np.array([0.5, 0.5, 0.5])}),
    ("a 2{7};", {"a": np.array([7, 7])}),
    ("a 2{(1 2 3)};", {"a": np.array([[1, 2, 3], [1, 2, 3]])}),
    ("a ((0 0 0) (1 1 1.5));", {"a": np.array([[0.0, 0, 0], [1, 1, 1.5]])}),
    ("a ( ( 0 0 0 )\n( 1 1 1 ) );", {"a": np.array([[0, 0, 0], [1, 1, 1]])}),
    ("a ((1 2) (3));", {"a": [np.array([1, 2]), np.array([3])]}),
    ("a (((1 2) (3 4)) ((5 6) (7 8)));", {"a": [np.array([[1, 2], [3, 4]]), np.array([[5, 6], [7, 8]])]}),
    ("a 2(4(1 2 3 4) 3(5 6 7));", {"a": [np.array([1, 2, 3, 4]), np.array([5, 6, 7])]}),
    ("a ((a b) (c d));", {"a": [["a", "b"], ["c", "d"]]}),
    ("a (1 (2 3));", {"a": [1, np.array([2, 3])]}),
    ("a (true false);", {"a": [True, False]}),
    ("a (x 1 \"s\");", {"a": ["x", 1, String("s")]}),
    ("a (hex (0 1 2 3 4 5 6 7) (2 2 2) simpleGrading (1 1 1));",
     {"a": ["hex", np.arange(8), np.array([2, 2, 2]), "simpleGrading", np.array([1, 1, 1])]}),
    ("edges (arc 1 5 (1.1 0 0.5));", {"edges": ["arc", 1, 5, np.array([1.1, 0, 0.5])]}),
    ("a (1 /* two */ 2);", {"a": np.array([1, 2])}),
    ("a (1 // two\n 2);", {"a": np.array([1, 2])}),
    ("a { b 1; c { d e; } }", {"a": {"b": 1, "c": {"d": "e"}}}),
    ("a{b 1;}", {"a": {"b": 1}}),
    ("a {}", {"a": {}}),
    ("a;", {"a": None}),
    ("a ;", {"a": None}),
    ("a { $b; c 1; }", {"a": {"$b": None, "c": 1}}),
    ("a 1; a 2;", {"a": 2}),
    ("// c\na 1; /* x\n y */ b 2; // t", {"a": 1, "b": 2}),
    ("a/*x*/1;", {"a": 1}),
    ("a 1;\r\nb 2;\r\n", {"a": 1, "b": 2}),
    ("\ta\t1;\n", {"a": 1}),
    ('"(U|k)" 1;', {"(U|k)": 1}),
    ('"a b" { c 1; }', {"a b": {"c": 1}}),
    ("nu [0 2 -1 0 0 0 0] 1e-06;", {"nu": Dimensioned(None, (0, 2, -1), 1e-06)}),
    ("nu nu [0 2 -1 0 0 0 0] 1e-06;", {"nu": Dimensioned("nu", (0, 2, -1), 1e-06)}),
    ("g [0 1 -2 0 0 0 0] (0 0 -9.81);", {"g": Dimensioned(None, (0, 1, -2), np.array([0, 0, -9.81]))}),
    ("dimensions [0 1 -1 0 0 0 0];", {"dimensions": DimensionSet(0, 1, -1)}),
    ("dimensions [0 1 -1 0 0];", {"dimensions": DimensionSet(0, 1, -1)}),
    ("dimensions [ 0 0.5 0 0 0 0 0 ];", {"dimensions": DimensionSet(0, 0.5)}),
    ("value uniform 0;", {"value": Uniform(0)}),
    ("value uniform 2.5;", {"value": Uniform(2.5)}),
    ("value uniform (1 2 3);", {"value": Uniform(np.array([1, 2, 3]))}),
    ("value nonuniform List<scalar> 3(1 2 3);", {"value": NonUniform(np.array([1.0, 2.0, 3.0]))}),
    ("value nonuniform List<scalar> 2{4};", {"value": NonUniform(np.array([4.0, 4.0]))}),
    ("value nonuniform List<vector> 2((1 2 3) (4 5 6));", {"value": NonUniform(np.array([[1.0, 2, 3], [4, 5, 6]]))}),
    ("value nonuniform List<label> 2(1 2);", {"value": NonUniform(np.array([1, 2]))}),
    ("value nonuniform List<scalar>\n3\n(\n1\n2\n3\n)\n;", {"value": NonUniform(np.array([1.0, 2, 3]))}),
    ("value nonuniform 0();", {"value": NonUniform(np.empty(0))}),
    ("value nonuniform List<scalar> 0();", {"value": NonUniform(np.empty(0))}),
    ("value nonuniform List<vector> 0();", {"value": NonUniform(np.empty((0, 3)))}),
    ("value uniform;", {"value": "uniform"}),
    ("a b c d;", {"a": Tokens("b", "c", "d")}),
    ("a 1 2;", {"a": Tokens(1, 2)}),
    ("a b { c 1; };", {"a": Tokens("b", {"c": 1})}),
    ("2(a {x 1;} b {y 2;})", ["a", {"x": 1}, "b", {"y": 2}]),
    ("3(1 2 3)", np.array([1, 2, 3])),
    ("(1 2)", np.array([1, 2])),
    ("5", 5),
    ("-2.5", -2.5),
    ("2(1 2) 3(1 2 3)", Tokens(np.array([1, 2]), np.array([1, 2, 3]))),
]


@pytest.mark.parametrize(("text", "value"), READ_CASES, ids=[c[0][:40] for c in READ_CASES])
def test_loads(text: str, value: Any) -> None:
    assert same(loads(text), value), loads(text)


HEADER_CASES: list[tuple[str, Any]] = [
    ("FoamFile{format ascii; class scalarField;}\n2(1 2)", np.array([1.0, 2.0])),
    ("FoamFile{class scalarField;}\n3{1e-06}", np.array([1e-6] * 3)),
    ("FoamFile{class labelField;}\n3{7}", np.array([7, 7, 7])),
    ("FoamFile{class labelField;}\n0()", np.empty(0, dtype=np.int64)),
    ("FoamFile{class vectorField;}\n0()", np.empty((0, 3))),
    ("FoamFile{class vectorField;}\n2{(0 0 1)}", np.array([[0.0, 0, 1], [0, 0, 1]])),
    ("FoamFile{class vectorField;}\n1((1 2 3))", np.array([[1.0, 2, 3]])),
    ("FoamFile{class scalarField;}\n(1 2)", np.array([1.0, 2.0])),
    ("FoamFile{class labelList;}\n\n3\n(\n1\n2\n3\n)\n", np.array([1, 2, 3])),
    ("FoamFile{class symmTensorField;}\n1((1 2 3 4 5 6))", np.array([[1.0, 2, 3, 4, 5, 6]])),
]


@pytest.mark.parametrize(("text", "body"), HEADER_CASES, ids=[c[0][10:50] for c in HEADER_CASES])
def test_header_class_types_the_body(text: str, body: np.ndarray) -> None:
    result = loads(text)
    assert set(result) == {"FoamFile", None}
    assert result[None].dtype == body.dtype and result[None].shape == body.shape
    assert np.array_equal(result[None], body)


@pytest.mark.parametrize(
    ("text", "message", "line"),
    [
        ("a 1", "expected ';' ending the entry", 1),
        ("a {\n b 1;\n", "expected '}' closing the dictionary", 3),
        ("a (1 2;", "')' closing the list opened on line 1", 1),
        ("\n\na (\n1\n", "')' closing the list opened on line 3", 5),
        ('a "unterminated;', "a string closed", 1),
        ('a "new\nline";', "a string closed", 1),
        ("a 1;\n/* never closed", "'*/'", 2),
        ('#include "x"', "not supported", 1),
        ('a { #include "x" }', "not supported", 1),
        ("a [0 1 x];", "a dimension exponent", 1),
        ("a [0 0 0 0 0 0 0 0];", "1 to 7 dimension exponents", 1),
        ("a ) ;", "expected a value", 1),
        ("\n\na 1;\nb ;;", "expected a value", 4),
        ("a 1-2;", "expected a number", 1),
        ("a b}", "';' ending the entry", 1),
        ("a div(b;", "balanced parentheses", 1),
        ("}", "expected a value", 1),
        ("FoamFile{class vectorField;}\n2{(1 2 3)", "'}' closing the uniform list", 2),
        ("FoamFile{class scalarField;}\n3(1 2)", "the list announces 3 elements but holds 2", 2),
        ("FoamFile{class labelField;}\n2(1 2.5)", "a list of labels", 2),
        ("FoamFile{class vectorField;}\n2(1 2)", "a list of numbers", 2),
        ("a nonuniform List<vector> 2(1 2);", "a list of numbers", 1),
        ("FoamFile 1;", "FoamFile must be a dictionary", None),
    ],
)
def test_loads_errors(text: str, message: str, line: int | None) -> None:
    with pytest.raises(FoamFileError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")) as info:
        loads(text)
    if line is not None:
        assert str(info.value).startswith(f"<string>:{line}: ")


def test_error_names_file_and_line(tmp_path: Path) -> None:
    path = tmp_path / "broken"
    path.write_text("FoamFile { format ascii; class dictionary; object broken; }\na 1;\nb (1 2;\n")
    with pytest.raises(FoamFileError, match=rf"^{path}:3: expected '\)' closing the list opened on line 3"):
        read_foam_file(path)


def test_missing_and_bad_gzip_files(tmp_path: Path) -> None:
    with pytest.raises(FoamFileError, match="nothere: cannot read"):
        read_foam_file(tmp_path / "nothere")
    (tmp_path / "bad.gz").write_bytes(b"\x1f\x8bnot gzip at all")
    with pytest.raises(FoamFileError, match="not a valid gzip file"):
        read_foam_file(tmp_path / "bad.gz")


def test_loads_keeps_word_and_string_apart() -> None:
    result = loads('a word; b "word"; c $v;')
    assert type(result["a"]) is str and type(result["b"]) is String and type(result["c"]) is Word
    assert dumps(result) == 'a           word;\nb           "word";\nc           $v;\n'


def test_loads_bytes_and_gzip() -> None:
    assert loads(b"a 1;") == {"a": 1}
    assert loads(gzip.compress(b"a 1;")) == {"a": 1}
    assert loads("a \"µm\";".encode()) == {"a": "µm"}


# --------------------------------------------------------------------------
# Round trip: loads(dumps(x)) == x
# --------------------------------------------------------------------------

# Words never start with t, f, u, n or F: no true/false/uniform/nonuniform/FoamFile.
words = st.builds(str.__add__, st.sampled_from("abcxyzABC_"), st.text("abcxyz019_.:<>,|", max_size=6))
texts = st.text(st.characters(codec="utf-8", exclude_characters="\\\x00"), max_size=8)
keys = words | texts.filter(lambda k: not any(c.isspace() or c in "\"'" for c in k)).map(String)
# Finite, and in v1912's readable range: 0 or 1e-300 < |x| <= 1e300.
floats = st.floats(-1e300, 1e300, allow_subnormal=False).filter(lambda x: x == 0 or abs(x) > 1e-300)
ints = st.integers(-(2**63), 2**63 - 1)
vectors = st.tuples(floats, floats, floats)
labels = st.integers(-(2**31), 2**31 - 1)
float_arrays = st.lists(floats, min_size=1, max_size=6).map(np.array) | st.lists(
    vectors, min_size=1, max_size=4
).map(np.array)
int_arrays = st.lists(labels, min_size=1, max_size=6).map(lambda v: np.array(v, dtype=np.int64))
fields = st.one_of(
    st.lists(floats, max_size=12).map(lambda v: np.array(v, dtype=np.float64)),
    st.lists(vectors, max_size=12).map(lambda v: np.array(v, dtype=np.float64).reshape(-1, 3)),
    st.lists(st.tuples(*[floats] * 6), max_size=3).map(lambda v: np.array(v, dtype=np.float64).reshape(-1, 6)),
    st.lists(labels, max_size=12).map(lambda v: np.array(v, dtype=np.int64)),
)
dims = st.lists(st.integers(-4, 4), min_size=7, max_size=7).map(lambda e: DimensionSet(*e))
plain = st.one_of(
    floats,
    ints,
    st.booleans(),
    words,
    texts,
    texts.map(String),
    vectors,
    float_arrays,
    int_arrays,
    st.lists(floats, max_size=12),
    st.lists(ints, max_size=12),
    st.lists(words, max_size=12),
    st.lists(vectors, max_size=4),
    dims,
)
# Entry-level shapes: a whole entry's value, not a list element.
entry_only = st.one_of(
    st.builds(Uniform, floats | ints | vectors),
    st.builds(NonUniform, fields),
    st.builds(Dimensioned, st.none() | words, dims, floats | vectors),
    st.builds(lambda w, rest: Tokens(w, *rest), words, st.lists(words | floats, min_size=1, max_size=3)),
)


def _unambiguous(items: list[Any]) -> bool:
    """A label directly before a list reads as that list's length, in OpenFOAM too."""
    for a, b in itertools.pairwise(items):
        if type(a) is int and a >= 0 and isinstance(b, (list, tuple, np.ndarray)):
            return False
    return True


def _documents(keys: st.SearchStrategy[str]) -> st.SearchStrategy[dict[str, Any]]:
    def nest(children: st.SearchStrategy[Any]) -> st.SearchStrategy[Any]:
        entries = st.dictionaries(keys, children | entry_only | st.none(), max_size=4)
        return entries | st.lists(entries | children, max_size=4).filter(_unambiguous)

    values = st.recursive(plain, nest, max_leaves=12)
    # A top-level FoamFile entry is the header, read as one (so not a document's own entry)
    return st.dictionaries(keys.filter(lambda k: k != "FoamFile"), values | entry_only | st.none(), max_size=6)


documents = _documents(keys)
foam_documents = _documents(words)  # quoted keywords are regular expressions to OpenFOAM


@given(documents)
@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
def test_round_trip(doc: dict[str, Any]) -> None:
    text = dumps(doc)
    assert same(loads(text), doc), text


@given(st.one_of(floats, ints, float_arrays, int_arrays, st.lists(vectors, min_size=1, max_size=5)))
@settings(max_examples=100, deadline=None)
def test_round_trip_bare_values(value: Any) -> None:
    assert same(loads(dumps(value)), value)


@given(floats)
@settings(max_examples=300)
def test_floats_exact(x: float) -> None:
    assert repr(loads(dumps({"x": x}))["x"]) == repr(x)
    arr = loads(dumps({"x": np.array([x, x, 1.0])}))["x"]
    assert arr[0] == x and math.copysign(1, arr[0]) == math.copysign(1, x)


@given(texts)
@settings(max_examples=200)
def test_strings_round_trip(s: str) -> None:
    assert loads(dumps({"s": s}))["s"] == s


@given(st.text(st.sampled_from('ab\\"\n '), max_size=10))
@settings(max_examples=300)
def test_backslashes_round_trip_or_refuse(s: str) -> None:
    try:
        text = dumps(s)
    except FoamFileError as e:
        assert "backslashes" in str(e)
        return
    assert loads("s " + text + ";")["s"] == s


@given(fields)
@settings(max_examples=100, deadline=None)
def test_binary_nonuniform_round_trip(tmp_path_factory: pytest.TempPathFactory, values: np.ndarray) -> None:
    path = tmp_path_factory.mktemp("bin") / "f"
    write_foam_file(path, {"internalField": NonUniform(values), "x": 1}, foam_class="volScalarField", format="binary")
    header, body = read_foam_file(path)
    assert header["format"] == "binary" and header["arch"] == "LSB;label=32;scalar=64"
    assert body["internalField"] == NonUniform(values) and body["x"] == 1
    assert body["internalField"].values.shape == values.shape


# --------------------------------------------------------------------------
# Files
# --------------------------------------------------------------------------


def test_write_foam_file_header_and_atomic_replace(tmp_path: Path) -> None:
    path = tmp_path / "controlDict"
    path.write_text("old contents")
    assert write_foam_file(path, {"endTime": 1}, location="system") == path
    text = path.read_text()
    assert "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n" in text
    assert '    location    "system";\n    object      controlDict;\n}\n' in text
    assert "endTime     1;\n" in text and text.endswith("// ************************************************************************* //\n")
    assert "arch" not in text
    assert sorted(p.name for p in tmp_path.iterdir()) == ["controlDict"]  # no temp file left
    assert (path.stat().st_mode & 0o777) == 0o644
    header, body = read_foam_file(path)
    assert header == {"version": 2.0, "format": "ascii", "class": "dictionary", "location": "system", "object": "controlDict"}
    assert body == {"endTime": 1}
    assert text == foam_file_text({"endTime": 1}, object_name="controlDict", location="system")


def test_failed_write_leaves_old_file(tmp_path: Path) -> None:
    path = tmp_path / "d"
    write_foam_file(path, {"a": 1})
    with pytest.raises(FoamFileError):
        write_foam_file(path, {"a": math.nan})
    assert read_foam_file(path)[1] == {"a": 1}
    assert [p.name for p in tmp_path.iterdir()] == ["d"]


def test_bad_format_argument(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="format"):
        write_foam_file(tmp_path / "d", {}, format="ASCII")


def test_gzip_files(tmp_path: Path) -> None:
    write_foam_file(tmp_path / "U.gz", {"a": [1, 2]}, foam_class="volVectorField")
    raw = (tmp_path / "U.gz").read_bytes()
    assert raw[:2] == b"\x1f\x8b" and b"object      U;" in gzip.decompress(raw)
    for p in (tmp_path / "U.gz", tmp_path / "U"):  # OpenFOAM reads U.gz when U is missing
        header, body = read_foam_file(p)
        assert header["class"] == "volVectorField" and same(body, {"a": [1, 2]})
    write_lagrangian_field(tmp_path / "d.gz", [1.5, 2.5], foam_class="scalarField", format="binary")
    assert list(read_lagrangian_field(tmp_path / "d")) == [1.5, 2.5]


# --------------------------------------------------------------------------
# Lagrangian files
# --------------------------------------------------------------------------


@pytest.mark.parametrize("format", ["ascii", "binary"])
@pytest.mark.parametrize(
    ("foam_class", "values"),
    [
        ("scalarField", np.array([1e-6, 2e-6, 3.5e-6])),
        ("scalarField", np.linspace(0, 1, 37)),
        ("vectorField", np.array([[1.0, 2, 3], [4, 5, 6]])),
        ("vectorField", np.random.default_rng(0).normal(size=(50, 3))),
        ("labelField", np.array([0, -1, 2**31 - 1])),
        ("labelField", np.arange(20)),
        ("symmTensorField", np.arange(12.0).reshape(2, 6)),
        ("tensorField", np.arange(18.0).reshape(2, 9)),
        ("scalarField", np.empty(0)),
        ("vectorField", np.empty((0, 3))),
        ("labelField", []),
    ],
)
def test_lagrangian_field_round_trip(tmp_path: Path, format: str, foam_class: str, values: Any) -> None:
    path = tmp_path / "field"
    write_lagrangian_field(path, values, foam_class=foam_class, format=format)
    header, body = read_foam_file(path)
    assert header["class"] == foam_class and header["format"] == format and header["object"] == "field"
    values = np.asarray(values)
    assert body.dtype == (np.int64 if foam_class == "labelField" else np.float64)
    assert body.shape == (values.shape if values.size else body.shape) and np.array_equal(body, values)
    assert np.array_equal(read_lagrangian_field(path), body)


def test_lagrangian_field_text(tmp_path: Path) -> None:
    write_lagrangian_field(tmp_path / "d", [1e-6, 2e-6, 3e-6], foam_class="scalarField", location="0/lagrangian/cloud")
    text = (tmp_path / "d").read_text()
    assert "\n3(1e-06 2e-06 3e-06)\n" in text and 'location    "0/lagrangian/cloud";' in text
    write_lagrangian_field(tmp_path / "U", np.zeros((0, 3)), foam_class="vectorField")
    assert "\n0()\n" in (tmp_path / "U").read_text()
    write_lagrangian_field(tmp_path / "origId", np.arange(12), foam_class="labelField")
    assert "\n12\n(\n0\n1\n" in (tmp_path / "origId").read_text()
    write_lagrangian_field(tmp_path / "b", [1.5], foam_class="scalarField", format="binary")
    raw = (tmp_path / "b").read_bytes()
    assert b'arch        "LSB;label=32;scalar=64";' in raw and b"\n1\n(" + np.float64(1.5).tobytes() + b")\n" in raw


@pytest.mark.parametrize(
    ("foam_class", "values", "message"),
    [
        ("labelField", [1.5], "integer"),
        ("vectorField", [1.0, 2.0, 3.0], "shape"),
        ("scalarField", [[1.0, 2.0, 3.0]], "shape"),
        ("volScalarField", [1.0], "foam_class"),
        ("scalarField", ["a"], "numbers"),
        ("scalarField", [math.nan], "finite"),
    ],
)
def test_lagrangian_field_errors(tmp_path: Path, foam_class: str, values: Any, message: str) -> None:
    with pytest.raises(FoamFileError, match=message):
        write_lagrangian_field(tmp_path / "f", values, foam_class=foam_class)
    assert not list(tmp_path.iterdir())


def test_read_lagrangian_field_refuses_dictionaries(tmp_path: Path) -> None:
    write_foam_file(tmp_path / "d", {"a": 1})
    with pytest.raises(FoamFileError, match="field file"):
        read_lagrangian_field(tmp_path / "d")
    with pytest.raises(FoamFileError, match="positions file"):
        read_positions(tmp_path / "d")
    with pytest.raises(FoamFileError, match="coordinates file"):
        read_coordinates(tmp_path / "d")


@pytest.mark.parametrize("format", ["ascii", "binary"])
def test_positions_round_trip(tmp_path: Path, format: str) -> None:
    pts = np.random.default_rng(1).random((7, 3))
    cells = np.array([0, 1, -1, 3, 4, 5, 2**31 - 1])
    write_positions(tmp_path / "positions", pts, cells, format=format, foam_class="Cloud<solidParticle>")
    header, body = read_foam_file(tmp_path / "positions")
    assert header["class"] == "Cloud<solidParticle>" and header["object"] == "positions"
    assert isinstance(body, Positions) and np.array_equal(body.points, pts) and np.array_equal(body.cells, cells)
    assert body.points.dtype == np.float64 and body.cells.dtype == np.int64
    write_positions(tmp_path / "positions", pts, format=format)
    assert np.array_equal(read_positions(tmp_path / "positions").cells, [-1] * 7)
    write_positions(tmp_path / "positions", np.empty((0, 3)), format=format)
    p = read_positions(tmp_path / "positions")
    assert p.points.shape == (0, 3) and p.cells.shape == (0,)


def test_positions_text_and_bytes(tmp_path: Path) -> None:
    write_positions(tmp_path / "a", [[0.1, 0.2, 0.3], [1.0, 2.0, 3.0]], [5, -1])
    assert "\n2\n(\n(0.1 0.2 0.3) 5\n(1.0 2.0 3.0) -1\n)\n" in (tmp_path / "a").read_text()
    write_positions(tmp_path / "b", [[0.1, 0.2, 0.3]], [5], format="binary")
    record = b"(" + np.array([0.1, 0.2, 0.3]).tobytes() + np.int32(5).tobytes() + b")"
    assert len(record) == 30  # positionsCompat1706 up to facei: 3 doubles + int32
    assert b"\n1\n(\n" + record + b"\n)\n" in (tmp_path / "b").read_bytes()


@pytest.mark.parametrize(
    ("points", "cells", "message"),
    [
        ([1.0, 2.0, 3.0], None, "shape"),
        ([[1.0, 2.0]], None, "shape"),
        ([[0.0, 0.0, 0.0]], [0, 1], "cells must be 1 integers"),
        ([[0.0, 0.0, 0.0]], [0.5], "integers"),
        ([[math.nan, 0.0, 0.0]], None, "nan"),
    ],
)
def test_positions_errors(tmp_path: Path, points: Any, cells: Any, message: str) -> None:
    with pytest.raises(FoamFileError, match=message):
        write_positions(tmp_path / "positions", points, cells)


CLOUD = "FoamFile { format ascii; class Cloud<passiveParticle>; object %s; }\n"


@pytest.mark.parametrize(
    ("body", "points", "cells"),
    [
        ("2\n(\n(0.1 0.2 0.3) 0\n(1 2 3) -1\n)\n", [[0.1, 0.2, 0.3], [1, 2, 3]], [0, -1]),
        ("2((0.1 0.2 0.3) 0 (1 2 3) -1)", [[0.1, 0.2, 0.3], [1, 2, 3]], [0, -1]),
        ("(\n( 0.1 0.2 0.3 ) 0\n)", [[0.1, 0.2, 0.3]], [0]),
        ("2\n(\n(0.1 0.2 0.3) 0 // first\n/* second */ (1 2 3) 3\n)", [[0.1, 0.2, 0.3], [1, 2, 3]], [0, 3]),
        ("0\n(\n)\n", np.empty((0, 3)), []),
        ("0()", np.empty((0, 3)), []),
    ],
)
def test_read_ascii_positions(body: str, points: Any, cells: Any) -> None:
    result = loads(CLOUD % "positions" + body)[None]
    assert isinstance(result, Positions)
    assert np.array_equal(result.points, np.asarray(points, dtype=float).reshape(-1, 3))
    assert np.array_equal(result.cells, cells) and result.cells.dtype == np.int64


def test_read_ascii_coordinates() -> None:
    text = CLOUD % "coordinates" + "2\n(\n(0.4 0.2 0.2 0.2) 0 12 1\n(0.25 0.25 0.25 0.25) 7 11 2\n)\n"
    c = loads(text)[None]
    assert isinstance(c, Coordinates)
    assert np.array_equal(c.barycentric, [[0.4, 0.2, 0.2, 0.2], [0.25] * 4])
    assert list(c.cells) == [0, 7] and list(c.tet_faces) == [12, 11] and list(c.tet_points) == [1, 2]


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ("2\n(\n(0.1 0.2 0.3) 0\n)\n", "the list announces 2 particles but holds 1"),
        ("1\n(\n(0.1 0.2) 0\n)\n", "a particle written as \\(x y z\\) celli"),
        ("1\n(\n(0.1 0.2 0.3) 0.5\n)\n", "a label"),
        ("1\n(\n(0.1 0.2 0.3) 0\n", "a particle written as"),
        ("[1]", "the number of particles"),
    ],
)
def test_read_positions_errors(body: str, message: str) -> None:
    with pytest.raises(FoamFileError, match=message):
        loads(CLOUD % "positions" + body)


def _binary(foam_class: str, obj: str, body: bytes, arch: str = "LSB;label=32;scalar=64") -> bytes:
    head = f'FoamFile\n{{\n format binary;\n arch "{arch}";\n class {foam_class};\n object {obj};\n}}\n'
    return head.encode() + body + b"\n// end\n"


def test_read_binary_lists_by_hand() -> None:
    x = np.array([1.5, -2.0, 1e-300])
    assert np.array_equal(loads(_binary("scalarField", "d", b"\n3\n(" + x.tobytes() + b")"))[None], x)
    lab = np.array([3, -1, 40], dtype="<i4")
    got = loads(_binary("labelField", "origId", b"3(" + lab.tobytes() + b")"))[None]
    assert got.dtype == np.int64 and list(got) == [3, -1, 40]
    got = loads(_binary("labelList", "owner", b"3(" + lab.astype("<i8").tobytes() + b")", "LSB;label=64;scalar=64"))[None]
    assert list(got) == [3, -1, 40]
    got = loads(_binary("scalarField", "d", b"3(" + x.astype(">f8").tobytes() + b")", "MSB;label=32;scalar=64"))[None]
    assert np.array_equal(got, x)
    got = loads(_binary("scalarField", "d", b"3(" + x.astype("<f4").tobytes() + b")", "LSB;label=32;scalar=32"))[None]
    assert np.array_equal(got, x.astype(np.float32))
    assert loads(_binary("scalarField", "d", b"\n0\n"))[None].shape == (0,)  # binary empty: no parentheses
    assert loads(_binary("vectorField", "U", b"\n0\n"))[None].shape == (0, 3)
    # raw bytes that look like syntax: '(' ')' ';' '"' '/' newlines
    tricky = np.frombuffer(b'();"/*\n//' + b"\x00" * 7, dtype="<f8")
    assert np.array_equal(loads(_binary("scalarField", "d", b"2(" + tricky.tobytes() + b")"))[None], tricky, equal_nan=True)
    # a dictionary in binary format: typed lists raw, other lists text
    body = b"a nonuniform List<scalar> 3(" + x.tobytes() + b"); b (1 2); c List<word> 1(wall); d nonuniform List<label> 0;"
    got = loads(_binary("dictionary", "x", body))
    assert got["a"] == NonUniform(x) and list(got["b"]) == [1, 2] and got["c"] == Tokens("List<word>", ["wall"])
    assert got["d"] == NonUniform(np.empty(0, dtype=np.int64))
    # an untyped counted list in binary: text if it reads as text, else raw (scalars first)
    got = loads(_binary("dictionary", "x", b"a 1(wall); b 2(" + x[:2].tobytes() + b");"))
    assert got["a"] == ["wall"] and np.array_equal(got["b"], x[:2])
    with pytest.raises(FoamFileError, match="24 bytes of binary data"):
        loads(_binary("scalarField", "d", b"3(" + x[:2].tobytes() + b")"))


def test_read_binary_positions_by_hand() -> None:
    rec = np.zeros(2, dtype=[("o", "u1"), ("p", "<f8", 3), ("c", "<i4"), ("e", "u1")])
    rec["o"], rec["e"], rec["p"], rec["c"] = 40, 41, [[0.1, 0.2, 0.3], [1, 2, 3]], [4, -1]
    raws = [r.tobytes() for r in rec]
    for sep in (b"\n", b" \n\t"):  # OpenFOAM's layout, and any other whitespace
        p = loads(_binary("Cloud<passiveParticle>", "positions", b"2\n(\n" + sep.join(raws) + b"\n)"))[None]
        assert np.array_equal(p.points, rec["p"]) and list(p.cells) == [4, -1]
    with pytest.raises(FoamFileError, match="binary particle record 1 of 2"):
        loads(_binary("Cloud<passiveParticle>", "positions", b"2\n(\n" + raws[0] + b"\n" + raws[1][:-3] + b")"))


# --------------------------------------------------------------------------
# Speed
# --------------------------------------------------------------------------


@pytest.fixture(scope="module")
def big_cloud(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, np.ndarray, np.ndarray]:
    folder = tmp_path_factory.mktemp("big")
    rng = np.random.default_rng(3)
    pts, cells = rng.random((100_000, 3)), rng.integers(0, 10**6, 100_000)
    write_lagrangian_field(folder / "U", pts, foam_class="vectorField")
    write_positions(folder / "positions", pts, cells)
    write_foam_file(folder / "field", {"internalField": NonUniform(pts)})
    return folder, pts, cells


@pytest.mark.parametrize("name", ["U", "positions", "field"])
def test_reading_100k_particles_is_fast(big_cloud: tuple[Path, np.ndarray, np.ndarray], name: str) -> None:
    folder, pts, cells = big_cloud
    start = time.perf_counter()
    _, body = read_foam_file(folder / name)
    elapsed = time.perf_counter() - start
    if name == "positions":
        assert np.array_equal(body.points, pts) and np.array_equal(body.cells, cells)
    else:
        assert np.array_equal(body if name == "U" else body["internalField"].values, pts)
    assert elapsed < 0.8, f"{elapsed:.2f} s to read 100,000 particles"


# --------------------------------------------------------------------------
# OpenFOAM's own tools read what we write, and we read what they write
# --------------------------------------------------------------------------


def foam(*args: str, cwd: Path | None = None) -> str:
    result = subprocess.run(args, cwd=cwd, env=FOAM_ENV, capture_output=True, text=True, timeout=60, check=False)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    return result.stdout


def close(actual: Any, expected: Any) -> bool:
    """Like same(), but numbers compare by value: OpenFOAM writes 2.0 as 2."""
    if isinstance(expected, dict):
        return isinstance(actual, dict) and list(actual) == list(expected) and all(close(actual[k], expected[k]) for k in expected)
    if isinstance(expected, Uniform):
        return isinstance(actual, Uniform) and close(actual.value, expected.value)
    if isinstance(expected, NonUniform):
        return isinstance(actual, NonUniform) and close(actual.values, expected.values)
    if isinstance(expected, Dimensioned):
        return (
            isinstance(actual, Dimensioned)
            and actual.name == expected.name
            and actual.dims == expected.dims
            and close(actual.value, expected.value)
        )
    if isinstance(expected, (list, tuple, np.ndarray)):
        if not isinstance(actual, (list, tuple, np.ndarray)) or len(actual) != len(expected):
            return False
        try:
            a, e = np.asarray(actual), np.asarray(expected)
            if a.dtype.kind in "iuf" and e.dtype.kind in "iuf":
                return a.shape == e.shape and bool(np.array_equal(a, e))
        except ValueError:
            pass
        return all(map(close, actual, expected))
    if isinstance(expected, bool):
        return actual is expected
    if isinstance(expected, (int, float)):
        return isinstance(actual, (int, float)) and not isinstance(actual, bool) and float(actual) == float(expected)
    return bool(actual == expected)


@given(foam_documents)
@settings(
    max_examples=25,
    deadline=None,
    phases=[Phase.explicit, Phase.reuse, Phase.generate],  # shrinking would rerun OpenFOAM hundreds of times
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
def test_foam_dictionary_reads_what_we_write(tmp_path: Path, doc: dict[str, Any]) -> None:
    path = tmp_path / "dict"
    write_foam_file(path, doc)
    expanded = loads(foam("foamDictionary", "-precision", "17", "-expand", str(path)))
    expanded.pop("FoamFile")
    assert close(expanded, doc), path.read_text()


def test_foam_dictionary_entries(tmp_path: Path) -> None:
    doc: dict[str, Any] = {
        "nu": Dimensioned("nu", (0, 2, -1), 1e-6),
        "g": Dimensioned(None, (0, 1, -2), (0, 0, -9.81)),
        "U": Uniform((0.0, 0.0, 1.5)),
        "scheme": Tokens("Gauss", "linear"),
        "s": String('he said "hi"\nand left'),
        "sub": {"deeper": {"x": 0.1}},
        "names": ["a", "b c"],
        "field": NonUniform(np.array([1 / 3, 2 / 3])),
        "on": True,
    }
    path = tmp_path / "dict"
    write_foam_file(path, doc)
    for key, value in doc.items():
        entry, expected = ("sub/deeper", value["deeper"]) if key == "sub" else (key, value)
        text = foam("foamDictionary", "-precision", "17", "-entry", entry, "-value", str(path))
        got = loads(f"x {text}" if key == "sub" else f"x {text};")["x"]
        assert close(got, expected), (key, text)
    (tmp_path / "zipped.gz").write_bytes(gzip.compress(path.read_bytes()))
    assert foam("foamDictionary", "-entry", "nu", "-value", str(tmp_path / "zipped")).strip() == "nu [ 0 2 -1 0 0 0 0 ] 1e-06"


@pytest.fixture(scope="module")
def foam_case(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 2x2x2 box with a 5-particle cloud, converted by foamFormatConvert.

    in0/: our ascii files; 0/: OpenFOAM's binary conversion of them.
    in1/: our binary files; 1/: OpenFOAM's gzipped ascii conversion of them.
    2/: OpenFOAM's gzipped ascii conversion of its own binary 0/.
    polyMesh.ascii/, polyMesh.binary/: blockMesh's mesh in both formats.
    """
    root = tmp_path_factory.mktemp("case")

    def control(fmt: str, compression: bool = False) -> None:
        write_foam_file(root / "system/controlDict", {
            "application": "none", "startFrom": "startTime", "startTime": 0, "stopAt": "endTime",
            "endTime": 1, "deltaT": 1, "writeControl": "timeStep", "writeInterval": 1,
            "writeFormat": fmt, "writePrecision": 17, "writeCompression": compression,
            "timeFormat": "general", "timePrecision": 6,
        }, location="system")

    (root / "system").mkdir()
    (root / "constant").mkdir()
    control("ascii")
    write_foam_file(root / "system/blockMeshDict", {
        "scale": 1,
        "vertices": [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)],
        "blocks": ["hex", list(range(8)), [2, 2, 2], "simpleGrading", (1, 1, 1)],
        "boundary": ["walls", {"type": "wall", "faces": [
            [0, 4, 7, 3], [2, 6, 5, 1], [1, 5, 4, 0], [3, 7, 6, 2], [0, 3, 2, 1], [4, 5, 6, 7]]}],
    }, location="system")
    schemes = ["ddtSchemes", "gradSchemes", "divSchemes", "laplacianSchemes", "interpolationSchemes", "snGradSchemes"]
    write_foam_file(root / "system/fvSchemes", {s: {} for s in schemes})
    write_foam_file(root / "system/fvSolution", {})
    foam("blockMesh", cwd=root)
    shutil.copytree(root / "constant/polyMesh", root / "polyMesh.ascii")

    rng = np.random.default_rng(0)
    for time_name, fmt in (("0", "ascii"), ("1", "binary")):
        t = root / time_name
        cloud = t / "lagrangian/cloud"
        cloud.mkdir(parents=True)
        (t / "uniform/lagrangian/cloud").mkdir(parents=True)
        write_foam_file(t / "uniform/lagrangian/cloud/cloudProperties", {"geometry": "positions"})
        write_positions(cloud / "positions", rng.uniform(0.05, 0.95, (5, 3)), format=fmt)
        write_lagrangian_field(cloud / "d", rng.uniform(1e-7, 1e-5, 5), foam_class="scalarField", format=fmt)
        write_lagrangian_field(cloud / "U", rng.normal(size=(5, 3)), foam_class="vectorField", format=fmt)
        write_lagrangian_field(cloud / "origId", np.arange(5), foam_class="labelField", format=fmt)
        write_lagrangian_field(cloud / "origProcId", np.zeros(5, int), foam_class="labelField", format=fmt)
        write_foam_file(t / "p", {
            "dimensions": DimensionSet(0, 2, -2),
            "internalField": NonUniform(rng.normal(size=8)),
            "boundaryField": {"walls": {"type": "zeroGradient"}},
        }, foam_class="volScalarField", format=fmt)
        write_foam_file(t / "Uf", {
            "dimensions": DimensionSet(0, 1, -1),
            "internalField": NonUniform(rng.normal(size=(8, 3))),
            "boundaryField": {"walls": {"type": "fixedValue", "value": NonUniform(rng.normal(size=(24, 3)))}},
        }, foam_class="volVectorField", format=fmt)
        shutil.copytree(t, root / f"in{time_name}")

    control("binary")
    foam("foamFormatConvert", "-time", "0", cwd=root)
    shutil.copytree(root / "constant/polyMesh", root / "polyMesh.binary")
    shutil.copytree(root / "0", root / "2")
    control("ascii", compression=True)
    foam("foamFormatConvert", "-time", "1:2", cwd=root)
    return root


def test_openfoam_binary_and_ascii_mesh(foam_case: Path) -> None:
    bin_, asc = foam_case / "polyMesh.binary", foam_case / "polyMesh.ascii"
    assert read_foam_file(bin_ / "points")[0]["format"] == "binary"
    points = read_foam_file(bin_ / "points")[1]
    assert points.shape == (27, 3) and np.array_equal(points, read_foam_file(asc / "points")[1])
    assert set(np.unique(points)) == {0.0, 0.5, 1.0}
    for name in ("owner", "neighbour"):
        b, a = read_foam_file(bin_ / name)[1], read_foam_file(asc / name)[1]
        assert b.dtype == np.int64 and np.array_equal(a, b)
    assert read_foam_file(asc / "owner")[0]["note"] == "nPoints:27  nCells:8  nFaces:36  nInternalFaces:12"
    header, (offsets, labels) = read_foam_file(bin_ / "faces")
    assert header["class"] == "faceCompactList" and len(offsets) == 37
    faces = read_foam_file(asc / "faces")[1]  # faceList: 36 x 4(...)
    assert faces.shape == (36, 4) and np.array_equal(labels.reshape(36, 4), faces) and np.array_equal(offsets, np.arange(0, 148, 4))
    boundary = read_foam_file(bin_ / "boundary")[1]
    assert boundary[0] == "walls" and boundary[1] == {"type": "wall", "inGroups": ["wall"], "nFaces": 24, "startFace": 12}


@pytest.mark.parametrize(("ours", "theirs", "their_format"), [("in0", "0", "binary"), ("in1", "1", "ascii")])
def test_openfoam_reads_our_files_and_we_read_theirs(foam_case: Path, ours: str, theirs: str, their_format: str) -> None:
    mine, conv = foam_case / ours, foam_case / theirs
    assert (conv / "p.gz").exists() == (their_format == "ascii")  # read_foam_file finds p.gz for p
    for name in ("d", "U", "origProcId"):
        header, body = read_foam_file(conv / "lagrangian/cloud" / name)
        assert header["format"] == their_format
        assert np.array_equal(body, read_lagrangian_field(mine / "lagrangian/cloud" / name)), name
    before, after = read_positions(mine / "lagrangian/cloud/positions"), read_positions(conv / "lagrangian/cloud/positions")
    assert np.allclose(before.points, after.points, rtol=0, atol=1e-15)  # via barycentric coordinates
    assert list(before.cells) == [-1] * 5 and all(0 <= c < 8 for c in after.cells)
    coords = read_coordinates(conv / "lagrangian/cloud/coordinates")
    assert np.array_equal(coords.cells, after.cells) and np.allclose(coords.barycentric.sum(axis=1), 1)
    for name in ("p", "Uf"):
        h_mine, b_mine = read_foam_file(mine / name)
        h_conv, b_conv = read_foam_file(conv / name)
        assert h_conv["format"] == their_format and h_conv["class"] == h_mine["class"]
        assert b_conv["internalField"] == b_mine["internalField"]
        assert b_conv["boundaryField"] == b_mine["boundaryField"] and b_conv["dimensions"] == b_mine["dimensions"]


def test_openfoam_binary_cloud_equals_its_ascii(foam_case: Path) -> None:
    binary, ascii_ = foam_case / "0/lagrangian/cloud", foam_case / "2/lagrangian/cloud"
    assert read_foam_file(binary / "coordinates")[0]["format"] == "binary"
    assert read_foam_file(ascii_ / "coordinates")[0]["format"] == "ascii"
    for a, b in zip(read_coordinates(binary / "coordinates"), read_coordinates(ascii_ / "coordinates")):
        assert a.dtype == b.dtype and np.array_equal(a, b)
    for a, b in zip(read_positions(binary / "positions"), read_positions(ascii_ / "positions")):
        assert np.array_equal(a, b)
    assert np.array_equal(read_lagrangian_field(binary / "origId"), read_lagrangian_field(ascii_ / "origId"))
    assert "5{-1}" in gzip.decompress((ascii_ / "origId.gz").read_bytes()).decode()  # read as 5 labels
    assert list(read_lagrangian_field(ascii_ / "origId")) == [-1] * 5

"""The type stubs (python/dta.pyi): every public name of the module, and every public member of its
classes, is declared; the stub is valid Python; it sits beside the module in the build tree."""
import ast
import os
import pathlib

import dta

STUB = pathlib.Path(__file__).resolve().parents[1] / "dta.pyi"


def declared():
    """{top-level name: set of member names (classes) or None}"""
    tree = ast.parse(STUB.read_text(), filename=str(STUB))
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
            names[node.name] = members
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            names[node.name] = None
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = None
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    names[t.id] = None
    return names


def test_every_public_name_is_in_the_stub():
    stub = declared()
    public = [n for n in dir(dta) if not n.startswith("_")] + ["__version__"]
    missing = [n for n in public if n not in stub]
    assert not missing, f"not in python/dta.pyi: {missing}"


def test_every_public_member_of_a_class_is_in_the_stub():
    stub = declared()
    missing = []
    for name in dir(dta):
        obj = getattr(dta, name)
        if name.startswith("_") or not isinstance(obj, type) or issubclass(obj, BaseException):
            continue
        for member in vars(obj):
            if not member.startswith("_") and member not in stub[name]:
                missing.append(f"{name}.{member}")
    assert not missing, f"not in python/dta.pyi: {missing}"


def test_the_stub_names_nothing_the_module_lacks():
    helpers = {"ArrayLike", "Result"}  # type aliases of the stub itself
    extra = [n for n in declared() if n not in helpers and not hasattr(dta, n)]
    assert not extra, f"in python/dta.pyi but not in the module: {extra}"


def test_the_stub_is_beside_the_module():
    beside = pathlib.Path(dta.__file__).with_name("dta.pyi")
    assert beside.is_file(), f"{beside} is missing (the build copies python/dta.pyi there)"
    assert beside.read_text() == STUB.read_text()

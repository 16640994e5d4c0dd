"""Every public function, class, method and property has a docstring, and the shipped stubs
(mrm_ftc.pyi) name exactly the module's public API."""
import ast
import inspect
import pathlib

import mrm_ftc

STUBS = pathlib.Path(mrm_ftc.__file__).with_name("mrm_ftc.pyi")


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_everything_has_a_docstring():
    assert mrm_ftc.__doc__
    for name in public(mrm_ftc):
        obj = getattr(mrm_ftc, name)
        assert (obj.__doc__ or "").strip(), name
        if inspect.isclass(obj) and obj is not mrm_ftc.InputError:
            for member in public(obj):
                assert (getattr(obj, member).__doc__ or "").strip(), f"{name}.{member}"


def test_units_or_sides_in_the_numeric_docs():
    # Torques say which side; every numeric field of the step API says its unit.
    for prop in ("t", "q", "dq", "tau_s", "q_ref", "dq_ref", "ddq_ref", "control_period"):
        doc = getattr(mrm_ftc.Simulator, prop).__doc__
        assert any(u in doc for u in (" s", "rad", "N m")), prop
    assert "JOINT side" in mrm_ftc.Simulator.tau_s.__doc__
    assert "MOTOR side" in mrm_ftc.Simulator.step.__doc__
    assert "MOTOR side" in mrm_ftc.JointController.u.__doc__


def test_stubs_match_the_module():
    tree = ast.parse(STUBS.read_text())
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    top = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef)) and not n.name.startswith("_")}
    assert top == public(mrm_ftc)

    def members(node):  # with the stub's base classes' members
        own = {n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
        for base in node.bases:
            if isinstance(base, ast.Name) and base.id in classes:
                own |= members(classes[base.id])
        return own

    for name, node in classes.items():
        if name != "InputError" and not name.startswith("_"):
            assert members(node) == public(getattr(mrm_ftc, name)), name

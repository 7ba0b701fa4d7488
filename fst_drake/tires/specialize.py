"""Partial evaluation of the Magic Formula for one file's coefficients (the simulation's fast path).

The formula in :mod:`fst_drake.tires.mf_equations` reads every coefficient as
``c.NAME`` and computes every term, also the many whose coefficients are zero
in a given file. For the simulation loop (four wheels, every millisecond) this
module rewrites the formula's syntax tree for one :class:`MFCoefficients`:
each ``c.NAME`` becomes the number, branches on the file's flags are resolved,
and arithmetic is folded (``0 * x -> 0``, ``x + 0 -> x``, ``x * 1 -> x``,
constant sub-expressions evaluated, constants propagated through the
straight-line body, assignments nobody reads dropped). The result is compiled
into an ordinary Python function with the same signature and results.

``0 * x -> 0`` assumes finite operands, which holds for any operating point the
formula accepts (finite load, slips and speed). The tests compare the
specialised function with the general one on random operating points for every
reference file.
"""

from __future__ import annotations

import ast
import inspect
import math
import textwrap
from collections.abc import Callable

__all__ = ["specialize", "specialized_source"]

_PURE = {
    "atan": math.atan,
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "sqrt": math.sqrt,
    "exp": math.exp,
    "fabs": abs,
}


def _const(node: ast.AST) -> bool:
    return (
        isinstance(node, ast.Constant)
        and isinstance(node.value, (int, float, bool))
        and not isinstance(node.value, str)
    )


def _is(node: ast.AST, value: float) -> bool:
    return _const(node) and not isinstance(node.value, bool) and node.value == value


class _Fold(ast.NodeTransformer):
    """Substitute coefficients and constants, fold arithmetic."""

    def __init__(self, coeffs, env: dict[str, ast.Constant], pure: dict[str, Callable]):
        self.coeffs = coeffs
        self.env = env
        self.pure = pure

    def visit_Attribute(self, node: ast.Attribute) -> ast.AST:
        if isinstance(node.value, ast.Name) and node.value.id == "c":
            value = getattr(self.coeffs, node.attr, None)
            if isinstance(value, (bool, int, float)) and math.isfinite(float(value)):
                return ast.copy_location(ast.Constant(value), node)
        return self.generic_visit(node)

    def visit_Name(self, node: ast.Name) -> ast.AST:
        if isinstance(node.ctx, ast.Load) and node.id in self.env:
            return ast.copy_location(ast.Constant(self.env[node.id].value), node)
        if isinstance(node.ctx, ast.Load) and node.id in ("EPS", "_TWO_OVER_PI"):
            from fst_drake.tires import mf_equations

            return ast.copy_location(ast.Constant(getattr(mf_equations, node.id)), node)
        return node

    def visit_UnaryOp(self, node: ast.UnaryOp) -> ast.AST:
        self.generic_visit(node)
        if _const(node.operand):
            return ast.copy_location(ast.Constant(_eval(node)), node)
        return node

    def visit_BinOp(self, node: ast.BinOp) -> ast.AST:
        self.generic_visit(node)
        left, right, op = node.left, node.right, node.op
        if _const(left) and _const(right):
            return ast.copy_location(ast.Constant(_eval(node)), node)
        if isinstance(op, ast.Mult):
            if _is(left, 0.0) or _is(right, 0.0):
                return ast.copy_location(ast.Constant(0.0), node)
            if _is(left, 1.0):
                return right
            if _is(right, 1.0):
                return left
        elif isinstance(op, ast.Add):
            if _is(left, 0.0):
                return right
            if _is(right, 0.0):
                return left
        elif isinstance(op, ast.Sub):
            if _is(right, 0.0):
                return left
            if _is(left, 0.0):
                return ast.copy_location(ast.UnaryOp(ast.USub(), right), node)
        elif isinstance(op, ast.Div):
            if _is(left, 0.0):
                return ast.copy_location(ast.Constant(0.0), node)
            if _is(right, 1.0):
                return left
        return node

    def visit_Compare(self, node: ast.Compare) -> ast.AST:
        self.generic_visit(node)
        if _const(node.left) and all(_const(x) for x in node.comparators):
            return ast.copy_location(ast.Constant(_eval(node)), node)
        return node

    def visit_BoolOp(self, node: ast.BoolOp) -> ast.AST:
        self.generic_visit(node)
        if all(_const(v) for v in node.values):
            return ast.copy_location(ast.Constant(_eval(node)), node)
        return node

    def visit_Call(self, node: ast.Call) -> ast.AST:
        self.generic_visit(node)
        if (
            isinstance(node.func, ast.Name)
            and node.func.id in self.pure
            and not node.keywords
            and all(_const(a) for a in node.args)
        ):
            return ast.copy_location(ast.Constant(self.pure[node.func.id](*[a.value for a in node.args])), node)
        return node


def _eval(node: ast.AST):
    expr = ast.Expression(body=node)
    ast.fix_missing_locations(expr)
    return eval(compile(expr, "<fold>", "eval"), {})


def _fold_body(body: list[ast.stmt], coeffs, env: dict, pure: dict) -> list[ast.stmt]:
    """Fold a straight-line body in order, inlining branches whose test is a constant."""
    out: list[ast.stmt] = []
    for stmt in body:
        if isinstance(stmt, ast.If):
            test = _Fold(coeffs, env, pure).visit(stmt.test)
            if _const(test):
                out.extend(_fold_body(stmt.body if test.value else stmt.orelse, coeffs, env, pure))
                continue
            raise ValueError("the formula may only branch on the file's flags")
        if isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant):
            continue  # docstring
        stmt = _Fold(coeffs, env, pure).visit(stmt)
        if isinstance(stmt, ast.Assign):
            names = [t.id for t in stmt.targets if isinstance(t, ast.Name)]
            if len(names) == 1 and len(stmt.targets) == 1:
                if _const(stmt.value):
                    env[names[0]] = stmt.value
                    continue  # propagated; re-emitted below if still needed
                env.pop(names[0], None)
            else:
                for t in stmt.targets:
                    for n in ast.walk(t):
                        if isinstance(n, ast.Name):
                            env.pop(n.id, None)
        out.append(stmt)
    return out


def _drop_dead(body: list[ast.stmt]) -> list[ast.stmt]:
    """Remove assignments whose targets are never read afterwards (straight-line code)."""
    live: set[str] = set()
    kept: list[ast.stmt] = []
    for stmt in reversed(body):
        if isinstance(stmt, ast.Assign) and len(stmt.targets) == 1 and isinstance(stmt.targets[0], ast.Name):
            if stmt.targets[0].id not in live:
                continue
            live.discard(stmt.targets[0].id)
        for n in ast.walk(stmt.value if isinstance(stmt, ast.Assign) else stmt):
            if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load):
                live.add(n.id)
        kept.append(stmt)
    return list(reversed(kept))


# Compiled functions by (template, coefficients' values, namespace): a car's left and
# right tires share one file's coefficients, so each axle's formula is compiled once.
_COMPILED: dict[tuple, Callable] = {}


def specialize(template: Callable, coeffs, namespace: dict) -> Callable:
    """Compile ``template`` (a function of ``(c, ...)``) with ``coeffs`` folded in.

    ``namespace`` supplies the names the body calls (``atan``, ``min1``, ...);
    the returned function keeps the template's signature, ``c`` included, so
    that it is a drop-in replacement.
    """
    key = (
        template.__module__,
        template.__qualname__,
        repr(sorted(vars(coeffs).items())),
        tuple(sorted((k, id(v)) for k, v in namespace.items())),
    )
    if key not in _COMPILED:
        _COMPILED[key] = _specialize(template, coeffs, namespace)
    return _COMPILED[key]


def specialized_source(template: Callable, coeffs, namespace: dict) -> tuple[str, str]:
    """``(name, source)`` of ``template`` specialised for ``coeffs``: the function :func:`specialize`
    compiles, as Python source (for another compiler, e.g. numba)."""
    module, name = _specialized_module(template, coeffs, namespace)
    return name, ast.unparse(module)


def _specialized_module(template: Callable, coeffs, namespace: dict) -> tuple[ast.Module, str]:
    source = textwrap.dedent(inspect.getsource(template))
    tree = ast.parse(source)
    fn = tree.body[0]
    assert isinstance(fn, ast.FunctionDef)
    pure = dict(_PURE)
    pure.update({k: v for k, v in namespace.items() if k in ("min1", "sgn", "sign0", "power")})
    env: dict[str, ast.Constant] = {}
    body = _fold_body(fn.body, coeffs, env, pure)
    # The return value may name propagated constants: put them back as literals.
    body = [_Fold(coeffs, env, pure).visit(s) if isinstance(s, ast.Return) else s for s in body]
    fn.body = _drop_dead(body)
    fn.decorator_list = []
    fn.name = f"{fn.name}_specialised"
    module = ast.Module(body=[fn], type_ignores=[])
    ast.fix_missing_locations(module)
    return module, fn.name


def _specialize(template: Callable, coeffs, namespace: dict) -> Callable:
    module, name = _specialized_module(template, coeffs, namespace)
    scope = dict(namespace)
    exec(compile(module, f"<Magic Formula for {getattr(coeffs, 'source', '?')}>", "exec"), scope)
    return scope[name]

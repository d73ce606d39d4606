"""Type checking a processor body against its environment and lowering it to IR, in one pass.

The pass records what the code reads and writes (for the checks of code against graph), which
states it integrates, and every type error with its line and column; it never raises.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any, NoReturn, cast

from codegen import ir
from codegen.diagnostics import Diagnostic, error
from codegen.ir import RefKind
from codegen.lang import ast, builtins
from codegen.lang.lookups import Questions, Recorder, answers_alike
from codegen.lang.types import BOOL, FLOAT, INT, Type, canonical
from codegen.model.document import StateClass
from codegen.model.names import CONSTANTS

INT_MIN, INT_MAX = -(2**31), 2**31 - 1
MAX_TRIPS = 1_000_000

_ARITH = {"+": "add", "-": "sub", "*": "mul", "/": "div", "%": "mod"}
_COMPARE = {"<": "lt", "<=": "le", ">": "gt", ">=": "ge", "==": "eq", "!=": "ne"}
_LOGIC = {"&&": "and", "||": "or"}
_CONST_TYPES = {"PI": FLOAT, "E": FLOAT, "INF": FLOAT, "CYCLE": FLOAT, "TEAM_SIZE": INT}


@dataclass(frozen=True)
class Environment:
    """What a processor body can name: states (with class and type), parameters, functions."""

    states: dict[str, tuple[StateClass, Type]]
    parameters: dict[str, Type]
    functions: dict[str, tuple[tuple[Type, ...], Type]]  # platform extensions
    public: frozenset[str]
    team_size: int

    def constant(self, name: str) -> float | int:
        return {"PI": math.pi, "E": math.e, "INF": math.inf, "TEAM_SIZE": self.team_size}[name]


@dataclass
class Elaboration:
    body: tuple[ir.Stmt, ...] = ()
    statics: list[ir.Static] = field(default_factory=list)
    reads: dict[str, tuple[int, int]] = field(default_factory=dict)  # name or "mates.name" -> position
    writes: dict[str, tuple[int, int]] = field(default_factory=dict)
    derivatives: dict[str, tuple[int, int]] = field(default_factory=dict)  # integrated states
    diagnostics: list[Diagnostic] = field(default_factory=list)
    # What the elaboration looked up in its environment, with the answers (lookups.py); None when
    # it depends on the whole environment.
    questions: Questions | None = field(default=None, repr=False)

    def holds_in(self, env: Environment) -> bool:
        """Whether this is also the elaboration of the same code in `env`."""
        return self.questions is not None and answers_alike(env, self.questions)


@dataclass
class _Var:
    kind: RefKind
    type: Type
    loop: bool = False
    integrated: bool = False
    assigned: bool = False


class _Invalid(Exception):
    """Raised inside an expression once its error is recorded, to skip the rest of it."""


class Elaborator:
    def __init__(self, env: Environment, processor: str):
        self.env = Recorder(env)
        self.processor = processor
        self.out = Elaboration()
        self.scopes: list[dict[str, _Var]] = [{}]
        self.visible: dict[str, _Var] = {}  # the innermost binding of each name in self.scopes
        self.loop_depth = 0

    # --- diagnostics -------------------------------------------------------------------------

    def _error(self, code: str, message: str, node: ast.Node | None, state: str | None = None) -> None:
        line = node.line if node is not None and node.line > 0 else None
        column = node.column if node is not None and node.column > 0 else None
        self.out.diagnostics.append(
            error(code, message, processor=self.processor, state=state, line=line, column=column)
        )

    def _fail(self, code: str, message: str, node: ast.Node | None, state: str | None = None) -> NoReturn:
        self._error(code, message, node, state)
        raise _Invalid

    def _unknown(self, name: str, node: ast.Node) -> NoReturn:
        known = [*self.env.states, *self.env.parameters, *CONSTANTS]
        for scope in self.scopes:
            known += scope
        close = difflib.get_close_matches(name, known, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        self._fail("E110", f"unknown name {name!r}{hint}", node)

    # --- names -------------------------------------------------------------------------------

    def _lookup_var(self, name: str) -> _Var | None:
        return self.visible.get(name)

    def _open_scope(self, bindings: dict[str, _Var]) -> None:
        self.scopes.append(bindings)
        self.visible.update(bindings)

    def _bind(self, name: str, var: _Var) -> None:
        self.scopes[-1][name] = var
        self.visible[name] = var

    def _close_scope(self) -> None:
        for name in self.scopes.pop():
            # Only a loop variable can hide an outer local (E132 stops the other declarations).
            outer = next((scope[name] for scope in reversed(self.scopes) if name in scope), None)
            if outer is None:
                del self.visible[name]
            else:
                self.visible[name] = outer

    def _reference(self, node: ast.Name) -> ir.Expr:
        name = node.id
        var = self.visible.get(name)
        if var is not None:
            return ir.Ref(var.type, var.kind, name)
        state = self.env.states.get(name)
        if state is not None:
            self.out.reads.setdefault(name, (node.line, node.column))
            return ir.Ref(state[1], RefKind.STATE, name)
        parameter = self.env.parameters.get(name)
        if parameter is not None:
            return ir.Ref(parameter, RefKind.PARAM, name)
        if name in _CONST_TYPES:
            return ir.Ref(_CONST_TYPES[name], RefKind.CONST, name)
        self._unknown(name, node)
        raise AssertionError  # not reached

    # --- constants ---------------------------------------------------------------------------

    def constant(self, node: ast.Node | None) -> int | float | bool | None:
        """The value of a compile-time constant expression (literals, PI, TEAM_SIZE, arithmetic)."""
        if isinstance(node, ast.Number | ast.Bool):
            return node.value
        if (
            isinstance(node, ast.Name)
            and node.id in _CONST_TYPES
            and node.id != "CYCLE"
            and self._lookup_var(node.id) is None
        ):
            return self.env.constant(node.id)
        if isinstance(node, ast.Unary):
            v = self.constant(node.operand)
            if isinstance(v, bool) or v is None:
                return None
            return -v if node.op == "-" else v if node.op == "+" else None
        if isinstance(node, ast.Binary) and node.op in "+-*":
            a, b = self.constant(node.left), self.constant(node.right)
            if a is None or b is None or isinstance(a, bool) or isinstance(b, bool):
                return None
            return a + b if node.op == "+" else a - b if node.op == "-" else a * b
        return None

    def _int_constant(self, node: ast.Node | None, what: str) -> int:
        v = self.constant(node)
        if not isinstance(v, int) or isinstance(v, bool):
            self._fail(
                "E131", f"{what} must be an integer known at compile time (a literal or TEAM_SIZE)", node
            )
        return v

    # --- expressions -------------------------------------------------------------------------

    def expr(self, node: ast.Node) -> ir.Expr:
        return _EXPRESSIONS[type(node)](self, node)

    def _expr_Number(self, node: ast.Number) -> ir.Expr:
        if isinstance(node.value, int):
            if node.value > INT_MAX:
                self._fail(
                    "E121", f"integer literal {node.text} does not fit in 32 bits; write {node.text}.0", node
                )
            return ir.Const(INT, node.value)
        return ir.Const(FLOAT, node.value)

    def _expr_Bool(self, node: ast.Bool) -> ir.Expr:
        return ir.Const(BOOL, node.value)

    def _expr_Name(self, node: ast.Name) -> ir.Expr:
        return self._reference(node)

    def _expr_Mates(self, node: ast.Mates) -> ir.Expr:
        self._fail(
            "E141",
            f"mates.{node.id} is a vector of the team mates' values: use count(), min(), max(), sum(), "
            f"any(), all() or an index mates.{node.id}[i]",
            node,
        )

    def _mates_state(self, node: ast.Mates) -> Type:
        name = node.id
        if name not in self.env.states:
            self._unknown(name, node)
        if name not in self.env.public:
            self._fail(
                "E140", f"mates.{name}: state {name!r} is not public; mark it `public: true`", node, name
            )
        self.out.reads.setdefault(f"mates.{name}", (node.line, node.column))
        return self.env.states[name][1]

    def _expr_Index(self, node: ast.Index) -> ir.Expr:
        index = self._as_int(self.expr(node.index), node.index, "an index")
        if isinstance(node.base, ast.Mates):
            element = self._mates_state(node.base)
            return ir.MatesIndex(element, node.base.id, index)
        base = self.expr(node.base)
        if not base.type.is_array:
            self._fail("E122", f"cannot index a value of type {base.type}", node)
        self._check_constant_index(node.index, base.type.dims[0])
        return ir.Index(base.type.element, base, index)

    def _check_constant_index(self, node: ast.Node, size: int) -> None:
        v = self.constant(node)
        if isinstance(v, int) and not isinstance(v, bool) and not 0 <= v < size:
            self._fail("E123", f"index {v} is outside 0 .. {size - 1}", node)

    def _as_int(self, e: ir.Expr, node: ast.Node, what: str) -> ir.Expr:
        if e.type != INT:
            self._fail("E124", f"{what} must be an int, got {e.type}", node)
        return e

    def _as_bool(self, e: ir.Expr, node: ast.Node, what: str) -> ir.Expr:
        if e.type != BOOL:
            hint = " (compare it, e.g. x != 0)" if e.type.is_numeric else ""
            self._fail("E125", f"{what} must be a bool, got {e.type}{hint}", node)
        return e

    def _as_float(self, e: ir.Expr) -> ir.Expr:
        return ir.Convert(FLOAT, e) if e.type == INT else e

    def _numeric(self, e: ir.Expr, node: ast.Node, op: str) -> ir.Expr:
        if not e.type.is_numeric:
            self._fail("E126", f"operator {op!r} needs numbers, got {e.type}", node)
        return e

    def _expr_Unary(self, node: ast.Unary) -> ir.Expr:
        operand = self.expr(node.operand)
        if node.op == "!":
            return ir.Unary(BOOL, "not", self._as_bool(operand, node.operand, "the operand of '!'"))
        operand = self._numeric(operand, node.operand, node.op)
        return operand if node.op == "+" else ir.Unary(operand.type, "neg", operand)

    def _expr_Binary(self, node: ast.Binary) -> ir.Expr:
        op = node.op
        left, right = self.expr(node.left), self.expr(node.right)
        if op in _LOGIC:
            what = f"an operand of {op!r}"
            left = self._as_bool(left, node.left, what)
            right = self._as_bool(right, node.right, what)
            return ir.Binary(BOOL, _LOGIC[op], left, right)
        if (op == "==" or op == "!=") and left.type == BOOL and right.type == BOOL:
            return ir.Binary(BOOL, _COMPARE[op], left, right)
        if not (left.type.is_numeric and right.type.is_numeric):
            self._numeric(left, node.left, op)
            self._numeric(right, node.right, op)
        if left.type != right.type:
            left, right = self._as_float(left), self._as_float(right)
        if op in _COMPARE:
            return ir.Binary(BOOL, _COMPARE[op], left, right)
        return ir.Binary(left.type, _ARITH[op], left, right)

    def _expr_Conditional(self, node: ast.Conditional) -> ir.Expr:
        cond = self._as_bool(self.expr(node.cond), node.cond, "the condition of '?:'")
        a, b = self.expr(node.then), self.expr(node.otherwise)
        if a.type != b.type and a.type.is_numeric and b.type.is_numeric:
            a, b = self._as_float(a), self._as_float(b)
        if a.type != b.type or a.type.is_array:
            self._fail("E127", f"the branches of '?:' have types {a.type} and {b.type}", node)
        return ir.Select(a.type, cond, a, b)

    def _expr_Call(self, node: ast.Call) -> ir.Expr:
        name, args = node.func, node.args
        if len(args) == 1 and isinstance(args[0], ast.Mates) and name in builtins.MATES_REDUCTIONS:
            element = self._mates_state(args[0])
            result = builtins.mates_result(name, element)
            if isinstance(result, str):
                self._fail("E142", result, node)
            if name == "count":
                return ir.MatesCount(INT, args[0].id)
            return ir.MatesReduce(result, name, args[0].id)
        if name in self.env.functions:
            params, returns = self.env.functions[name]
            return ir.Call(returns, name, self._arguments(node, params), extension=True)
        if name not in builtins.ARITY:
            if name in builtins.MATES_REDUCTIONS:
                self._fail("E142", f"{name}() takes one mates vector, e.g. {name}(mates.x)", node)
            close = difflib.get_close_matches(name, [*builtins.ALL, *self.env.functions], n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            self._fail("E111", f"unknown function {name!r}{hint}", node)
        arity = builtins.ARITY[name]
        if len(args) != arity:
            self._fail(
                "E128", f"{name}() takes {arity} argument{'s' if arity > 1 else ''}, got {len(args)}", node
            )
        values = [self.expr(a) for a in args]
        if name in builtins.CONVERSIONS:
            if values[0].type.is_array:
                self._fail("E129", f"{name}() needs a scalar, got {values[0].type}", node)
            target = builtins.CONVERSIONS[name]
            return values[0] if values[0].type == target else ir.Convert(target, values[0])
        for v, a in zip(values, args, strict=True):
            self._numeric(v, a, name + "()")
        if name in builtins.NUMERIC:
            result = builtins.numeric_result([v.type for v in values])
            if result == FLOAT:
                values = [self._as_float(v) for v in values]
            return ir.Call(result, name, tuple(values))
        return ir.Call(FLOAT, name, tuple(self._as_float(v) for v in values))

    def _arguments(self, node: ast.Call, params: tuple[Type, ...]) -> tuple[ir.Expr, ...]:
        if len(node.args) != len(params):
            self._fail("E128", f"{node.func}() takes {len(params)} arguments, got {len(node.args)}", node)
        return tuple(
            self._coerce(self.expr(a), t, a, f"argument {i + 1} of {node.func}()")
            for i, (a, t) in enumerate(zip(node.args, params, strict=True))
        )

    def _coerce(self, value: ir.Expr, to: Type, node: ast.Node, what: str) -> ir.Expr:
        """Assignment conversion: only int -> float is implicit."""
        if value.type == to:
            return value
        if to == FLOAT and value.type == INT:
            return ir.Convert(FLOAT, value)
        hint = "; convert with int(...)" if to == INT and value.type == FLOAT else ""
        self._fail("E120", f"{what} needs {to}, got {value.type}{hint}", node)
        raise AssertionError

    # --- statements --------------------------------------------------------------------------

    def program(self, program: ast.Program) -> Elaboration:
        stmts = []
        for s in program.body:
            if isinstance(s, ast.Decl) and s.static:
                self._static(s)
            else:
                stmts += self.stmt(s)
        self.out.body = tuple(stmts)
        top = self.scopes[0]
        self.out.statics = [replace(s, integrated=top[s.name].integrated) for s in self.out.statics]
        return self.out

    def block(self, node: ast.Node) -> tuple[ir.Stmt, ...]:
        self._open_scope({})
        try:
            if isinstance(node, ast.Block):
                return tuple(s for child in node.body for s in self.stmt(child))
            return tuple(self.stmt(node))
        finally:
            self._close_scope()

    def stmt(self, node: ast.Node) -> list[ir.Stmt]:
        try:
            return _STATEMENTS[type(node)](self, node)
        except _Invalid:
            return []

    def _stmt_Block(self, node: ast.Block) -> list[ir.Stmt]:
        return list(self.block(node))

    def _declare(self, node: ast.Node, name: str, var: _Var) -> None:
        if self._lookup_var(name) is not None:
            self._fail("E132", f"{name!r} is already declared", node)
        if name in self.env.states or name in self.env.parameters or name in CONSTANTS:
            self._fail(
                "E132", f"local {name!r} would hide the state, parameter or constant of that name", node
            )
        self._bind(name, var)

    def _static(self, node: ast.Decl) -> None:
        try:
            t = canonical(node.base, node.dims)
            init = None
            if node.init is not None:
                if t.is_array:
                    self._fail("E133", "a static array starts at zero; it takes no initial value", node)
                value = self.constant(node.init)
                if value is None:
                    self._fail(
                        "E133", f"the initial value of static {node.name!r} must be a constant", node.init
                    )
                self._coerce(ir.Const(_literal_type(value), value), t, node.init, f"static {node.name!r}")
                init = ir.Const(t, float(value) if t == FLOAT else value)
            self._declare(node, node.name, _Var(RefKind.STATIC, t))
            self.out.statics.append(ir.Static(self.processor, node.name, t, init))
        except _Invalid:
            pass

    def _stmt_Decl(self, node: ast.Decl) -> list[ir.Stmt]:
        if node.static:
            self._fail(
                "E134", "static variables are declared at the top of the code, outside any block", node
            )
        t = canonical(node.base, node.dims)
        init = None
        if node.init is not None:
            init = self._coerce(self.expr(node.init), t, node.init, f"local {node.name!r}")
        self._declare(node, node.name, _Var(RefKind.LOCAL, t))
        return [ir.Local(node.line, node.name, t, init)]

    def _lvalue(self, lv: ast.LValue, derivative: bool) -> tuple[ir.Target, Type, RefKind]:
        """The store target of an assignment, its element type, and the kind of variable it is."""
        var = self._lookup_var(lv.name)
        if var is not None:
            if var.loop:
                self._fail("E135", f"the loop variable {lv.name!r} cannot be assigned in the loop", lv)
            kind, t = var.kind, var.type
        elif lv.name in self.env.states:
            cls, t = self.env.states[lv.name]
            if cls is StateClass.SENSOR:
                self._fail("E150", f"{lv.name!r} is a sensor; nobody writes a sensor", lv, lv.name)
            if cls is StateClass.ACTUATOR:
                self._fail(
                    "E151",
                    f"{lv.name!r} is an actuator; actuators are the generated superposition of targets",
                    lv,
                    lv.name,
                )
            kind = RefKind.STATE
        elif lv.name in self.env.parameters:
            self._fail("E152", f"{lv.name!r} is a parameter; parameters are read-only in code", lv)
        elif lv.name in CONSTANTS:
            self._fail("E152", f"{lv.name!r} is a constant", lv)
        else:
            self._unknown(lv.name, lv)
        indices = []
        for index in lv.indices:
            if not t.is_array:
                self._fail("E122", f"cannot index a value of type {t}", index)
            self._check_constant_index(index, t.dims[0])
            indices.append(self._as_int(self.expr(index), index, "an index"))
            t = t.element
        self._record_write(lv, kind, derivative)
        target = ir.Target(kind, lv.name, tuple(indices), t, derivative=derivative)
        return target, t, kind

    def _record_write(self, lv: ast.LValue, kind: RefKind, derivative: bool) -> None:
        name = lv.name
        if kind is RefKind.LOCAL and derivative:
            self._fail(
                "E153", f"{name!r} is a local; only states and static variables can have derivatives", lv
            )
        if kind is RefKind.STATIC:
            var = cast(_Var, self._lookup_var(name))  # a static's binding is in the top scope
            if (derivative and var.assigned) or (not derivative and var.integrated):
                self._mixed(lv)
            var.integrated |= derivative
            var.assigned |= not derivative
        if kind is RefKind.STATE:
            if (derivative and name in self.out.writes and name not in self.out.derivatives) or (
                not derivative and name in self.out.derivatives
            ):
                self._mixed(lv)
            self.out.writes.setdefault(name, (lv.line, lv.column))
            if derivative:
                self.out.derivatives.setdefault(name, (lv.line, lv.column))

    def _mixed(self, lv: ast.LValue) -> None:
        self._fail(
            "E154",
            f"{lv.name!r} is written both by a derivative and by an assignment; an integrated variable "
            "is written only through its derivative",
            lv,
            lv.name if lv.name in self.env.states else None,
        )

    def _stmt_Assign(self, node: ast.Assign) -> list[ir.Stmt]:
        target, t, kind = self._lvalue(node.target, derivative=False)
        value = self.expr(node.value)
        if node.op != "=":
            op = node.op[0]
            if not t.is_numeric:
                self._fail("E126", f"operator {node.op!r} needs a number, {node.target.name!r} is {t}", node)
            current: ir.Expr = ir.Ref(
                t if not target.indices else self._root_type(node.target), kind, target.name
            )
            for index in target.indices:
                current = ir.Index(current.type.element, current, index)
            value = self._numeric(value, node.value, node.op)
            if current.type != value.type:
                current, value = self._as_float(current), self._as_float(value)
            value = ir.Binary(current.type, _ARITH[op], current, value)
        value = self._coerce(value, t, node.value, f"assignment to {node.target.name!r}")
        return [ir.Assign(node.line, target, value)]

    def _root_type(self, lv: ast.LValue) -> Type:
        var = self._lookup_var(lv.name)
        return var.type if var is not None else self.env.states[lv.name][1]

    def _stmt_Derivative(self, node: ast.Derivative) -> list[ir.Stmt]:
        target, t, _ = self._lvalue(node.target, derivative=True)
        if t != FLOAT:
            self._fail(
                "E155", f"a derivative needs a float variable, {node.target.name!r} is {t}", node.target
            )
        value = self._coerce(
            self.expr(node.value), FLOAT, node.value, f"the derivative of {node.target.name!r}"
        )
        return [ir.Assign(node.line, target, value)]

    def _stmt_If(self, node: ast.If) -> list[ir.Stmt]:
        cond = self._as_bool(self.expr(node.cond), node.cond, "the condition of 'if'")
        then = self.block(node.then)
        otherwise = self.block(node.otherwise) if node.otherwise is not None else ()
        return [ir.If(node.line, cond, then, otherwise)]

    def _stmt_For(self, node: ast.For) -> list[ir.Stmt]:
        if not node.declares:
            self._fail("E136", f"declare the loop variable in the loop: for (int {node.var} = ...)", node)
        start = self._int_constant(node.start, "the start of a for loop")
        cond = node.cond
        if not (
            isinstance(cond, ast.Binary)
            and cond.op in ("<", "<=", ">", ">=")
            and isinstance(cond.left, ast.Name)
            and cond.left.id == node.var
        ):
            self._fail("E137", f"a for loop's condition compares the loop variable: {node.var} < N", cond)
        stop = self._int_constant(cond.right, "the bound of a for loop")
        if node.step_var != node.var:
            self._fail("E137", f"a for loop steps its own variable {node.var!r}", node)
        step = {"++": 1, "--": -1}.get(node.step_op)
        if step is None:
            step = self._int_constant(node.step, "the step of a for loop")
            step = step if node.step_op == "+=" else -step
        inclusive = cond.op in ("<=", ">=")
        upward = cond.op in ("<", "<=")
        if step == 0 or (step > 0) != upward:
            self._fail("E138", "this for loop never ends: its step goes away from its bound", node)
        span = (
            (stop - start + (1 if inclusive else 0)) if upward else (start - stop + (1 if inclusive else 0))
        )
        trips = max(0, -(-span // abs(step)))
        if trips > MAX_TRIPS:
            self._fail("E139", f"this for loop runs {trips:,} times; the limit is {MAX_TRIPS:,}", node)
        self._open_scope({node.var: _Var(RefKind.LOCAL, INT, loop=True)})
        self.loop_depth += 1
        try:
            body = self.block(node.body)
        finally:
            self.loop_depth -= 1
            self._close_scope()
        return [ir.For(node.line, node.var, start, stop, step, inclusive, trips, body)]

    def _stmt_While(self, node: ast.While) -> list[ir.Stmt]:
        if node.bound is None:
            self._fail(
                "E130",
                "a while loop needs a compile-time iteration bound: write while (cond) bound(N) { ... }",
                node,
            )
        bound = self._int_constant(node.bound, "the bound of a while loop")
        if not 1 <= bound <= MAX_TRIPS:
            self._fail("E139", f"a while bound must be between 1 and {MAX_TRIPS:,}", node.bound)
        cond = self._as_bool(self.expr(node.cond), node.cond, "the condition of 'while'")
        self.loop_depth += 1
        try:
            body = self.block(node.body)
        finally:
            self.loop_depth -= 1
        return [ir.While(node.line, cond, bound, body)]

    def _stmt_Break(self, node: ast.Break) -> list[ir.Stmt]:
        if not self.loop_depth:
            self._fail("E160", "break outside a loop", node)
        return [ir.Break(node.line)]

    def _stmt_Continue(self, node: ast.Continue) -> list[ir.Stmt]:
        if not self.loop_depth:
            self._fail("E160", "continue outside a loop", node)
        return [ir.Continue(node.line)]


# The method for each kind of node, looked up by the node's class (`_expr_Binary` for ast.Binary).
_EXPRESSIONS: dict[type, Callable[[Elaborator, Any], ir.Expr]] = {
    getattr(ast, n[6:]): f for n, f in vars(Elaborator).items() if n.startswith("_expr_")
}
_STATEMENTS: dict[type, Callable[[Elaborator, Any], list[ir.Stmt]]] = {
    getattr(ast, n[6:]): f for n, f in vars(Elaborator).items() if n.startswith("_stmt_")
}


def _literal_type(value: int | float | bool) -> Type:
    if isinstance(value, bool):
        return BOOL
    return INT if isinstance(value, int) else FLOAT


def elaborate(program: ast.Program, env: Environment, processor: str) -> Elaboration:
    """Type checks and lowers one parsed processor body."""
    elaborator = Elaborator(env, processor)
    try:
        out = elaborator.program(program)
    except RecursionError:
        elaborator.out.diagnostics.append(
            error(
                "E101",
                "the code is nested too deeply to check; split it into local variables",
                processor=processor,
            )
        )
        return elaborator.out
    out.questions = elaborator.env.result()
    return out

"""Emitter stage, OWL target: literals, comparisons, numeric effects and expressions as SOAP individuals.

Shared by actions (arguments are the action's parameters) and scenarios (arguments are
objects). A literal ``p(a, b)`` is an individual of p's class with ``hasPredicate_Name`` and
the reference and target argument; a positive one is linked to its owner (a precondition, an
effect, an initial state, a goal) by ``has<Owner>_Predicate``, a negative one by an
``owl:NegativePropertyAssertion`` of that property (paper §4.2.1). A comparison is a
``PDDL_FunctionBool`` (``IntLesserThanInt`` ...), a numeric effect a ``PDDL_FunctionOperation``
(``Increase`` ...); every expression node is a named individual, so nothing is a blank node.
Each condition carries its position in the model as ``kdsl:order``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from kdsl import ir
from kdsl.emit.owl_soap_vocab import ARITHMETIC, COMPARISONS, OPERATIONS
from kdsl.emit.rdf_xml import El, Vocabulary
from kdsl.lower.owl_names import KDSL, XSD, predicate_class

STRING = XSD + "string"
ROLES = ("Reference", "Target")
FUNCTION_ROLES = ("Ref", "Target")


@dataclass(frozen=True)
class Context:
    """How to write the arguments of literals and terms in one place of the output."""

    v: Vocabulary
    soap: str  # the SOAP namespace
    arg: Callable[[str], str]  # a model argument name → the IRI of its parameter or object
    scenario: bool  # arguments are objects (…Object properties) or parameters (…Parameter)

    def predicate_role(self, i: int) -> str:
        return f"{self.soap}hasPredicate_{ROLES[i]}{'Object' if self.scenario else 'Parameter'}"

    def function_role(self, i: int) -> str:
        return f"{self.soap}hasFunction_{FUNCTION_ROLES[i]}{'Object' if self.scenario else 'Param'}"


def individual(ctx: Context, iri: str, *children: El) -> El:
    return ctx.v.node("owl:NamedIndividual", iri, *children)


def order(ctx: Context, n: int) -> El:
    return ctx.v.lit(KDSL + "order", n, XSD + "integer")


def literal_node(ctx: Context, iri: str, predicate: str, args: tuple[str, ...], position: int | None) -> El:
    v, s = ctx.v, ctx.soap
    children = [v.res("rdf:type", s + predicate_class(predicate)), v.lit(s + "hasPredicate_Name", predicate, STRING)]
    children += [v.res(ctx.predicate_role(i), ctx.arg(a)) for i, a in enumerate(args[: len(ROLES)])]
    if position is not None:
        children.append(order(ctx, position))
    return individual(ctx, iri, *children)


def negative(ctx: Context, source: str, prop: str, target: str) -> El:
    v = ctx.v
    return El(
        "owl:NegativePropertyAssertion",
        (),
        (v.res("owl:sourceIndividual", source), v.res("owl:assertionProperty", prop), v.res("owl:targetIndividual", target)),
    )


def expression(ctx: Context, iri: str, e: ir.Expr) -> list[El]:
    """The individuals of expression ``e``, its root (IRI ``iri``) first."""
    v, s = ctx.v, ctx.soap
    if isinstance(e, ir.Number):
        return [individual(ctx, iri, v.res("rdf:type", s + "PDDL_Number"), v.lit(s + "hasNumber_Value", e.value, XSD + "decimal"))]
    if isinstance(e, ir.FTerm):
        return [function_term(ctx, iri, e)]
    if isinstance(e, ir.BinOp):
        left, right = f"{iri}.left", f"{iri}.right"
        root = individual(
            ctx,
            iri,
            v.res("rdf:type", s + ARITHMETIC[e.op]),
            v.res(s + "hasExpression_Left", left),
            v.res(s + "hasExpression_Right", right),
        )
        return [root, *expression(ctx, left, e.left), *expression(ctx, right, e.right)]
    operand = f"{iri}.operand"
    root = individual(ctx, iri, v.res("rdf:type", s + "PDDL_Negation"), v.res(s + "hasExpression_Operand", operand))
    return [root, *expression(ctx, operand, e.arg)]


def function_term(ctx: Context, iri: str, t: ir.FTerm) -> El:
    v, s = ctx.v, ctx.soap
    children = [v.res("rdf:type", s + "PDDL_Function"), v.lit(s + "hasFunction_Name", t.function, STRING)]
    children += [v.res(ctx.function_role(i), ctx.arg(a)) for i, a in enumerate(t.args[: len(FUNCTION_ROLES)])]
    return individual(ctx, iri, *children)


def comparison(ctx: Context, iri: str, c: ir.Comparison, position: int) -> list[El]:
    v, s = ctx.v, ctx.soap
    first, second = f"{iri}.first", f"{iri}.second"
    root = individual(
        ctx,
        iri,
        v.res("rdf:type", s + COMPARISONS[c.op]),
        v.res(s + "hasFunctionBool_FirstFunction", first),
        v.res(s + "hasFunctionBool_SecondFunction", second),
        order(ctx, position),
    )
    return [root, *expression(ctx, first, c.left), *expression(ctx, second, c.right)]


def operation(ctx: Context, iri: str, e: ir.NumericEffect, position: int) -> list[El]:
    v, s = ctx.v, ctx.soap
    function, value = f"{iri}.function", f"{iri}.value"
    root = individual(
        ctx,
        iri,
        v.res("rdf:type", s + OPERATIONS[e.op]),
        v.res(s + "hasFunctionOperation_Function", function),
        v.res(s + "hasFunctionOperation_Value", value),
        order(ctx, position),
    )
    return [root, function_term(ctx, function, e.target), *expression(ctx, value, e.value)]


def condition_set(
    ctx: Context,
    owner: str,
    owner_class: str,
    kind: str,  # "Precondition", "Effect", "Init", "Goal": the has<kind>_... properties
    items: tuple[ir.Condition | ir.Effect, ...],
) -> list[El]:
    """The owner individual with its links, then one block per item, then the negative assertions."""
    v, s = ctx.v, ctx.soap
    links: list[El] = [v.res("rdf:type", s + owner_class)]
    blocks: list[El] = []
    negatives: list[El] = []
    predicate_prop = f"{s}has{kind}_Predicate"
    for position, item in enumerate(items, start=1):
        iri = f"{owner}.{position}"
        if isinstance(item, ir.Literal):
            blocks.append(literal_node(ctx, iri, item.predicate, item.args, position))
            if item.negated:
                negatives.append(negative(ctx, owner, predicate_prop, iri))
            else:
                links.append(v.res(predicate_prop, iri))
        elif isinstance(item, ir.Comparison):
            blocks.extend(comparison(ctx, iri, item, position))
            links.append(v.res(f"{s}has{kind}_Function", iri))
        else:
            blocks.extend(operation(ctx, iri, item, position))
            links.append(v.res(f"{s}has{kind}_FunctionOperation", iri))
    return [individual(ctx, owner, *links), *blocks, *negatives]

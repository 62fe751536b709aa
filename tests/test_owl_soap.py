"""The SOAP ontology read with owlready2 (not with kdsl's IR or reader) against the model.

For every action: its parameters in hasParameter_Next order, its preconditions and effects
with their polarity (negative ones are owl:NegativePropertyAssertions); the put-part failure
modes of the paper's Table 2; predicates, functions, the domain, RCC8 and state relations.
"""

from __future__ import annotations

from decimal import Decimal

import owlready2
import pytest

from kdsl import ir
from kdsl.emit.base import format_number
from kdsl.lower.owl_names import iris
from tests.conftest import KITTING
from tests.owl_support import CELL, model, negatives, order, owl_files, values

RCC8_NAMES = [f"{a}-{r}" for a in "XYZ" for r in ("DC", "EC", "PO", "EQ", "TPP", "NTPP", "TPPi", "NTPPi")]
CARDINAL = [f"{w}-{a}" for w in ("Greater", "Smaller") for a in "XYZ"]
COMPARISON = {"IntLesserThanInt": "<", "IntLesserOrEqualInt": "<=", "IntEqualInt": "=", "IntNotEqualInt": "!=",
              "IntGreaterOrEqualInt": ">=", "IntGreaterThanInt": ">"}  # fmt: skip
ARITHMETIC = {"PDDL_Sum": "+", "PDDL_Difference": "-", "PDDL_Product": "*", "PDDL_Quotient": "/"}


def nist_class(predicate: str) -> str:
    """NIST's class name of a predicate: part-location-robot → Part-Location-Robot."""
    return "-".join(w[:1].upper() + w[1:] for w in predicate.split("-"))


class Soap:
    """Raw owlready2 access to one model's soap.owl (and its imports)."""

    def __init__(self, model_dir) -> None:
        from kdsl.lower.owl_read import load_texts  # loads the texts in import order, nothing more

        files = owl_files(model_dir)
        self.model = model(model_dir)
        self.names = iris(self.model)
        self.s = self.names.soap_ns
        self.w = load_texts({p: t for p, t in files.items() if p in ("owl/soap.owl", f"owl/{self.names.stem}.owl")}).world
        self.neg = negatives(self.w)

    def v(self, ind, prop: str) -> list:
        return values(self.w, ind, self.s + prop)

    def one(self, ind, prop: str):
        vs = self.v(ind, prop)
        assert len(vs) == 1, f"{ind} {prop}: {vs}"
        return vs[0]

    def negative_targets(self, ind, prop: str) -> list:
        return [self.w[t] for (src, p, t) in sorted(self.neg) if src == ind.iri and p == self.s + prop]

    def soap_types(self, ind) -> set[str]:
        return {c.name for c in ind.is_a if getattr(c, "iri", "").startswith(self.s)}

    def kitting_type(self, ind) -> str:
        (t,) = [c.name for c in ind.is_a if getattr(c, "iri", "").startswith(self.names.model_ns)]
        return t

    def action(self, name: str):
        (a,) = [a for a in self.w[self.s + "PDDL_Action"].instances() if self.v(a, "hasAction_Name") == [name]]
        return a

    def parameters(self, action) -> list[tuple[str, str]]:
        plist = self.one(action, "hasAction_ParameterList")
        members = self.v(plist, "hasParameterList_Parameter")
        pointed = {n for m in members for n in self.v(m, "hasParameter_Next")}
        (current,) = [m for m in members if m not in pointed]
        chain = []
        while current is not None:
            chain.append((self.one(current, "hasParameter_Name"), self.kitting_type(current)))
            nxt = self.v(current, "hasParameter_Next")
            current = nxt[0] if nxt else None
        assert len(chain) == len(members)
        return chain

    def arg(self, ind) -> str:
        return self.one(ind, "hasParameter_Name")

    def literal(self, ind, negated: bool) -> tuple:
        args = [self.arg(a) for r in ("Reference", "Target") for a in self.v(ind, f"hasPredicate_{r}Parameter")]
        name = self.one(ind, "hasPredicate_Name")
        assert self.soap_types(ind) == {nist_class(name)}  # NIST: each use is an individual of the predicate's class
        return ("not " if negated else "") + name, tuple(args)

    def expr(self, ind) -> str:
        kinds = self.soap_types(ind)
        if "PDDL_Number" in kinds:
            return format_number(Decimal(repr(self.one(ind, "hasNumber_Value"))))
        if "PDDL_Function" in kinds:
            args = [self.arg(a) for r in ("Ref", "Target") for a in self.v(ind, f"hasFunction_{r}Param")]
            return f"{self.one(ind, 'hasFunction_Name')}({', '.join(args)})"
        if "PDDL_Negation" in kinds:
            return f"-({self.expr(self.one(ind, 'hasExpression_Operand'))})"
        (op,) = [ARITHMETIC[k] for k in kinds if k in ARITHMETIC]
        return f"({self.expr(self.one(ind, 'hasExpression_Left'))} {op} {self.expr(self.one(ind, 'hasExpression_Right'))})"

    def items(self, owner, kind: str) -> list[tuple[int, tuple]]:
        """(kdsl:order, item) of a precondition or effect, read from the ontology."""
        out = [(order(self.w, i), self.literal(i, False)) for i in self.v(owner, f"has{kind}_Predicate")]
        out += [(order(self.w, i), self.literal(i, True)) for i in self.negative_targets(owner, f"has{kind}_Predicate")]
        if kind == "Precondition":
            for i in self.v(owner, "hasPrecondition_Function"):
                (op,) = [COMPARISON[k] for k in self.soap_types(i) if k in COMPARISON]
                first = self.expr(self.one(i, "hasFunctionBool_FirstFunction"))
                second = self.expr(self.one(i, "hasFunctionBool_SecondFunction"))
                out.append((order(self.w, i), (op, first, second)))
        else:
            for i in self.v(owner, "hasEffect_FunctionOperation"):
                (op,) = [k.lower() for k in self.soap_types(i) if k in ("Increase", "Decrease", "Assign")]
                target = self.expr(self.one(i, "hasFunctionOperation_Function"))
                out.append((order(self.w, i), (op, target, self.expr(self.one(i, "hasFunctionOperation_Value")))))
        return sorted(out)


def expected_expr(e: ir.Expr) -> str:
    if isinstance(e, ir.Number):
        return format_number(e.value)
    if isinstance(e, ir.FTerm):
        return f"{e.function}({', '.join(e.args)})"
    if isinstance(e, ir.Neg):
        return f"-({expected_expr(e.arg)})"
    return f"({expected_expr(e.left)} {e.op} {expected_expr(e.right)})"


def expected_item(c) -> tuple:
    if isinstance(c, ir.Literal):
        return ("not " if c.negated else "") + c.predicate, c.args
    if isinstance(c, ir.Comparison):
        return c.op, expected_expr(c.left), expected_expr(c.right)
    return c.op, expected_expr(c.target), expected_expr(c.value)


@pytest.fixture(scope="module", params=[KITTING, CELL], ids=["kitting", "cell"])
def soap(request) -> Soap:
    return Soap(request.param)


def test_every_action_has_its_parameters_in_order_and_its_conditions_with_polarity(soap):
    assert len(soap.model.actions) == (10 if soap.model.ontology.name == "Kitting" else 2)
    for a in soap.model.actions:
        ind = soap.action(a.name)
        assert soap.parameters(ind) == [(p.name, p.type) for p in a.params], a.name
        pre = soap.items(soap.one(ind, "hasAction_Precondition"), "Precondition")
        assert pre == [(i, expected_item(c)) for i, c in enumerate(a.preconditions, start=1)], a.name
        eff = soap.items(soap.one(ind, "hasAction_Effect"), "Effect")
        assert eff == [(i, expected_item(e)) for i, e in enumerate(a.effects, start=1)], a.name
        assert owlready2.comment[ind] == ([a.doc] if a.doc else [])


def test_negative_effects_are_negative_property_assertions():
    soap = Soap(KITTING)
    put_part = soap.action("put-part")
    effect = soap.one(put_part, "hasAction_Effect")
    negative = sorted(soap.one(t, "hasPredicate_Name") for t in soap.negative_targets(effect, "hasEffect_Predicate"))
    assert negative == ["found-part", "part-location-robot", "robot-holds-part"]
    positive = sorted(soap.one(t, "hasPredicate_Name") for t in soap.v(effect, "hasEffect_Predicate"))
    assert positive == ["part-location-kit", "part-not-searched", "robot-empty"]


def test_put_part_failure_modes_of_table_2():
    soap = Soap(KITTING)
    modes = sorted(soap.v(soap.action("put-part"), "hasAction_FailureMode"), key=lambda m: order(soap.w, m))

    def read(m) -> dict:
        causes = sorted(soap.v(m, "hasFailureMode_Cause"), key=lambda c: order(soap.w, c))
        effects = sorted(soap.v(m, "hasFailureMode_Effect"), key=lambda e: order(soap.w, e))
        for c in causes:  # NIST links causes to effects (hasFailureCause_FailureEffect)
            assert set(soap.v(c, "hasFailureCause_FailureEffect")) == set(effects)
        detectors = {(soap.one(p, "hasPredicate_Name"), True) for p in soap.v(m, "hasFailureMode_Predicate")}
        detectors |= {(soap.one(p, "hasPredicate_Name"), False) for p in soap.negative_targets(m, "hasFailureMode_Predicate")}
        return {
            "description": soap.one(m, "hasFailureMode_Description"),
            "occurrence": soap.one(m, "hasFailureMode_Occurrence"),
            "causes": [soap.one(c, "hasFailureCause_Description") for c in causes],
            "effects": [(soap.one(e, "hasFailureEffect_Description"), soap.one(e, "hasFailureEffect_FailureSeverity")) for e in effects],
            "detected by": detectors,
            "contingency": soap.one(m, "hasFailureMode_Contingency"),
        }

    assert [read(m) for m in modes] == [
        {
            "description": "The part falls off of the end effector when the robot puts the part in the kit",
            "occurrence": 60,
            "causes": ["Due to end effector hardware issues"],
            "effects": [("Downtime in the workstation", 9), ("Part that fell off the end effector is damaged", 6)],
            "detected by": {("part-location-robot", False), ("robot-holds-part", False)},
            "contingency": "replan",
        },
        {
            "description": "The part stays in the end effector when the robot opens the end effector",
            "occurrence": 10,
            "causes": ["Due to end effector hardware issues", "Wrong or non inexistant canonical command passed to the robot"],
            "effects": [("Downtime in the workstation", 9)],
            "detected by": {("robot-empty", False), ("part-location-robot", True), ("robot-holds-part", True)},
            "contingency": "replan",
        },
    ]
    # the failure modes point at the predicates' declaration individuals
    (target,) = {p for m in modes for p in soap.v(m, "hasFailureMode_Predicate") if soap.one(p, "hasPredicate_Name") == "robot-holds-part"}
    assert target.iri == soap.s + "robot-holds-part"


def test_predicates_and_functions_are_declared_with_typed_parameters(soap):
    domain = soap.w[f"{soap.s}{soap.names.stem}.domain"]
    assert soap.one(domain, "hasDomain_Name") == soap.model.ontology.name
    declared = {soap.one(p, "hasPredicate_Name"): p for p in soap.v(domain, "hasDomain_Predicate")}
    assert list(declared) and set(declared) == {p.name for p in soap.model.predicates}
    for p in soap.model.predicates:
        ind = declared[p.name]
        roles = [soap.one(ind, f"hasPredicate_{r}Parameter") for r in ("Reference", "Target")[: len(p.params)]]
        assert [(soap.arg(r), soap.kitting_type(r)) for r in roles] == [(q.name, q.type) for q in p.params]
        assert not soap.v(ind, "hasPredicate_TargetParameter") or len(p.params) == 2
        cls = soap.w[soap.s + nist_class(p.name)]
        assert ind in cls.instances() and soap.w[soap.s + "Predicate"] in cls.is_a
        assert owlready2.comment[cls] == ([p.doc] if p.doc else [])
    functions = {soap.one(f, "hasFunction_Name"): f for f in soap.v(domain, "hasDomain_Function")}
    assert set(functions) == {f.name for f in soap.model.functions}
    for f in soap.model.functions:
        roles = [soap.one(functions[f.name], f"hasFunction_{r}Param") for r in ("Ref", "Target")[: len(f.params)]]
        assert [(soap.arg(r), soap.kitting_type(r)) for r in roles] == [(q.name, q.type) for q in f.params]
    assert {soap.one(a, "hasAction_Name") for a in soap.v(domain, "hasDomain_Action")} == {a.name for a in soap.model.actions}


def test_kitting_domain_sizes():
    soap = Soap(KITTING)
    domain = soap.w[soap.s + "kitting.domain"]
    counts = [len(soap.v(domain, p)) for p in ("hasDomain_Predicate", "hasDomain_Function", "hasDomain_Action")]
    assert counts == [33, 3, 10]


def test_rcc8_relations_and_intermediate_state_relations():
    soap = Soap(KITTING)
    w, s = soap.w, soap.s
    rcc8, cardinal = w[s + "RCC8Relation"], w[s + "CardinalDirection"]
    assert sorted(c.name for c in rcc8.subclasses()) == sorted(RCC8_NAMES)
    assert sorted(c.name for c in cardinal.subclasses()) == sorted(CARDINAL)
    x = {c.name for d in w[s + "X-DC"].disjoints() for c in d.entities}
    assert x == {n for n in RCC8_NAMES if n.startswith("X-")}  # pairwise disjoint along one axis
    intermediate = w[s + "IntermediateStateRelation"]
    assert {c.name for c in intermediate.subclasses()} == {r.name for r in soap.model.relations}
    on_top = w[s + "On-Top-Of"]
    (definition,) = on_top.equivalent_to
    assert w[s + "Greater-Z"] in definition.Classes  # greater-z(a, b) and (x-EQ(a, b) or ...) and ...
    contained = w[s + "Contained-In"].equivalent_to[0]
    assert {c.name for part in contained.Classes for c in part.Classes} == {"X-TPP", "X-NTPP", "Y-TPP", "Y-NTPP", "Z-TPP", "Z-NTPP"}
    not_contained = w[s + "Not-Contained-In"].equivalent_to[0]  # the complement, within StateRelation
    assert w[s + "StateRelation"] in not_contained.Classes
    assert any(isinstance(c, owlready2.Not) and c.Class is w[s + "Contained-In"] for c in not_contained.Classes)


def test_predicates_are_linked_to_the_state_relations_that_define_them():
    soap = Soap(KITTING)
    w, s = soap.w, soap.s

    def relations(cls_name: str) -> set[str]:
        return {
            r.value.name
            for r in w[s + cls_name].is_a
            if isinstance(r, owlready2.Restriction) and r.property is w[s + "hasPredicate_StateRelation"]
        }

    assert relations("Part-Location-Kit") == {"PartiallyIn"}  # NIST: Part-Location-Kit uses PartiallyIn
    assert relations("Worktable-Empty") == {"OnTopWithContact"}
    for p in soap.model.predicates:
        assert bool(relations(nist_class(p.name))) == (p.definition is not None), p.name
    decl = w[s + "worktable-empty"]
    assert w["https://w3id.org/kdsl#definition"][decl] == ["not OnTopWithContact(worktable.SolidObject, worktable)"]


def test_converse_builtin_relations_are_written_the_right_way_round():
    soap = Soap(CELL)
    above = soap.w[soap.s + "Above"].equivalent_to[0]  # smaller-z(b, a) and x-PO(b, a)
    assert {c.name for c in above.Classes} == {"Greater-Z", "X-PO"}


def test_scenario_facts_are_individuals_of_the_predicate_classes(tmp_path):
    from kdsl.lower.owl_read import load_texts

    m = model(KITTING)
    names = iris(m)
    files = owl_files(KITTING)
    w = load_texts(files).world
    ns, s = names.scenario_ns("a2b2c1"), names.soap_ns
    scenario = next(x for x in m.scenarios if x.name == "a2b2c1")
    init = w[ns + "a2b2c1.init"]
    facts = values(w, init, s + "hasInit_Predicate")
    assert len(facts) == sum(isinstance(c, ir.Literal) for c in scenario.init)
    numbers = values(w, init, s + "hasInit_Function")
    assert len(numbers) == sum(isinstance(c, ir.Comparison) for c in scenario.init)
    fact = next(f for f in facts if values(w, f, s + "hasPredicate_Name") == ["worktable-empty"])
    assert values(w, fact, s + "hasPredicate_ReferenceObject") == [w[ns + "work_table_1"]]
    assert w[s + "Worktable-Empty"] in fact.is_a
    problem = w[ns + "a2b2c1.problem"]
    assert [o.name for o in sorted(values(w, problem, s + "hasProblem_Object"), key=lambda o: order(w, o))] == [
        o.name for o in scenario.objects
    ]
    goal = values(w, problem, s + "hasProblem_Goal")[0]
    assert len(values(w, goal, s + "hasGoal_Function")) == 3 and len(values(w, goal, s + "hasGoal_Predicate")) == 1

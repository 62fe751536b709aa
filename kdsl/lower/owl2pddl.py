"""OWL → PDDL: rebuild the planning part of a model from the SOAP and instance ontologies alone.

This is the paper's own path (§4.3: the PDDL files are generated from the ontology). The
reader uses owlready2, not kdsl's IR, to read what kdsl.emit.owl wrote: the ``PDDL_Domain``
individual and its predicates, functions and actions (parameter lists by ``hasParameter_Next``,
literals with their polarity, negative ones as ``owl:NegativePropertyAssertion``), the class
hierarchy of the imported class model, and each ``PDDL_Problem`` with its objects, initial
state and goal. The result is a Model IR holding just that; the PDDL emitter turns it into
text, which ``check_owl_pddl`` compares with the PDDL target's output (KD301 at the model
source of each difference; kdsl.lower.owl_compare).
"""

from __future__ import annotations

from decimal import Decimal

import owlready2

from kdsl import ir
from kdsl.emit.owl_soap_vocab import ARITHMETIC, COMPARISONS, OPERATIONS
from kdsl.lower.owl_names import KDSL, RDFS, SOAP_FILE as SOAP_STEM
from kdsl.lower.owl_read import Loaded

_COMPARISON = {v: k for k, v in COMPARISONS.items()}
_OPERATION = {v: k for k, v in OPERATIONS.items()}
_ARITHMETIC = {v: k for k, v in ARITHMETIC.items()}
SOAP_FILE = f"{SOAP_STEM}.owl"


class OwlReadError(Exception):
    """The ontologies load but do not hold a well-formed planning model."""


class Reader:
    """Reads one loaded set of kdsl ontologies; ``soap`` is the SOAP ontology of the set."""

    def __init__(self, world: owlready2.World, soap: owlready2.Ontology) -> None:
        self.world = world
        self.soap = soap
        self.s = soap.base_iri  # the SOAP namespace, ending with '#'
        self._order = world[KDSL + "order"]
        self._comment = world[RDFS + "comment"]
        self._negatives: dict[tuple[int, int], list] = {}
        query = """SELECT ?s ?p ?o { ?x a owl:NegativePropertyAssertion ; owl:sourceIndividual ?s ;
                   owl:assertionProperty ?p ; owl:targetIndividual ?o }"""
        for source, prop, target in world.sparql(query, error_on_undefined_entities=False):
            self._negatives.setdefault((source.storid, prop.storid), []).append(target)

    # ---------------------------------------------------------------- access

    def prop(self, name: str):
        p = self.world[self.s + name]
        if p is None:
            raise OwlReadError(f"{SOAP_FILE} does not declare the property {name}")
        return p

    def values(self, ind, name: str) -> list:
        """The values; one triple stated in two files (init and goal) counts once."""
        return list(dict.fromkeys(self.prop(name)[ind]))

    def one(self, ind, name: str, required: bool = True):
        vs = self.values(ind, name)
        if len(vs) > 1:
            raise OwlReadError(f"{self.label(ind)} has {len(vs)} values of {name}")
        if not vs:
            if required:
                raise OwlReadError(f"{self.label(ind)} has no {name}")
            return None
        return vs[0]

    def negatives(self, ind, name: str) -> list:
        return self._negatives.get((ind.storid, self.prop(name).storid), [])

    def position(self, ind) -> int:
        vs = set(self._order[ind]) if self._order is not None else set()
        if len(vs) > 1:
            raise OwlReadError(f"{self.label(ind)} has {len(vs)} kdsl:order values")
        return int(vs.pop()) if vs else 0

    def doc(self, ind) -> str | None:
        vs = self._comment[ind] if self._comment is not None else []
        return str(vs[0]) if vs else None

    def by_position(self, inds: list) -> list:
        return sorted(inds, key=lambda i: (self.position(i), i.iri))

    def label(self, ind) -> str:
        return getattr(ind, "iri", str(ind))

    def soap_class(self, ind, choices: dict[str, str]) -> str:
        """The value in ``choices`` of the SOAP class ``ind`` is asserted in (e.g. IntLesserThanInt → '<')."""
        for c in ind.is_a:
            iri = getattr(c, "iri", "")
            if iri.startswith(self.s) and iri[len(self.s) :] in choices:
                return choices[iri[len(self.s) :]]
        raise OwlReadError(f"{self.label(ind)} is none of {', '.join(sorted(choices))}")

    def is_a(self, ind, name: str) -> bool:
        return any(getattr(c, "iri", "") == self.s + name for c in ind.is_a)

    # ---------------------------------------------------------------- the model

    def model(self) -> ir.Model:
        domains = list(self.world[self.s + "PDDL_Domain"].instances())
        if len(domains) != 1:
            raise OwlReadError(f"{SOAP_FILE} has {len(domains)} PDDL_Domain individuals, not one")
        domain = domains[0]
        name = self.one(domain, "hasDomain_Name", required=False)
        ontology = ir.Ontology(name=str(name), doc=self.doc(domain)) if name is not None else None
        predicates = tuple(self.predicate(p) for p in self.by_position(self.values(domain, "hasDomain_Predicate")))
        functions = tuple(self.function(f) for f in self.by_position(self.values(domain, "hasDomain_Function")))
        actions = tuple(self.action(a) for a in self.by_position(self.values(domain, "hasDomain_Action")))
        problems = [p for p in self.world[self.s + "PDDL_Problem"].instances()]
        scenarios = tuple(self.scenario(p) for p in self.by_position(problems))
        return ir.Model(
            ontology=ontology,
            classes=self.classes(),
            predicates=predicates,
            functions=functions,
            actions=actions,
            scenarios=scenarios,
        )

    def classes(self) -> tuple[ir.Class, ...]:
        """The classes of the imported class model, with their parents, in declaration order."""
        found = []
        for onto in self.soap.imported_ontologies:
            for c in onto.classes():
                if self._order is not None and self._order[c]:
                    parents = [p for p in dict.fromkeys(c.is_a) if isinstance(p, owlready2.ThingClass) and p is not owlready2.Thing]
                    parent = parents[0].name if parents else None
                    found.append((self.position(c), ir.Class(name=c.name, parent=parent)))
        return tuple(c for _, c in sorted(found, key=lambda pc: (pc[0], pc[1].name)))

    def param(self, ind) -> ir.Param:
        types = [c for c in dict.fromkeys(ind.is_a) if isinstance(c, owlready2.ThingClass) and c.iri != self.s + "PDDL_Parameter"]
        if len(types) != 1:
            raise OwlReadError(f"parameter {self.label(ind)} has {len(types)} types, not one")
        return ir.Param(name=str(self.one(ind, "hasParameter_Name")), type=types[0].name)

    def predicate(self, ind) -> ir.Predicate:
        params = [self.one(ind, f"hasPredicate_{r}Parameter", required=False) for r in ("Reference", "Target")]
        return ir.Predicate(
            name=str(self.one(ind, "hasPredicate_Name")),
            params=tuple(self.param(p) for p in params if p is not None),
            doc=self.doc(ind),
        )

    def function(self, ind) -> ir.Function:
        params = [self.one(ind, f"hasFunction_{r}Param", required=False) for r in ("Ref", "Target")]
        return ir.Function(
            name=str(self.one(ind, "hasFunction_Name")),
            params=tuple(self.param(p) for p in params if p is not None),
            doc=self.doc(ind),
        )

    def parameter_list(self, plist) -> list:
        """The members of a ``PDDL_ParameterList`` in ``hasParameter_Next`` order."""
        members = self.values(plist, "hasParameterList_Parameter")
        nexts = {m.storid: self.one(m, "hasParameter_Next", required=False) for m in members}
        pointed = {n.storid for n in nexts.values() if n is not None}
        heads = [m for m in members if m.storid not in pointed]
        if members and len(heads) != 1:
            raise OwlReadError(f"{self.label(plist)} has {len(heads)} first parameters, not one")
        chain = []
        current = heads[0] if heads else None
        while current is not None and current.storid in nexts and current not in chain:
            chain.append(current)
            current = nexts[current.storid]
        if len(chain) != len(members):
            raise OwlReadError(f"the hasParameter_Next chain of {self.label(plist)} misses some of its parameters")
        return chain

    def action(self, ind) -> ir.Action:
        params = self.parameter_list(self.one(ind, "hasAction_ParameterList"))

        def arg(p) -> str:
            return str(self.one(p, "hasParameter_Name"))

        return ir.Action(
            name=str(self.one(ind, "hasAction_Name")),
            params=tuple(self.param(p) for p in params),
            doc=self.doc(ind),
            preconditions=tuple(self.conditions(self.one(ind, "hasAction_Precondition"), "Precondition", arg)),
            effects=tuple(self.conditions(self.one(ind, "hasAction_Effect"), "Effect", arg)),
        )

    def scenario(self, ind) -> ir.Scenario:
        def arg(o) -> str:
            return o.name

        type_of = self.world[self.s + "hasObject_Type"]
        objects = []
        for o in self.by_position(self.values(ind, "hasProblem_Object")):
            types = list(dict.fromkeys(type_of[o])) if type_of is not None else []
            if len(types) != 1:
                raise OwlReadError(f"object {self.label(o)} has {len(types)} hasObject_Type values, not one")
            t = types[0]
            objects.append(ir.ObjectDecl(name=o.name, type=getattr(t, "name", str(t).rsplit("#", 1)[-1])))
        init = self.one(ind, "hasProblem_Init", required=False)
        goal = self.one(ind, "hasProblem_Goal", required=False)
        return ir.Scenario(
            name=str(self.one(ind, "hasProblem_Name")),
            doc=self.doc(ind),
            objects=tuple(objects),
            init=tuple(self.conditions(init, "Init", arg)) if init is not None else (),
            goal=tuple(self.conditions(goal, "Goal", arg)) if goal is not None else (),
        )

    # ---------------------------------------------------------------- conditions and expressions

    def conditions(self, owner, kind: str, arg) -> list:
        """The literals, comparisons and operations of a precondition, effect, initial state or goal."""
        items = [(i, False) for i in self.values(owner, f"has{kind}_Predicate")]
        items += [(i, True) for i in self.negatives(owner, f"has{kind}_Predicate")]
        found = [(self.position(i), self.literal(i, negated, arg, kind)) for i, negated in items]
        extra = {"Effect": "FunctionOperation"}.get(kind, "Function")
        if self.world[f"{self.s}has{kind}_{extra}"] is not None:
            for i in self.values(owner, f"has{kind}_{extra}"):
                node = self.operation(i, arg) if extra == "FunctionOperation" else self.comparison(i, arg)
                found.append((self.position(i), node))
        return [node for _, node in sorted(found, key=lambda pn: pn[0])]

    def literal(self, ind, negated: bool, arg, kind: str) -> ir.Literal:
        role = "Object" if kind in ("Init", "Goal") else "Parameter"
        args = [self.one(ind, f"hasPredicate_{r}{role}", required=False) for r in ("Reference", "Target")]
        return ir.Literal(
            predicate=str(self.one(ind, "hasPredicate_Name")),
            args=tuple(arg(a) for a in args if a is not None),
            negated=negated,
        )

    def comparison(self, ind, arg) -> ir.Comparison:
        return ir.Comparison(
            op=self.soap_class(ind, _COMPARISON),
            left=self.expr(self.one(ind, "hasFunctionBool_FirstFunction"), arg),
            right=self.expr(self.one(ind, "hasFunctionBool_SecondFunction"), arg),
        )

    def operation(self, ind, arg) -> ir.NumericEffect:
        return ir.NumericEffect(
            op=self.soap_class(ind, _OPERATION),
            target=self.term(self.one(ind, "hasFunctionOperation_Function"), arg),
            value=self.expr(self.one(ind, "hasFunctionOperation_Value"), arg),
        )

    def term(self, ind, arg) -> ir.FTerm:
        scenario = bool(self.values(ind, "hasFunction_RefObject") or self.values(ind, "hasFunction_TargetObject"))
        role = "Object" if scenario else "Param"
        args = [self.one(ind, f"hasFunction_{r}{role}", required=False) for r in ("Ref", "Target")]
        return ir.FTerm(function=str(self.one(ind, "hasFunction_Name")), args=tuple(arg(a) for a in args if a is not None))

    def expr(self, ind, arg) -> ir.Expr:
        if self.is_a(ind, "PDDL_Number"):
            return ir.Number(value=decimal(self.one(ind, "hasNumber_Value")))
        if self.is_a(ind, "PDDL_Function"):
            return self.term(ind, arg)
        if self.is_a(ind, "PDDL_Negation"):
            return ir.Neg(arg=self.expr(self.one(ind, "hasExpression_Operand"), arg))
        return ir.BinOp(
            op=self.soap_class(ind, _ARITHMETIC),
            left=self.expr(self.one(ind, "hasExpression_Left"), arg),
            right=self.expr(self.one(ind, "hasExpression_Right"), arg),
        )


def decimal(value) -> Decimal:
    """owlready2 reads xsd:decimal as a float; its shortest repr is the decimal kdsl wrote."""
    if isinstance(value, Decimal):
        return value
    if isinstance(value, float):
        return Decimal(repr(value))
    return Decimal(str(value))


def soap_ontology(loaded: Loaded) -> owlready2.Ontology:
    for path, onto in loaded.ontologies.items():
        if path.rsplit("/", 1)[-1] == SOAP_FILE:
            return onto
    raise OwlReadError(f"no {SOAP_FILE} among the OWL files")


def read_model(loaded: Loaded) -> ir.Model:
    """The planning part of the model, rebuilt from the loaded ontologies alone."""
    return Reader(loaded.world, soap_ontology(loaded)).model()


def owl_to_pddl(loaded: Loaded) -> dict[str, str]:
    """The PDDL files (``pddl/domain.pddl``, ``pddl/problem-<s>.pddl``) generated from the ontologies."""
    from kdsl.emit.pddl import PddlEmitter

    return PddlEmitter().emit(read_model(loaded))

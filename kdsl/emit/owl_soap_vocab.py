"""Emitter stage, OWL target: the fixed vocabulary of the SOAP ontology (paper §4.2).

Names are NIST's where NIST has one (Intention/ontology/soap.owl: ``PDDL_Action``,
``hasAction_ParameterList``, ``hasFailureMode_Predicate``, ...; Ontology/Kitting/soap.owl:
``hasPredicate_ReferenceParameter``, ``RCC8Relation``, ``IntermediateStateRelation``); the
others follow the same ``hasClass_Property`` pattern. This table is data: the builders at the
end turn it into RDF/XML nodes, in table order.
"""

from __future__ import annotations

from dataclasses import dataclass

from kdsl.emit.rdf_xml import El, Vocabulary
from kdsl.lower.owl_names import OWL, XSD


@dataclass(frozen=True)
class VClass:
    name: str
    parent: str | None
    comment: str


@dataclass(frozen=True)
class VProperty:
    name: str
    domain: str
    range: str | None  # a SOAP class, an xsd: datatype ("xsd:string"), or None (a model object)
    comment: str
    functional: bool = True
    inverse_functional: bool = False

    @property
    def is_data(self) -> bool:
        return bool(self.range and self.range.startswith("xsd:"))


COMPARISONS = {
    "<": "IntLesserThanInt",
    "<=": "IntLesserOrEqualInt",
    "=": "IntEqualInt",
    "!=": "IntNotEqualInt",
    ">=": "IntGreaterOrEqualInt",
    ">": "IntGreaterThanInt",
}
OPERATIONS = {"increase": "Increase", "decrease": "Decrease", "assign": "Assign"}
ARITHMETIC = {"+": "PDDL_Sum", "-": "PDDL_Difference", "*": "PDDL_Product", "/": "PDDL_Quotient"}

CLASSES: tuple[VClass, ...] = (
    VClass("PDDL", None, "The planning knowledge of SOAP: the PDDL domain, its actions, and the planning problems."),
    VClass("PDDL_Domain", "PDDL", "The planning domain of the model: its predicates, functions and actions."),
    VClass("PDDL_Action", "PDDL", "A PDDL action: a parameter list, a precondition, an effect and its failure modes."),
    VClass("PDDL_ParameterList", "PDDL", "The parameters of an action, chained in order by hasParameter_Next."),
    VClass(
        "PDDL_Parameter",
        "PDDL",
        "A typed parameter of an action, predicate or function; it is also an individual of its type's class.",
    ),
    VClass("PDDL_Precondition", "PDDL", "The precondition of an action: literals (negative ones as negative property assertions) and comparisons."),
    VClass("PDDL_Effect", "PDDL", "The effect of an action: literals (negative ones as negative property assertions) and function operations."),
    VClass("PDDL_Expression", "PDDL", "A numeric expression: a function term, a number, or arithmetic on expressions."),
    VClass("PDDL_Function", "PDDL_Expression", "A numeric function (a PDDL fluent): its declaration, or a term applying it to parameters or objects."),
    VClass("PDDL_Number", "PDDL_Expression", "A number in a numeric expression (hasNumber_Value)."),
    VClass("PDDL_Sum", "PDDL_Expression", "The sum (+) of hasExpression_Left and hasExpression_Right."),
    VClass("PDDL_Difference", "PDDL_Expression", "The difference (-) of hasExpression_Left and hasExpression_Right."),
    VClass("PDDL_Product", "PDDL_Expression", "The product (*) of hasExpression_Left and hasExpression_Right."),
    VClass("PDDL_Quotient", "PDDL_Expression", "The quotient (/) of hasExpression_Left and hasExpression_Right."),
    VClass("PDDL_Negation", "PDDL_Expression", "The negation (-) of hasExpression_Operand."),
    VClass("PDDL_FunctionBool", "PDDL", "A comparison of two numeric expressions (hasFunctionBool_FirstFunction, hasFunctionBool_SecondFunction)."),
    VClass("IntLesserThanInt", "PDDL_FunctionBool", "first < second"),
    VClass("IntLesserOrEqualInt", "PDDL_FunctionBool", "first <= second"),
    VClass("IntEqualInt", "PDDL_FunctionBool", "first = second"),
    VClass("IntNotEqualInt", "PDDL_FunctionBool", "first != second"),
    VClass("IntGreaterOrEqualInt", "PDDL_FunctionBool", "first >= second"),
    VClass("IntGreaterThanInt", "PDDL_FunctionBool", "first > second"),
    VClass("PDDL_FunctionOperation", "PDDL", "A numeric effect: hasFunctionOperation_Function is changed by hasFunctionOperation_Value."),
    VClass("Increase", "PDDL_FunctionOperation", "The function increases by the value."),
    VClass("Decrease", "PDDL_FunctionOperation", "The function decreases by the value."),
    VClass("Assign", "PDDL_FunctionOperation", "The function is set to the value."),
    VClass("PDDL_Problem", "PDDL", "A planning problem (a scenario): its objects, initial state and goal."),
    VClass("PDDL_Init", "PDDL", "The initial state of a problem: facts and function values."),
    VClass("PDDL_Goal", "PDDL", "The goal of a problem: literals and comparisons."),
    VClass(
        "Predicate",
        None,
        "A Boolean state variable. A predicate has a reference parameter (the first) and a target parameter "
        "(the second); with one parameter it has only the reference one. Each predicate of the model is a "
        "subclass; its declaration and each of its uses in actions and scenarios are individuals of it.",
    ),
    VClass("StateRelation", None, "A spatial relation between two objects (paper §4.2.2)."),
    VClass(
        "RCC8Relation",
        "StateRelation",
        "RCC8 applied along each axis: DC, EC, PO, EQ, TPP, NTPP, TPPi, NTPPi of the two objects' extents on X, Y or Z.",
    ),
    VClass("CardinalDirection", "StateRelation", "Greater or smaller centre of the first object along X, Y or Z."),
    VClass(
        "IntermediateStateRelation",
        "StateRelation",
        "A state relation defined from RCC8 relations and cardinal directions (or from other intermediate ones).",
    ),
    VClass("FailureMode", None, "A way an action can fail (FMEA, paper Table 2): description, occurrence, causes, effects and the predicates that detect it."),
    VClass("FailureCause", None, "A cause of a failure mode."),
    VClass("FailureEffect", None, "An effect of a failure mode, with its severity (1-10)."),
)

_ANY = None  # range: an individual of the class model (an object of a scenario)
PROPERTIES: tuple[VProperty, ...] = (
    VProperty("hasDomain_Name", "PDDL_Domain", "xsd:string", "The name of the model (the PDDL emitter derives the domain name from it)."),
    VProperty("hasDomain_Action", "PDDL_Domain", "PDDL_Action", "An action of the domain.", functional=False, inverse_functional=True),
    VProperty("hasDomain_Predicate", "PDDL_Domain", "Predicate", "The declaration of a predicate of the domain.", functional=False, inverse_functional=True),
    VProperty("hasDomain_Function", "PDDL_Domain", "PDDL_Function", "The declaration of a function of the domain.", functional=False, inverse_functional=True),
    VProperty("hasAction_Name", "PDDL_Action", "xsd:string", "The name of the action."),
    VProperty("hasAction_ParameterList", "PDDL_Action", "PDDL_ParameterList", "The parameters of the action.", inverse_functional=True),
    VProperty("hasAction_Precondition", "PDDL_Action", "PDDL_Precondition", "The precondition of the action.", inverse_functional=True),
    VProperty("hasAction_Effect", "PDDL_Action", "PDDL_Effect", "The effect of the action.", inverse_functional=True),
    VProperty("hasAction_FailureMode", "PDDL_Action", "FailureMode", "A failure mode of the action.", functional=False, inverse_functional=True),
    VProperty("hasParameterList_Parameter", "PDDL_ParameterList", "PDDL_Parameter", "A parameter of the list.", functional=False, inverse_functional=True),
    VProperty("hasParameter_Next", "PDDL_Parameter", "PDDL_Parameter", "The next parameter of the same list; the first is the one no parameter points to.", inverse_functional=True),
    VProperty("hasParameter_Name", "PDDL_Parameter", "xsd:string", "The name of the parameter (without PDDL's '?')."),
    VProperty("hasPrecondition_Predicate", "PDDL_Precondition", "Predicate", "A literal of the precondition.", functional=False),
    VProperty("hasPrecondition_Function", "PDDL_Precondition", "PDDL_FunctionBool", "A comparison of the precondition.", functional=False),
    VProperty("hasEffect_Predicate", "PDDL_Effect", "Predicate", "A literal the action makes true (false, as a negative property assertion).", functional=False),
    VProperty("hasEffect_FunctionOperation", "PDDL_Effect", "PDDL_FunctionOperation", "A numeric effect of the action.", functional=False),
    VProperty("hasPredicate_Name", "Predicate", "xsd:string", "The name of the predicate."),
    VProperty("hasPredicate_ReferenceParameter", "Predicate", "PDDL_Parameter", "The first parameter (declarations) or argument (uses in actions)."),
    VProperty("hasPredicate_TargetParameter", "Predicate", "PDDL_Parameter", "The second parameter (declarations) or argument (uses in actions)."),
    VProperty("hasPredicate_ReferenceObject", "Predicate", _ANY, "The first argument of a fact of a scenario: an object."),
    VProperty("hasPredicate_TargetObject", "Predicate", _ANY, "The second argument of a fact of a scenario: an object."),
    VProperty("hasPredicate_StateRelation", "Predicate", "StateRelation", "A state relation the predicate's spatial definition uses.", functional=False),
    VProperty("hasFunction_Name", "PDDL_Function", "xsd:string", "The name of the function."),
    VProperty("hasFunction_RefParam", "PDDL_Function", "PDDL_Parameter", "The first parameter (declarations) or argument (uses in actions)."),
    VProperty("hasFunction_TargetParam", "PDDL_Function", "PDDL_Parameter", "The second parameter (declarations) or argument (uses in actions)."),
    VProperty("hasFunction_RefObject", "PDDL_Function", _ANY, "The first argument of a function term of a scenario: an object."),
    VProperty("hasFunction_TargetObject", "PDDL_Function", _ANY, "The second argument of a function term of a scenario: an object."),
    VProperty("hasNumber_Value", "PDDL_Number", "xsd:decimal", "The value of the number."),
    VProperty("hasExpression_Left", "PDDL_Expression", "PDDL_Expression", "The left operand."),
    VProperty("hasExpression_Right", "PDDL_Expression", "PDDL_Expression", "The right operand."),
    VProperty("hasExpression_Operand", "PDDL_Negation", "PDDL_Expression", "The negated operand."),
    VProperty("hasFunctionBool_FirstFunction", "PDDL_FunctionBool", "PDDL_Expression", "The left side of the comparison."),
    VProperty("hasFunctionBool_SecondFunction", "PDDL_FunctionBool", "PDDL_Expression", "The right side of the comparison."),
    VProperty("hasFunctionOperation_Function", "PDDL_FunctionOperation", "PDDL_Function", "The function term the operation changes."),
    VProperty("hasFunctionOperation_Value", "PDDL_FunctionOperation", "PDDL_Expression", "The amount (increase, decrease) or the new value (assign)."),
    VProperty("hasProblem_Name", "PDDL_Problem", "xsd:string", "The name of the scenario."),
    VProperty("hasProblem_Domain", "PDDL_Problem", "PDDL_Domain", "The domain of the problem."),
    VProperty("hasProblem_Object", "PDDL_Problem", _ANY, "An object of the problem (its PDDL type is the annotation hasObject_Type).", functional=False),
    VProperty("hasProblem_Init", "PDDL_Problem", "PDDL_Init", "The initial state of the problem.", inverse_functional=True),
    VProperty("hasProblem_Goal", "PDDL_Problem", "PDDL_Goal", "The goal of the problem.", inverse_functional=True),
    VProperty("hasInit_Predicate", "PDDL_Init", "Predicate", "A fact of the initial state (a negative one as a negative property assertion).", functional=False),
    VProperty("hasInit_Function", "PDDL_Init", "PDDL_FunctionBool", "A function value of the initial state (function = number).", functional=False),
    VProperty("hasGoal_Predicate", "PDDL_Goal", "Predicate", "A literal of the goal (a negative one as a negative property assertion).", functional=False),
    VProperty("hasGoal_Function", "PDDL_Goal", "PDDL_FunctionBool", "A comparison of the goal.", functional=False),
    VProperty("hasFailureMode_Description", "FailureMode", "xsd:string", "What goes wrong."),
    VProperty("hasFailureMode_Occurrence", "FailureMode", "xsd:decimal", "How often it goes wrong, in percent."),
    VProperty("hasFailureMode_Contingency", "FailureMode", "xsd:string", "What the system does when the failure is detected (e.g. replan)."),
    VProperty("hasFailureMode_Cause", "FailureMode", "FailureCause", "A cause of the failure mode.", functional=False),
    VProperty("hasFailureMode_Effect", "FailureMode", "FailureEffect", "An effect of the failure mode.", functional=False),
    VProperty(
        "hasFailureMode_Predicate",
        "FailureMode",
        "Predicate",
        "A predicate whose value detects the failure: one that holds (or, as a negative property assertion, "
        "does not hold) after the action when it has failed this way.",
        functional=False,
    ),
    VProperty("hasFailureCause_Description", "FailureCause", "xsd:string", "The cause."),
    VProperty("hasFailureCause_FailureEffect", "FailureCause", "FailureEffect", "An effect the cause leads to.", functional=False),
    VProperty("hasFailureEffect_Description", "FailureEffect", "xsd:string", "The effect."),
    VProperty("hasFailureEffect_FailureSeverity", "FailureEffect", "xsd:int", "The severity of the effect, 1 (none) to 10 (hazardous)."),
)
VOCABULARY_NAMES = frozenset([c.name for c in CLASSES] + [p.name for p in PROPERTIES] + ["hasObject_Type"])

# Sibling classes no individual can belong to two of.
DISJOINT = (
    ("PDDL", "Predicate", "StateRelation", "FailureMode", "FailureCause", "FailureEffect"),
    ("PDDL_Domain", "PDDL_Action", "PDDL_ParameterList", "PDDL_Parameter", "PDDL_Precondition", "PDDL_Effect",
     "PDDL_Expression", "PDDL_FunctionBool", "PDDL_FunctionOperation", "PDDL_Problem", "PDDL_Init", "PDDL_Goal"),
    ("PDDL_Function", "PDDL_Number", "PDDL_Sum", "PDDL_Difference", "PDDL_Product", "PDDL_Quotient", "PDDL_Negation"),
    tuple(COMPARISONS.values()),
    tuple(OPERATIONS.values()),
)  # fmt: skip  (not RCC8Relation and CardinalDirection: one relation instance is both, e.g. On-Top-Of)


def vocabulary_nodes(v: Vocabulary, soap: str) -> tuple[list[El], list[El], list[El]]:
    """(classes, properties, disjointness axioms) of the fixed SOAP vocabulary."""
    classes = []
    for c in CLASSES:
        children = [v.res("rdfs:subClassOf", soap + c.parent)] if c.parent else []
        children.append(v.lit("rdfs:comment", c.comment))
        classes.append(v.node("owl:Class", soap + c.name, *children))
    props = []
    for p in PROPERTIES:
        children = []
        if p.functional:
            children.append(v.res("rdf:type", OWL + "FunctionalProperty"))
        if p.inverse_functional:
            children.append(v.res("rdf:type", OWL + "InverseFunctionalProperty"))
        children.append(v.res("rdfs:domain", soap + p.domain))
        if p.range:
            children.append(v.res("rdfs:range", XSD + p.range[4:] if p.is_data else soap + p.range))
        children.append(v.lit("rdfs:comment", p.comment))
        props.append(v.node("owl:DatatypeProperty" if p.is_data else "owl:ObjectProperty", soap + p.name, *children))
    props.append(
        v.node(
            "owl:AnnotationProperty",
            soap + "hasObject_Type",
            v.lit("rdfs:comment", "The PDDL type (a class of the class model) of an object of a problem."),
        )
    )
    disjoint = [
        El("owl:AllDisjointClasses", (), (v.collection("owl:members", [soap + n for n in group]),)) for group in DISJOINT
    ]
    return classes, props, disjoint

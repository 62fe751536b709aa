"""Run-time stage, the interpreter: plan + world → a CRCL program (late binding, paper §3.4).

For each plan step the interpreter takes the action's command table (``kdsl.crcl.translate``),
binds the action's parameters to the step's objects, resolves the table's pose expressions on
the world as it is before the step (``kdsl.runtime.binding``) and writes the step's CRCL
commands; then the world simulator carries the commands out, so that the next step is bound
to the world the previous one left (the kit tray is taken from where put-kittray put it).
The program is one ``CRCLProgram`` — ``InitCanon``, every step's commands, ``EndCanon`` — that
validates against NIST's ``CRCLProgramInstance.xsd``.

Problems are ``InterpretError`` (KD503): a step whose action the model lacks, a wrong number
of objects, an action without robot commands to carry it out is fine (knowledge-only actions
have a message at least in kitting), a pose that cannot be bound.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

from kdsl import ir
from kdsl.crcl.program import BindingError, instantiate, program
from kdsl.crcl.template import CommandTemplate
from kdsl.crcl.translate import translate_action
from kdsl.diagnostics import Diagnostic, Diagnostics
from kdsl.runtime.binding import WorldResolver
from kdsl.runtime.planner import Step
from kdsl.runtime.simulator import Simulator, StepRun
from kdsl.runtime.state import binding_of
from kdsl.runtime.world import World


class InterpretError(Exception):
    def __init__(self, message: str, hint: str | None = None, span: ir.Span | None = None) -> None:
        super().__init__(message)
        self.message, self.hint, self.span = message, hint, span

    def diagnostic(self) -> Diagnostic:
        return Diagnostic("KD503", self.message, self.span, hint=self.hint)


@dataclass
class StepProgram:
    number: int  # 1-based, over the whole run
    step: Step
    commands: list[ET.Element]
    run: StepRun = field(default_factory=StepRun)


class Interpreter:
    """Binds and simulates plan steps one at a time on a world it owns."""

    def __init__(self, model: ir.Model, world: World, simulator: Simulator | None = None) -> None:
        self.model = model
        self.world = world
        self.simulator = simulator or Simulator(world)
        self.actions = {a.name: a for a in reversed(model.actions)}
        self._templates: dict[str, list[CommandTemplate]] = {}
        self.done: list[StepProgram] = []

    def fork(self) -> Interpreter:
        """An interpreter on a copy of the world, for a trial run (the monitor's calibration)."""
        world = self.world.copy()
        new = Interpreter(self.model, world, self.simulator.copy(world))
        new._templates = self._templates
        return new

    def action(self, step: Step, number: int) -> ir.Action:
        action = self.actions.get(step.action)
        if action is None:
            raise InterpretError(
                f"step {number} {step.text()}: the model has no action '{step.action}'",
                hint=f"its actions are: {', '.join(self.actions)}",
            )
        if len(step.args) != len(action.params):
            raise InterpretError(
                f"step {number} {step.text()}: {action.name} takes {len(action.params)} objects, not {len(step.args)}",
                hint=f"{action.name}({', '.join(f'{p.name}: {p.type}' for p in action.params)})",
                span=action.span,
            )
        unknown = [a for a in step.args if a not in self.world.declared]
        if unknown:
            raise InterpretError(f"step {number} {step.text()}: {', '.join(unknown)} is not an object of the scenario")
        return action

    def templates(self, action: ir.Action) -> list[CommandTemplate]:
        if action.name not in self._templates:
            diags = Diagnostics()
            out = translate_action(action, self.model, diags)
            if diags.has_errors:  # the CRCL target's check reports these before any run
                d = diags.errors[0]
                raise InterpretError(f"the robot commands of {action.name} are invalid: {d.message}", d.hint, d.span)
            self._templates[action.name] = out
        return self._templates[action.name]

    def step(self, step: Step, fault: str | None = None) -> StepProgram:
        """Bind one step on the world as it is, write its commands, then carry them out."""
        number = len(self.done) + 1
        action = self.action(step, number)
        bindings = binding_of(action, step.args)
        self.simulator.bring_in(action, bindings)
        templates = self.templates(action)
        resolver = WorldResolver(self.world)
        try:
            commands = instantiate(templates, bindings, resolver)
        except BindingError as e:
            raise InterpretError(
                f"step {number} {step.text()}: cannot bind {e}",
                hint="the world must locate every object the action's robot commands name",
                span=action.span,
            ) from None
        done = StepProgram(number, step, commands)
        done.run = self.simulator.run(action, bindings, templates, resolver, fault)
        self.done.append(done)
        return done

    def program(self, name: str | None = None) -> str:
        """The CRCL program of every step so far."""
        return program([c for s in self.done for c in s.commands], name=name)


def interpret(model: ir.Model, world: World, steps: list[Step] | tuple[Step, ...], name: str | None = None) -> tuple[str, Interpreter]:
    """A plan's CRCL program on ``world`` (changed by the run), and the interpreter that made it."""
    it = Interpreter(model, world)
    for s in steps:
        it.step(s)
    return it.program(name), it

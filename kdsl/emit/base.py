"""Emitter stage, shared part: the Emitter interface, the target registry and the Jinja set-up.

An emitter is pure: ``emit(model) -> {relative path: text}``. Only the CLI writes files.
``check(model, diags)`` reports, at their source spans, the constructs the target cannot
express; the build runs every selected target's check before any emitter writes.
Decisions are made in Python (a view model with final names and order); the templates in
``templates/<target>/`` only loop and lay out text.
"""

from __future__ import annotations

import hashlib
from decimal import Decimal
from functools import lru_cache
from typing import Callable, ClassVar

import jinja2

from kdsl import ir
from kdsl.diagnostics import Diagnostics
from kdsl.resources import cache_folder, templates_dir


class Emitter:
    """Base of all targets; subclasses set ``name`` and ``description`` and implement ``emit``."""

    name: ClassVar[str] = ""
    description: ClassVar[str] = ""
    xml: ClassVar[bool] = False  # autoescape templates
    # check() copes with a model the rules refused (unknown names, cycles): the build runs it
    # even then, so that one run reports this target's errors too
    checks_refused_models: ClassVar[bool] = False

    def check(self, model: ir.Model, diags: Diagnostics) -> None:
        """Report constructs of ``model`` this target cannot express (default: none)."""

    def emit(self, model: ir.Model) -> dict[str, str]:
        raise NotImplementedError

    def render(self, template: str, **context: object) -> str:
        return finish(environment(self.xml).get_template(f"{self.name}/{template}").render(**context))


_REGISTRY: dict[str, Callable[[], Emitter]] = {}


def register(cls: type[Emitter]) -> type[Emitter]:
    _REGISTRY[cls.name] = cls
    return cls


def targets() -> dict[str, Emitter]:
    """All targets, in the order the build runs them."""
    _load_all()
    return {name: factory() for name, factory in _REGISTRY.items()}


def _load_all() -> None:
    import importlib

    for module in TARGET_MODULES:
        try:
            importlib.import_module(module)
        except ModuleNotFoundError as e:  # a target whose module is not written yet
            if e.name != module:
                raise


# Build order; each module registers its emitter class(es) on import.
TARGET_MODULES = (
    "kdsl.emit.pddl",
    "kdsl.emit.owl",
    "kdsl.emit.xsd",
    "kdsl.emit.sql",
    "kdsl.emit.crcl",
    "kdsl.emit.docs",
)


@lru_cache(maxsize=2)
def environment(xml: bool) -> jinja2.Environment:
    options = dict(
        undefined=jinja2.StrictUndefined,
        autoescape=xml,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates_dir())), bytecode_cache=_compiled_templates(options), **options
    )
    env.filters["num"] = format_number
    return env


class _CompiledTemplates(jinja2.FileSystemBytecodeCache):
    """Jinja's compiled templates in kdsl's cache folder: compiling the templates costs 0.07 s
    at every start. Jinja keeps each with a checksum of its source and compiles a changed one
    again; a file that cannot be read or written is no error (the template is compiled)."""

    def load_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        try:
            super().load_bytecode(bucket)
        except Exception:  # a damaged file: Jinja's own checks catch most, not all
            bucket.reset()

    def dump_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        try:
            super().dump_bytecode(bucket)
        except OSError:
            pass


def _compiled_templates(options: dict[str, object]) -> jinja2.BytecodeCache | None:
    """The cache of compiled templates for these options, which shape the compiled code as the
    sources do: the folder is named after them and after Jinja's version."""
    key = hashlib.sha256(f"{jinja2.__version__} {sorted(options.items())!r}".encode("utf-8")).hexdigest()[:16]
    folder = cache_folder(f"jinja/{key}")
    return _CompiledTemplates(str(folder)) if folder is not None else None


def finish(text: str) -> str:
    """Normalise generated text: ``\\n`` endings, no trailing blanks, one final newline."""
    lines = [line.rstrip() for line in text.replace("\r\n", "\n").split("\n")]
    while lines and lines[-1] == "":
        lines.pop()
    return "\n".join(lines) + "\n"


def format_number(value: Decimal | int | float) -> str:
    """Plain decimal notation, no exponent, no trailing zeros: 0.7, 100, -0.0005."""
    d = Decimal(str(value)) if not isinstance(value, Decimal) else value
    text = format(d, "f")  # exact: no rounding to the decimal context's precision
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text

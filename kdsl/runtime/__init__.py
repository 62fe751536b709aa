"""Run-time stage: what the system does with a compiled model (paper §3.4, §4.2; docs/runtime.md).

``planner`` solves a scenario's PDDL (unified-planning, ENHSP) → ``interpreter`` binds each plan
step to the ``world`` as it then is (``binding``: late binding of pose expressions) and writes
its CRCL commands, which the ``simulator`` carries out on the geometric world → ``monitor``
evaluates the predicates' spatial definitions (``spatial`` over ``rcc8`` boxes from
``geometry``) against the symbolic ``state`` the plan expects, matches a failure to the
model's failure modes (``fmea``) and replans. ``database`` reads the initial poses from the
world database; ``report`` writes the run's log.
"""

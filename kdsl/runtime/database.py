"""Run-time stage, late binding: the initial poses of a world read from the world database.

``kdsl db load`` puts a scenario's world into a database whose ``ComposedPose`` view gives
every located object's pose in workstation coordinates (docs/sql.md). Reading the poses from
there instead of composing them from the model proves that the run time binds the plan to the
world as it is stored, not as it was written: a pose changed in the database (by a sensor
update, say) changes the robot program.

The database must hold the scenario asked for (its ``_kdsl_world`` row); anything else is a
KD502 error, as for ``kdsl db load``.
"""

from __future__ import annotations

import numpy as np
import sqlalchemy as sa

from kdsl.db.connect import DbError, explain, open_database
from kdsl.emit.sql.views import COMPOSED_POSE
from kdsl.lower.relational import WORLD_TABLE
from kdsl.runtime.geometry import pose_matrix

COLUMNS = ("name", "x", "y", "z", "vxx", "vxy", "vxz", "vzx", "vzy", "vzz")


def read_poses(url: str, scenario: str) -> dict[str, np.ndarray]:
    """Object name → 4×4 pose from the ``ComposedPose`` view of the database at ``url``."""
    db = open_database(url)
    q = db.dialect.ident
    try:
        with db.engine.connect() as conn:
            held = [r[0] for r in conn.execute(sa.text(f"SELECT {q('scenario')} FROM {q(WORLD_TABLE)}"))]
            if scenario not in held:
                raise DbError(
                    f"the database {db.shown} holds {_scenarios(held)}, not scenario '{scenario}'",
                    hint=f"load it first: kdsl db load MODEL_DIR --scenario {scenario} --db URL",
                )
            rows = conn.execute(sa.text(f"SELECT {', '.join(q(c) for c in COLUMNS)} FROM {q(COMPOSED_POSE)}")).all()
    except DbError:
        raise
    except (sa.exc.SQLAlchemyError, db.dbapi_error) as e:
        err = explain(db, e)
        if "no such table" in err.message.lower() or "doesn't exist" in err.message.lower() or "does not exist" in err.message.lower():
            err = DbError(
                f"the database {db.shown} has no kdsl world (no {WORLD_TABLE} table or {COMPOSED_POSE} view)",
                hint=f"load one first: kdsl db load MODEL_DIR --scenario {scenario} --db URL",
            )
        raise err from None
    finally:
        db.engine.dispose()
    out: dict[str, np.ndarray] = {}
    for name, x, y, z, vxx, vxy, vxz, vzx, vzy, vzz in rows:
        out[str(name)] = pose_matrix(
            (float(x), float(y), float(z)), (float(vxx), float(vxy), float(vxz)), (float(vzx), float(vzy), float(vzz))
        )
    return out


def _scenarios(names: list[str]) -> str:
    if not names:
        return "no scenario"
    return "scenario " + ", ".join(f"'{n}'" for n in names)

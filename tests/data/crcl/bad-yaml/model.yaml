# The three bad robot commands of the CRCL acceptance list, in the YAML spelling (tests/test_crcl_checks.py).
ontology:
  name: Cell
  units: {length: meter}
classes:
  Point:
    attributes:
      X: decimal
  SolidObject:
    abstract: true
    attributes:
      PrimaryLocation: Point
  Part: {is: SolidObject}
  Robot: {}
predicates:
  holding:
    params: {robot: Robot, part: Part}
    doc: holds
actions:
  pick:
    params: {robot: Robot, part: Part}
    requires:
      - not holding(robot, part)
    effects:
      - holding(robot, part)
    robot commands:
      - "MoveToo(to: pose(part))"
      - "SetEndEffector(setting: 1.5)"
      - "MoveTo(to: pose(gripper))"

# The YAML spelling: findings point into the YAML file, at the name inside the string.
classes:
  Robot:
    attributes:
      Gripper: {type: Gripers}
  Part: {}
predicates:
  robot-holds-part:
    params: {robot: Robot, part: Prt}
actions:
  take:
    params: {robot: Robot, part: Part}
    effects:
      - robot-holds-part(robot, prt)
      - robot-hold-part(robot, part)
scenarios:
  s1:
    objects:
      robot_1: Robot
    init:
      - robot-holds-part(robot_1, part_1)
    world:
      robot_1:
        class: Robot
        Gripper: 3
usecases:
  u:
    scenarios: [s1, s2]

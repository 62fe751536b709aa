# A small model that uses every construct of the language (the YAML spelling of model.kdsl),
# written by hand: the test compares its IR with the DSL's.
ontology:
  name: Cell
  doc: A work cell that uses every construct Its second doc line.
  units: {length: meter, angle: degree, weight: kilogram}
  namespace: http://example.org/cell.owl
  version: 1.10

imports: [objects.yaml]

types:
  PositiveDecimal:
    is: decimal > 0
    doc: a doc
  Prob: decimal >= 0 <= 1
  Offset: decimal > -1.5 < 1e3

enums:
  LengthUnit: [meter, millimeter, inch]
  Answer:
    values: [yes, no, on, off]
    doc: YAML 1.1 would read these as booleans

classes:
  Robot:
    is: SolidObject
    doc: A robot
    attributes:
      EndEffector: EndEffector?
      Weight: PositiveDecimal
  EndEffector: {is: SolidObject, abstract: true}
  Part:
    is: SolidObject
    attributes:
      Serial: string [0..1]
      Neighbours:
        type: ref Part [0..*]
        doc: parts next to this one
      Tags: string[1..3]

predicates:
  robot-holds-part:
    params: {robot: Robot, part: Part}
    doc: The Robot robot is holding the Part part.
    holds when: In-Contact-With(part, robot.EndEffector)
      and not (Under(part, robot) or (Over(part, robot.EndEffector.Tool)))
  part-not-searched:
    doc: flag
  robot-empty:
    params:
      - robot: Robot
    doc: The robot holds nothing. It may still have an end effector.
    holds when: not In-Contact-With(robot.EndEffector, robot)

relations:
  Contained-In:
    params: [a, b]
    formula: (x-TPP(a, b) or x-NTPP(a, b)) and (y-TPP(a, b) or y-NTPP(a, b)) and not z-DC(a, b)
  In-Contact-With:
    params: [a, b]
    formula: x-EC(a, b) or y-EC(a, b)
    doc: touching along one axis
  Under: {params: [a, b], formula: 'smaller-z(a, b)'}
  Over:
    params: [a, b]
    formula: "not not greater-z(a, b)"

functions:
  quantity-kit:
    params: {kit: Kit, partstray: PartsTray}
    doc: Quantity of parts
  capacity-kit: {params: {kit: Kit, partstray: PartsTray}}
  total-cost:

actions:
  put-part:
    params: {robot: Robot, part: Part, kit: Kit, partstray: PartsTray}
    doc: The Robot robot puts the Part part in the Kit kit.
    requires:
      - robot-holds-part(robot, part)
      - not robot-empty(robot)
      - quantity-kit(kit, partstray) < capacity-kit(kit, partstray)
      - quantity-kit(kit, partstray) + 1 <= capacity-kit(kit, partstray) * 2
      - quantity-kit(kit, partstray) != 0
      - quantity-kit(kit, partstray) >= -1
      - total-cost() > (1 - 2) - (3 - 4) / 5
      - total-cost() = -total-cost()
      - part-not-searched()
    effects:
      - not robot-holds-part(robot, part)
      - increase quantity-kit(kit, partstray) by 1
      - decrease total-cost() by 0.70
      - assign capacity-kit(kit, partstray) to quantity-kit(kit, partstray) - 1 * 2
    robot commands:
      - 'MoveTo(to: above(slot(kit, part), 0.1), straight: false)'
      - "SetEndEffector(setting: 1.0)"
      - 'Message("done \"now\"")'
      - Dwell(0.5, [1, 2], true, name)
      - Stop()
    failures:
      - failure: Part falls off of the end effector
        occurrence: 60%
        doc: The gripper opens too early.
        causes:
          - End effector hardware issues
          - Wrong grasp
        effects:
          - {effect: Downtime, severity: 9}
          - effect: Part damage
            severity: 5
        detected by: [robot-holds-part, not robot-empty]
        contingency: replan
      - failure: Part stays in the gripper
        occurrence: 2.5
        effects:
          - {effect: Downtime, severity: 3}
  look:
    params: {robot: Robot}
    effects: [part-not-searched()]

scenarios:
  one-kit:
    doc: One kit
    objects:
      robot_1: Robot
      part_a_1, part_a_2: Part
      kit_1: Kit
    init:
      - robot-empty(robot_1)
      - capacity-kit(kit_1, tray_1) = 2
    goal:
      - quantity-kit(kit_1, tray_1) = capacity-kit(kit_1, tray_1)
    world:
      robot_1:
        class: Robot
        Weight: 0.70
        PrimaryLocation:
          class: PoseLocationOn
          name: robot_1_pose
          RefObjectName: cell_1
          Point: {class: Point, X: 0.5, Y: 0, Z: -0.7}
          XAxis: {class: Vector, name: x_axis_1, I: 1, J: 0, K: 0}
          ZAxis: {class: Vector, name: z_axis_1}
        SecondaryLocation: [rel_1, rel_2]
        Bare: {class: Point, name: p2}
        Inline:
          class: PoseLocation
          Point: {class: Point, X: 1, Y: 2, Z: 3}
        EndEffector:
          class: VacuumEffector
          Description: "a vacuum gripper"
          Weight: 1e3
        slots:
          name: "the robot"
          class: 'its class'
        Enabled: true
        Disabled: false
        Answer: no
        Names:
          - a
          - b
        Empty: []
        Nothing: {class: Thing}
      part_a_1: Part
      station_1:  # repeated instances of one attribute
        class: Station
        Holder:
          - {class: Holder, name: h1, Size: 1}
          - class: Holder
            name: h2
            Size: 2
        Label: "main"
      shelf_1:
        class: Shelf
        Item: [a, b]
        Note: ["scattered", "again"]
        Box: {class: Box, name: b1, Size: 1}
  empty:
    doc: A scenario with nothing in it.

usecases:
  build-kit:
    title: Build a kit
    doc: Pick up an empty kit tray, fill it, store the finished kit.
    actors: [Robot, Operator]
    scenarios: [one-kit, empty, one-kit]
    steps:
      - Pick an empty kit tray
      - Fill it
  idle: {}

settings:
  contact_tolerance: 0.0005
  planner: enhsp
  title: "Cell: one"
  flags: [true, false]
  origin: {class: Point, X: 0, Y: 0, Z: 0}

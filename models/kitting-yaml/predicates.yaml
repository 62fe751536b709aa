# The 33 predicates and 3 functions of NIST's kitting domain (PDDLplans/domain-fluents.pddl, 2013), in its order; spatial definitions from Intention/ontology/soap.owl and Ontology/SIRO/Intention.owl.

predicates:
  endeffector-location-robot:
    params: {endeffector: EndEffector, robot: Robot}
    doc: The EndEffector endeffector is attached to the Robot robot.

  endeffector-location-endeffectorholder:
    params: {endeffector: EndEffector, endeffectorholder: EndEffectorHolder}
    doc: The EndEffector endeffector is in the EndEffectorHolder endeffectorholder.

  robot-with-endeffector:
    params: {robot: Robot, endeffector: EndEffector}
    doc: The Robot robot is equipped with the EndEffector endeffector.

  robot-with-no-endeffector:
    params: {robot: Robot}
    doc: The Robot robot is not equipped with an end effector.

  on-worktable-kit:
    params: {worktable: WorkTable, kit: Kit}
    doc: The Kit kit is on the WorkTable worktable.
    holds when: OnTopWithContact(kit.KitTray, worktable)  # NIST: On-Worktable-Kit = ref WorkTable, OnTopWithContact, target KitTray

  on-worktable-kittray:
    params: {worktable: WorkTable, kittray: KitTray}
    doc: The KitTray kittray is on the WorkTable worktable.

  worktable-empty:
    params: {worktable: WorkTable}
    doc: 'The WorkTable worktable is empty: nothing is on top of it.'
    holds when: not OnTopWithContact(worktable.SolidObject, worktable)  # NIST: Worktable-Empty = not (ref WorkTable, OnTopWithContact, any target); 'any object' approximated by the table's SolidObject list

  kit-location-lbwk:
    params: {kit: Kit, largeboxwithkits: LargeBoxWithKits}
    doc: The Kit kit is in the LargeBoxWithKits largeboxwithkits.
    holds when: PartiallyIn(kit.KitTray, largeboxwithkits.LargeContainer)  # NIST: Kit-Location-Lbwk = ref LargeBoxWithEmptyKitTrays (sic), PartiallyIn, target KitTray

  kit-location-worktable:
    params: {kit: Kit, worktable: WorkTable}
    doc: The Kit kit is on the WorkTable worktable.
    holds when: OnTopWithContact(kit.KitTray, worktable)  # NIST: Kit-Location-Worktable = ref WorkTable, OnTopWithContact, target KitTray

  kit-location-robot:
    params: {kit: Kit, robot: Robot}
    doc: The Kit kit is being held by the Robot robot.

  kittray-location-lbwekt:
    params: {kittray: KitTray, largeboxwithemptykittrays: LargeBoxWithEmptyKitTrays}
    doc: The KitTray kittray is in the LargeBoxWithEmptyKitTrays largeboxwithemptykittrays.

  kittray-location-robot:
    params: {kittray: KitTray, robot: Robot}
    doc: The KitTray kittray is being held by the Robot robot.

  kittray-location-worktable:
    params: {kittray: KitTray, worktable: WorkTable}
    doc: The KitTray kittray is on the WorkTable worktable.

  part-location-partstray:
    params: {part: Part, partstray: PartsTray}
    doc: The Part part is in the PartsTray partstray.

  part-location-kit:
    params: {part: Part, kit: Kit}
    doc: The Part part is in the Kit kit.
    holds when: PartiallyIn(part, kit.KitTray)  # NIST: Part-Location-Kit = ref KitTray, PartiallyIn, target Part

  part-location-robot:
    params: {part: Part, robot: Robot}
    doc: The Part part is being held by the Robot robot.

  robot-holds-kittray:
    params: {robot: Robot, kittray: KitTray}
    doc: The Robot robot is holding the KitTray kittray.

  robot-holds-kit:
    params: {robot: Robot, kit: Kit}
    doc: The Robot robot is holding the Kit kit.

  robot-holds-part:
    params: {robot: Robot, part: Part}
    doc: The Robot robot is holding the Part part.

  robot-empty:
    params: {robot: Robot}
    doc: The Robot robot is not holding anything (its end effector is empty).
    holds when: OnTopWithContact(robot.EndEffector, robot) and not OnTopWithContact(robot.EndEffector.HeldObject, robot.EndEffector)  # NIST SIRO Intention.owl: robot-empty = (ref Robot, OnTopWithContact, target VacuumEffector) and not (ref EndEffector, OnTopWithContact, target SolidObject)

  lbwk-not-full:
    params: {larboxwithkits: LargeBoxWithKits}
    doc: The LargeBoxWithKits larboxwithkits is not full.

  lbwekt-not-empty:
    params: {largeboxwithemptykittrays: LargeBoxWithEmptyKitTrays}
    doc: The LargeBoxWithEmptyKitTrays largeboxwithemptykittrays is not empty.

  partstray-not-empty:
    params: {partstray: PartsTray}
    doc: The PartsTray partstray is not empty.

  endeffector-type-kittray:
    params: {endeffector: EndEffector, kittray: KitTray}
    doc: The EndEffector endeffector is capable of holding the KitTray kittray.

  endeffector-type-kit:
    params: {endeffector: EndEffector, kit: Kit}
    doc: The EndEffector endeffector is capable of holding the Kit kit.

  endeffector-type-part:
    params: {endeffector: EndEffector, part: Part}
    doc: The EndEffector endeffector is capable of holding the Part part.

  endeffectorholder-holds-endeffector:
    params: {endeffectorholder: EndEffectorHolder, endeffector: EndEffector}
    doc: The EndEffectorHolder endeffectorholder is holding the EndEffector endeffector.

  endeffectorholder-empty:
    params: {endeffectorholder: EndEffectorHolder}
    doc: 'The EndEffectorHolder endeffectorholder is empty: it does not hold an end effector.'

  endeffectorholder-location:
    params:
      endeffectorholder: EndEffectorHolder
      endeffectorchangingstation: EndEffectorChangingStation
    doc: The EndEffectorHolder endeffectorholder is in the EndEffectorChangingStation
      endeffectorchangingstation.

  endeffectorchangingstation-contains-endeffectorholder:
    params:
      endeffectorchangingstation: EndEffectorChangingStation
      endeffectorholder: EndEffectorHolder
    doc: The EndEffectorChangingStation endeffectorchangingstation contains the EndEffectorHolder
      endeffectorholder.

  found-part:
    params: {part: Part, partstray: PartsTray}
    doc: The Part part has been found in the PartsTray partstray.

  part-not-searched:
    doc: No part has been searched for yet since the last put-part. This flag makes the planner call
      look-for-part right before take-part; without it look-for-part is called several times at the
      beginning of the plan.

  origin-part:
    params: {part: Part, partstray: PartsTray}
    doc: The Part part comes from the PartsTray partstray.

functions:
  quantity-partstray:
    params: {partstray: PartsTray}
    doc: The quantity of parts in the PartsTray partstray (set in the init section of the problem).

  quantity-kit:
    params: {kit: Kit, partstray: PartsTray}
    doc: The quantity of parts from the PartsTray partstray that are in the Kit kit.

  capacity-kit:
    params: {kit: Kit, partstray: PartsTray}
    doc: 'The capacity of the Kit kit for parts from the PartsTray partstray: the kit is complete
      for that tray when quantity-kit equals it.'

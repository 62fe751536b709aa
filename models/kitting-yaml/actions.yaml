# The 10 actions of NIST's kitting domain (PDDLplans/domain-fluents.pddl, 2013) with NIST's exact preconditions and effects, the CRCL commands a robot executes for each, and the FMEA of put-part from Intention/ontology/soap.owl.

actions:
  take-kittray:
    params:
      robot: Robot
      kittray: KitTray
      largeboxwithemptykittrays: LargeBoxWithEmptyKitTrays
      endeffector: EndEffector
      worktable: WorkTable
    doc: The Robot robot, equipped with the EndEffector endeffector, takes the KitTray kittray from
      the LargeBoxWithEmptyKitTrays largeboxwithemptykittrays (the WorkTable worktable must be empty
      to receive it).
    requires:
      - robot-empty(robot)
      - lbwekt-not-empty(largeboxwithemptykittrays)
      - robot-with-endeffector(robot, endeffector)
      - kittray-location-lbwekt(kittray, largeboxwithemptykittrays)
      - endeffector-location-robot(endeffector, robot)
      - worktable-empty(worktable)
      - endeffector-type-kittray(endeffector, kittray)
    effects:
      - robot-holds-kittray(robot, kittray)
      - kittray-location-robot(kittray, robot)
      - not robot-empty(robot)
      - not kittray-location-lbwekt(kittray, largeboxwithemptykittrays)
    robot commands:
      - Message("take kit tray")
      - 'MoveTo(to: above(pose(kittray), 1.0), straight: false)'  # clear the walls of the large box (0.8 m high)
      - 'Dwell(seconds: 0.05)'
      - 'MoveTo(to: pose(kittray), straight: true)'
      - 'SetEndEffector(setting: 1.0)'  # suction on: CRCL's Setting 1 powers a two-state end effector, and the cell's end effectors are vacuum cups
      - 'Dwell(seconds: 0.1)'  # time for the cup to seal before the lift
      - 'MoveTo(to: above(pose(kittray), 1.0), straight: true)'

  put-kittray:
    params: {robot: Robot, kittray: KitTray, worktable: WorkTable}
    doc: The Robot robot puts the KitTray kittray on the WorkTable worktable.
    requires:
      - kittray-location-robot(kittray, robot)
      - robot-holds-kittray(robot, kittray)
      - worktable-empty(worktable)
    effects:
      - not kittray-location-robot(kittray, robot)
      - not robot-holds-kittray(robot, kittray)
      - not worktable-empty(worktable)
      - kittray-location-worktable(kittray, worktable)
      - robot-empty(robot)
      - on-worktable-kittray(worktable, kittray)
    robot commands:
      - Message("put kit tray")
      - 'MoveTo(to: above(pose(worktable), 0.8), straight: false)'
      - 'Dwell(seconds: 0.05)'
      - 'MoveTo(to: above(pose(worktable), 0.5), straight: true)'  # the table top: NIST's work table is 0.5 m high
      - 'SetEndEffector(setting: 0.0)'  # suction off: release
      - 'MoveTo(to: above(pose(worktable), 0.8), straight: true)'

  take-kit:
    params: {robot: Robot, kit: Kit, worktable: WorkTable, endeffector: EndEffector}
    doc: The Robot robot, equipped with the EndEffector endeffector, takes the Kit kit from the
      WorkTable worktable.
    requires:
      - kit-location-worktable(kit, worktable)
      - robot-empty(robot)
      - on-worktable-kit(worktable, kit)
      - robot-with-endeffector(robot, endeffector)
      - endeffector-type-kit(endeffector, kit)
    effects:
      - kit-location-robot(kit, robot)
      - robot-holds-kit(robot, kit)
      - worktable-empty(worktable)
      - not kit-location-worktable(kit, worktable)
      - not robot-empty(robot)
      - not on-worktable-kit(worktable, kit)
    robot commands:
      - Message("take kit")
      - 'MoveTo(to: above(pose(kit), 0.3), straight: false)'
      - 'Dwell(seconds: 0.05)'
      - 'MoveTo(to: pose(kit), straight: true)'
      - 'SetEndEffector(setting: 1.0)'  # suction on: CRCL's Setting 1 powers a two-state end effector, and the cell's end effectors are vacuum cups
      - 'Dwell(seconds: 0.1)'  # time for the cup to seal before the lift
      - 'MoveTo(to: above(pose(kit), 0.3), straight: true)'

  put-kit:
    params: {robot: Robot, kit: Kit, largeboxwithkits: LargeBoxWithKits}
    doc: The Robot robot puts the Kit kit in the LargeBoxWithKits largeboxwithkits.
    requires:
      - kit-location-robot(kit, robot)
      - robot-holds-kit(robot, kit)
      - lbwk-not-full(largeboxwithkits)
    effects:
      - kit-location-lbwk(kit, largeboxwithkits)
      - robot-empty(robot)
      - not kit-location-robot(kit, robot)
      - not robot-holds-kit(robot, kit)
    robot commands:
      - Message("put kit")
      - 'MoveTo(to: above(pose(largeboxwithkits), 1.0), straight: false)'  # clear the walls of the large box (0.8 m high)
      - 'Dwell(seconds: 0.05)'
      - 'MoveTo(to: pose(largeboxwithkits), straight: true)'
      - 'SetEndEffector(setting: 0.0)'  # suction off: release
      - 'MoveTo(to: above(pose(largeboxwithkits), 1.0), straight: true)'

  look-for-part:
    params:
      robot: Robot
      part: Part
      partstray: PartsTray
      kit: Kit
      worktable: WorkTable
      endeffector: EndEffector
    doc: 'The Robot robot looks for the Part part in the PartsTray partstray, for the Kit kit on the
      WorkTable worktable. No motion: the sensor system locates the part.'
    requires:
      - endeffector-location-robot(endeffector, robot)
      - robot-empty(robot)
      - robot-with-endeffector(robot, endeffector)
      - on-worktable-kit(worktable, kit)
      - part-not-searched()
      - part-location-partstray(part, partstray)
      - kit-location-worktable(kit, worktable)
      - endeffector-type-part(endeffector, part)
      - partstray-not-empty(partstray)
    effects:
      - not part-not-searched()
      - found-part(part, partstray)
    robot commands:
      - Message("look for part")
      - 'Dwell(seconds: 0.5)'  # time for the sensor system to report the part's pose

  take-part:
    params:
      robot: Robot
      part: Part
      partstray: PartsTray
      endeffector: EndEffector
      worktable: WorkTable
      kit: Kit
    doc: The Robot robot, equipped with the EndEffector endeffector, takes the Part part from the
      PartsTray partstray.
    requires:
      - part-location-partstray(part, partstray)
      - endeffector-location-robot(endeffector, robot)
      - robot-empty(robot)
      - robot-with-endeffector(robot, endeffector)
      - on-worktable-kit(worktable, kit)
      - kit-location-worktable(kit, worktable)
      - endeffector-type-part(endeffector, part)
      - found-part(part, partstray)
      - partstray-not-empty(partstray)
    effects:
      - part-location-robot(part, robot)
      - robot-holds-part(robot, part)
      - not part-location-partstray(part, partstray)
      - decrease quantity-partstray(partstray) by 1
      - not robot-empty(robot)
    robot commands:
      - Message("take part")
      - 'MoveTo(to: above(pose(part), 0.25), straight: false)'
      - 'Dwell(seconds: 0.05)'
      - 'SetTransSpeed(fraction: 0.25)'
      - 'MoveTo(to: pose(part), straight: true)'
      - 'SetEndEffector(setting: 1.0)'  # suction on: CRCL's Setting 1 powers a two-state end effector, and the cell's end effectors are vacuum cups
      - 'Dwell(seconds: 0.1)'  # time for the cup to seal before the lift
      - 'MoveTo(to: above(pose(part), 0.25), straight: true)'
      - 'SetTransSpeed(fraction: 1.0)'

  put-part:
    params: {robot: Robot, part: Part, kit: Kit, worktable: WorkTable, partstray: PartsTray}
    doc: The Robot robot puts the Part part, which comes from the PartsTray partstray, in the Kit
      kit on the WorkTable worktable.
    requires:
      - part-location-robot(part, robot)
      - robot-holds-part(robot, part)
      - on-worktable-kit(worktable, kit)
      - origin-part(part, partstray)
      - quantity-kit(kit, partstray) < capacity-kit(kit, partstray)
      - kit-location-worktable(kit, worktable)
    effects:
      - not part-location-robot(part, robot)
      - not robot-holds-part(robot, part)
      - part-not-searched()
      - not found-part(part, partstray)
      - part-location-kit(part, kit)
      - increase quantity-kit(kit, partstray) by 1
      - robot-empty(robot)
    robot commands:
      - Message("put part")
      - 'MoveTo(to: above(slot(kit, part), 0.25), straight: false)'
      - 'Dwell(seconds: 0.05)'
      - 'SetTransSpeed(fraction: 0.25)'
      - 'MoveTo(to: slot(kit, part), straight: true)'
      - 'Dwell(seconds: 0.05)'
      - 'SetEndEffector(setting: 0.0)'  # suction off: release
      - 'MoveTo(to: above(slot(kit, part), 0.25), straight: true)'
      - 'SetTransSpeed(fraction: 1.0)'
    failures:
      - failure: The part falls off of the end effector when the robot puts the part in the kit  # soap.owl failure_mode_1
        occurrence: 60%
        causes:
          - Due to end effector hardware issues
        effects:
          - {effect: Downtime in the workstation, severity: 9}
          - {effect: Part that fell off the end effector is damaged, severity: 6}  # soap.owl says 6; the paper's Table 2 says 5: soap.owl wins
        detected by: [not part-location-robot, not robot-holds-part]  # soap.owl hasFailureMode_Predicate part-location-robot, robot-holds-part: the literals that stop holding before the release when the part falls off
        contingency: replan
      - failure: The part stays in the end effector when the robot opens the end effector  # soap.owl failure_mode_2 (its description is stored as hasFailureEffect_Description)
        occurrence: 10%
        causes:
          - Due to end effector hardware issues
          - Wrong or non inexistant canonical command passed to the robot
        effects:
          - {effect: Downtime in the workstation, severity: 9}
        detected by: [not robot-empty, part-location-robot, robot-holds-part]  # soap.owl hasFailureMode_Predicate robot-empty and negative assertions on part-location-robot, robot-holds-part: the expected effects that do not hold when the part stays
        contingency: replan

  attach-endeffector:
    params:
      robot: Robot
      endeffector: EndEffector
      endeffectorholder: EndEffectorHolder
      endeffectorchangingstation: EndEffectorChangingStation
    doc: The Robot robot attaches the EndEffector endeffector, which sits in the EndEffectorHolder
      endeffectorholder of the EndEffectorChangingStation endeffectorchangingstation.
    requires:
      - endeffector-location-endeffectorholder(endeffector, endeffectorholder)
      - robot-with-no-endeffector(robot)
      - endeffectorholder-holds-endeffector(endeffectorholder, endeffector)
      - endeffectorholder-location(endeffectorholder, endeffectorchangingstation)
      - endeffectorchangingstation-contains-endeffectorholder(endeffectorchangingstation, endeffectorholder)
    effects:
      - robot-empty(robot)
      - endeffector-location-robot(endeffector, robot)
      - robot-with-endeffector(robot, endeffector)
      - not endeffector-location-endeffectorholder(endeffector, endeffectorholder)
      - not endeffectorholder-holds-endeffector(endeffectorholder, endeffector)
      - not robot-with-no-endeffector(robot)
      - endeffectorholder-empty(endeffectorholder)
    robot commands:
      - Message("attach end effector")
      - OpenToolChanger()
      - 'MoveTo(to: above(pose(endeffectorholder), 0.25), straight: false)'
      - 'Dwell(seconds: 0.05)'
      - 'MoveTo(to: pose(endeffectorholder), straight: true)'
      - CloseToolChanger()
      - 'Dwell(seconds: 0.5)'
      - 'MoveTo(to: above(pose(endeffectorholder), 0.25), straight: true)'

  remove-endeffector:
    params:
      robot: Robot
      endeffector: EndEffector
      endeffectorholder: EndEffectorHolder
      endeffectorchangingstation: EndEffectorChangingStation
    doc: The Robot robot removes the EndEffector endeffector and leaves it in the empty
      EndEffectorHolder endeffectorholder of the EndEffectorChangingStation
      endeffectorchangingstation.
    requires:
      - endeffector-location-robot(endeffector, robot)
      - robot-with-endeffector(robot, endeffector)
      - robot-empty(robot)
      - endeffectorholder-location(endeffectorholder, endeffectorchangingstation)
      - endeffectorchangingstation-contains-endeffectorholder(endeffectorchangingstation, endeffectorholder)
      - endeffectorholder-empty(endeffectorholder)
    effects:
      - not endeffector-location-robot(endeffector, robot)
      - not robot-with-endeffector(robot, endeffector)
      - endeffector-location-endeffectorholder(endeffector, endeffectorholder)
      - endeffectorholder-holds-endeffector(endeffectorholder, endeffector)
      - robot-with-no-endeffector(robot)
      - not endeffectorholder-empty(endeffectorholder)
    robot commands:
      - Message("remove end effector")
      - 'MoveTo(to: above(pose(endeffectorholder), 0.25), straight: false)'
      - 'Dwell(seconds: 0.05)'
      - 'MoveTo(to: pose(endeffectorholder), straight: true)'
      - OpenToolChanger()
      - 'Dwell(seconds: 0.5)'
      - 'MoveTo(to: above(pose(endeffectorholder), 0.25), straight: true)'

  create-kit:
    params: {kit: Kit, kittray: KitTray, worktable: WorkTable}
    doc: 'The KitTray kittray on the WorkTable worktable becomes the (empty) Kit kit. No motion: a
      change of the kitting system''s knowledge.'
    requires:
      - on-worktable-kittray(worktable, kittray)
    effects:
      - not on-worktable-kittray(worktable, kittray)
      - on-worktable-kit(worktable, kit)
      - kit-location-worktable(kit, worktable)
    robot commands:
      - Message("create kit")

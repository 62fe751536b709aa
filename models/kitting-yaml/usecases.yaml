# Use cases of the kitting work cell: what the robot is asked to do in the scenarios.

usecases:
  build-kit:
    title: Build a kit
    doc: The robot picks an empty kit tray from the box of empty kit trays, puts it on the work
      table, fills it with the parts of the kit design taken from the parts trays, and stores the
      finished kit in the box of finished kits. Each scenario builds one kit; its PDDL goal is that
      every quantity-kit equals its capacity-kit and that the kit is in the finished kit receiver.
    actors: [Robot, Kitting plan execution system]
    scenarios: [a2b1c1, a2b2c1, a2b3c3d1e1, a2b3c5, a4b3c2d1, a4b3c3, a4b4c2]
    steps:
      - Attach the tray gripper at the end effector changing station (attach-endeffector)
      - Take an empty kit tray from the large box with empty kit trays (take-kittray)
      - Put the kit tray on the empty work table (put-kittray)
      - The kit tray on the work table becomes the kit (create-kit)
      - Exchange the tray gripper for the part gripper (remove-endeffector, attach-endeffector)
      - 'For each slot of the kit design: look for a part of the slot''s type in its parts tray
        (look-for-part), take it (take-part) and put it in the kit (put-part)'
      - Exchange the part gripper for the tray gripper (remove-endeffector, attach-endeffector)
      - Take the finished kit from the work table (take-kit)
      - Put the kit in the large box with kits (put-kit)

  change-end-effector:
    title: Change the end effector
    doc: 'The robot exchanges its end effector at the end effector changing station, so that it
      holds the gripper that can handle the next object: the tray gripper for kit trays and kits,
      the part gripper for parts. Each of NIST''s seven kit building plans attaches an end effector
      three times (tray gripper, part gripper, tray gripper) and removes one twice.'
    actors: [Robot]
    scenarios: [a2b1c1, a2b2c1, a2b3c3d1e1, a2b3c5, a4b3c2d1, a4b3c3, a4b4c2]
    steps:
      - If an end effector is attached, leave it in its empty holder at the changing station
        (remove-endeffector)
      - Attach the end effector that can handle the next object, from its holder
        (attach-endeffector)

  recover-from-failure:
    title: Recover from a failed action
    doc: An action does not have its intended effect, for example the part falls off of the end
      effector or stays in it during put-part (NIST's FMEA in Intention/ontology/soap.owl). The
      failure is detected by comparing the predicates computed from the sensed world with the
      expected effects; the planner then replans from the observed state.
    actors: [Robot, Kitting plan execution system]
    scenarios: [a2b1c1, a2b2c1, a2b3c3d1e1, a2b3c5, a4b3c2d1, a4b3c3, a4b4c2]
    steps:
      - Execute the robot commands of the action
      - Compute the predicates that detect the action's failure modes from the sensed world
      - If a failure mode is detected, record its cause and effects and replan from the observed
        state

# Scenario a2b1c1: NIST PDDLplans/a2b1c1/problem-fluents-a2b1c1.pddl; world from NIST's xml2owl/data/kittingInstancesInit1.xml.

scenarios:
  a2b1c1:
    doc: 'Build the kit a2b1c1: 2 parts A, 1 part B, 1 part C, then store it in the finished kit
      receiver.'
    objects:
      robot_1: Robot
      changing_station_1: EndEffectorChangingStation
      kit_tray_1: KitTray
      kit_a2b1c1: Kit
      empty_kit_tray_supply: LargeBoxWithEmptyKitTrays
      finished_kit_receiver: LargeBoxWithKits
      work_table_1: WorkTable
      part_a_tray, part_b_tray, part_c_tray: PartsTray
      part_a_4, part_a_2, part_a_3, part_a_1, part_b_1, part_b_2, part_b_3, part_b_4, part_c_1, part_c_2, part_c_3, part_c_4: Part
      part_gripper, tray_gripper: EndEffector
      part_gripper_holder, tray_gripper_holder: EndEffectorHolder
    init:
      - endeffectorholder-location(tray_gripper_holder, changing_station_1)
      - endeffectorholder-location(part_gripper_holder, changing_station_1)
      - endeffectorchangingstation-contains-endeffectorholder(changing_station_1, tray_gripper_holder)
      - endeffectorchangingstation-contains-endeffectorholder(changing_station_1, part_gripper_holder)
      - robot-with-no-endeffector(robot_1)
      - part-not-searched()
      - lbwekt-not-empty(empty_kit_tray_supply)
      - lbwk-not-full(finished_kit_receiver)
      - partstray-not-empty(part_a_tray)
      - partstray-not-empty(part_b_tray)
      - partstray-not-empty(part_c_tray)
      - endeffector-location-endeffectorholder(part_gripper, part_gripper_holder)
      - endeffector-location-endeffectorholder(tray_gripper, tray_gripper_holder)
      - endeffectorholder-holds-endeffector(part_gripper_holder, part_gripper)
      - endeffectorholder-holds-endeffector(tray_gripper_holder, tray_gripper)
      - worktable-empty(work_table_1)
      - kittray-location-lbwekt(kit_tray_1, empty_kit_tray_supply)
      - part-location-partstray(part_a_2, part_a_tray)
      - part-location-partstray(part_a_3, part_a_tray)
      - part-location-partstray(part_a_4, part_a_tray)
      - part-location-partstray(part_a_1, part_a_tray)
      - part-location-partstray(part_b_1, part_b_tray)
      - part-location-partstray(part_b_2, part_b_tray)
      - part-location-partstray(part_b_3, part_b_tray)
      - part-location-partstray(part_b_4, part_b_tray)
      - part-location-partstray(part_c_1, part_c_tray)
      - part-location-partstray(part_c_2, part_c_tray)
      - part-location-partstray(part_c_3, part_c_tray)
      - part-location-partstray(part_c_4, part_c_tray)
      - endeffector-type-part(part_gripper, part_a_1)
      - endeffector-type-part(part_gripper, part_a_2)
      - endeffector-type-part(part_gripper, part_a_3)
      - endeffector-type-part(part_gripper, part_a_4)
      - endeffector-type-part(part_gripper, part_b_1)
      - endeffector-type-part(part_gripper, part_b_2)
      - endeffector-type-part(part_gripper, part_b_3)
      - endeffector-type-part(part_gripper, part_b_4)
      - endeffector-type-part(part_gripper, part_c_1)
      - endeffector-type-part(part_gripper, part_c_2)
      - endeffector-type-part(part_gripper, part_c_3)
      - endeffector-type-part(part_gripper, part_c_4)
      - endeffector-type-kittray(tray_gripper, kit_tray_1)
      - endeffector-type-kit(tray_gripper, kit_a2b1c1)
      - capacity-kit(kit_a2b1c1, part_a_tray) = 2
      - capacity-kit(kit_a2b1c1, part_b_tray) = 1
      - capacity-kit(kit_a2b1c1, part_c_tray) = 1
      - quantity-kit(kit_a2b1c1, part_a_tray) = 0
      - quantity-kit(kit_a2b1c1, part_b_tray) = 0
      - quantity-kit(kit_a2b1c1, part_c_tray) = 0
      - quantity-partstray(part_a_tray) = 4
      - quantity-partstray(part_b_tray) = 4
      - quantity-partstray(part_c_tray) = 4
      - origin-part(part_a_2, part_a_tray)
      - origin-part(part_a_3, part_a_tray)
      - origin-part(part_a_4, part_a_tray)
      - origin-part(part_a_1, part_a_tray)
      - origin-part(part_b_1, part_b_tray)
      - origin-part(part_b_2, part_b_tray)
      - origin-part(part_b_3, part_b_tray)
      - origin-part(part_b_4, part_b_tray)
      - origin-part(part_c_1, part_c_tray)
      - origin-part(part_c_2, part_c_tray)
      - origin-part(part_c_3, part_c_tray)
      - origin-part(part_c_4, part_c_tray)
    goal:
      - quantity-kit(kit_a2b1c1, part_a_tray) = capacity-kit(kit_a2b1c1, part_a_tray)
      - quantity-kit(kit_a2b1c1, part_b_tray) = capacity-kit(kit_a2b1c1, part_b_tray)
      - quantity-kit(kit_a2b1c1, part_c_tray) = capacity-kit(kit_a2b1c1, part_c_tray)
      - kit-location-lbwk(kit_a2b1c1, finished_kit_receiver)
    world:
      kitting_workstation_1:  # NIST's kittingInstancesInit1.xml with kdsl's changes marked; no instance for kit_a2b1c1, which exists only from create-kit on
        class: KittingWorkstation
        PrimaryLocation:
          class: RelativeLocationIn
          name: relative_location_in_1
          RefObjectName: kitting_workstation_1
          Description: "The  KittingWorkstation is in kitting_workstation_1"
        AngleUnit: degree
        ChangingStation:
          class: EndEffectorChangingStation
          name: changing_station_1
          PrimaryLocation:
            class: PoseOnlyLocation
            name: changing_station_pose
            RefObjectName: kitting_workstation_1
            Point: {class: Point, name: changing_station_point, X: 8.5, Y: 1, Z: 0}
            XAxis: {class: Vector, name: changing_station_x_axis, I: 1, J: 0, K: 0}
            ZAxis: {class: Vector, name: changing_station_z_axis, I: 0, J: 0, K: 1}
          Base:
            class: MechanicalComponent
            name: changing_station_base
            PrimaryLocation:
              class: PoseOnlyLocation
              name: changing_station_base_pose
              RefObjectName: changing_station_1
              Point: {class: Point, name: changing_station_base_point, X: 0, Y: 0, Z: 0}
              XAxis: {class: Vector, name: changing_station_base_x_axis, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: changing_station_base_z_axis, I: 0, J: 0, K: 1}
            InternalShape:
              class: BoxyShape
              name: shape_changing_station_base
              Description: "Shape of base of changing station"
              Length: 0.42
              Width: 0.1
              Height: 0.5
              HasTop: true
          EndEffectorHolder:
            - class: EndEffectorHolder
              name: part_gripper_holder
              PrimaryLocation:
                class: PoseOnlyLocation
                name: part_gripper_holder_pose
                RefObjectName: changing_station_1
                Point: {class: Point, name: part_gripper_holder_point, X: 0.25, Y: 0, Z: 0.49991}
                XAxis: {class: Vector, name: part_gripper_holder_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: part_gripper_holder_z_axis, I: 0, J: 0, K: 1}
              InternalShape:
                class: BoxyShape
                name: shape_gripper_holder_1
                Description: "Shape of gripper holder 1"
                Length: 0.08
                Width: 0.08
                Height: 0.001
                HasTop: true
              EndEffector:
                class: VacuumEffectorSingleCup
                name: part_gripper
                PrimaryLocation:
                  class: PoseOnlyLocation
                  name: part_gripper_pose
                  RefObjectName: part_gripper_holder
                  Point: {class: Point, name: part_gripper_point, X: 0, Y: 0, Z: 0}
                  XAxis: {class: Vector, name: part_gripper_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_gripper_z_axis, I: 0, J: 0, K: -1}
                Description: "small single cup vacuum effector"
                Weight: 0.01
                MaximumLoadWeight: 0.4
                CupDiameter: 0.04
                Length: 0.025
            - class: EndEffectorHolder
              name: tray_gripper_holder
              PrimaryLocation:
                class: PoseOnlyLocation
                name: tray_gripper_holder_pose
                RefObjectName: changing_station_1
                Point: {class: Point, name: tray_gripper_holder_point, X: -0.25, Y: 0, Z: 0.49991}
                XAxis: {class: Vector, name: tray_gripper_holder_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: tray_gripper_holder_z_axis, I: 0, J: 0, K: 1}
              InternalShape:
                class: BoxyShape
                name: shape_gripper_holder_2
                Description: "Shape of gripper holder 2"
                Length: 0.08
                Width: 0.08
                Height: 0.001
                HasTop: true
              EndEffector:  # kdsl: NIST's kittingInstancesInit1.xml has tray_gripper on robot_1 (robot_1.EndEffector); moved here as the PDDL init says (robot-with-no-endeffector robot_1), posed like part_gripper
                class: VacuumEffectorSingleCup
                name: tray_gripper
                PrimaryLocation:
                  class: PoseOnlyLocation
                  name: tray_gripper_pose
                  RefObjectName: tray_gripper_holder
                  Point: {class: Point, name: tray_gripper_point, X: 0, Y: 0, Z: 0}
                  XAxis: {class: Vector, name: tray_gripper_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: tray_gripper_z_axis, I: 0, J: 0, K: -1}
                Description: "large single cup vacuum effector"
                Weight: 0.04
                MaximumLoadWeight: 0.5
                CupDiameter: 0.08
                Length: 0.1
        KitDesign:
          class: KitDesign
          name: kit_design_a2b1c1
          KitTraySkuName: stock_keeping_unit_kit_tray
          PartRefAndPose:
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a2b1c1_a_1
              SkuName: stock_keeping_unit_part_a
              Point: {class: Point, name: point_kit_a2b1c1_a_1, X: -0.14, Y: 0.07, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a2b1c1_a_1, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a2b1c1_a_1, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a2b1c1_a_2
              SkuName: stock_keeping_unit_part_a
              Point: {class: Point, name: point_kit_a2b1c1_a_2, X: -0.14, Y: -0.07, Z: 0.0001}
              XAxis: {class: Vector, name: x_axis_kit_a2b1c1_a_2, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a2b1c1_a_2, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a2b1c1_b_1
              SkuName: stock_keeping_unit_part_b
              Point: {class: Point, name: point_kit_a2b1c1_b_1, X: 0.14, Y: -0.07, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a2b1c1_b_1, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a2b1c1_b_1, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a2b1c1_c_1
              SkuName: stock_keeping_unit_part_c
              Point: {class: Point, name: point_kit_a2b1c1_c_1, X: 0.14, Y: 0.07, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a2b1c1_c_1, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a2b1c1_c_1, I: 0, J: 0, K: 1}
        LengthUnit: meter
        Object:
          - class: LargeBoxWithEmptyKitTrays
            name: empty_kit_tray_supply
            PrimaryLocation:
              class: PoseOnlyLocation
              name: empty_kit_tray_supply_pose
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: empty_kit_tray_supply_point, X: 1.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: empty_kit_tray_supply_x_axis, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: empty_kit_tray_supply_z_axis, I: 0, J: 0, K: 1}
            LargeContainer:
              class: LargeContainer
              name: empty_kit_tray_box
              PrimaryLocation:
                class: PoseOnlyLocation
                name: empty_kit_tray_box_pose
                RefObjectName: empty_kit_tray_supply
                Point: {class: Point, name: empty_kit_tray_box_point, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: empty_kit_tray_box_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: empty_kit_tray_box_z_axis, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_kit_box
              SerialNumber: "4"
            KitTray:
              class: KitTray
              name: kit_tray_1
              PrimaryLocation:
                class: PoseOnlyLocation
                name: kit_tray_1_pose
                RefObjectName: empty_kit_tray_supply
                Point: {class: Point, name: kit_tray_1_point, X: 0, Y: 0, Z: 0.0001}
                XAxis: {class: Vector, name: kit_tray_1_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: kit_tray_1_z_axis, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_kit_tray
              SerialNumber: "1"
          - class: LargeBoxWithKits
            name: finished_kit_receiver
            PrimaryLocation:
              class: PoseOnlyLocation
              name: finished_kit_receiver_pose
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: finished_kit_receiver_point, X: 2.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: finished_kit_receiver_x_axis, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: finished_kit_receiver_z_axis, I: 0, J: 0, K: 1}
            LargeContainer:
              class: LargeContainer
              name: finished_kit_box
              PrimaryLocation:
                class: PoseOnlyLocation
                name: finished_kit_box_pose
                RefObjectName: finished_kit_receiver
                Point: {class: Point, name: finished_kit_box_point, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: finished_kit_box_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: finished_kit_box_z_axis, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_kit_box
              SerialNumber: "5"
            KitDesignName: kit_design_a2b1c1
            Capacity: 12
          - class: PartsTrayWithParts
            name: part_a_supply
            PrimaryLocation:
              class: PoseOnlyLocation
              name: part_a_supply_pose
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: part_a_supply_point, X: 5.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: part_a_supply_x_axis, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: part_a_supply_z_axis, I: 0, J: 0, K: 1}
            PartsTray:
              class: PartsTray
              name: part_a_tray
              PrimaryLocation:
                class: PoseOnlyLocation
                name: part_a_tray_pose
                RefObjectName: part_a_supply
                Point: {class: Point, name: part_a_tray_point, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: part_a_tray_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: part_a_tray_z_axis, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_parts_tray
              SerialNumber: "6"
            Part:
              - class: Part
                name: part_a_1
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_1_pose
                  RefObjectName: part_a_supply
                  Point: {class: Point, name: part_a_1_point, X: 0.159, Y: 0.1, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_1_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_1_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a
                SerialNumber: "a1"
              - class: Part
                name: part_a_2
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_2_pose
                  RefObjectName: part_a_supply
                  Point: {class: Point, name: part_a_2_point, X: 0.159, Y: -0.1, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_2_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_2_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a
                SerialNumber: "a2"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_a_3
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_3_pose
                  RefObjectName: part_a_supply
                  Point: {class: Point, name: part_a_3_point, X: -0.159, Y: 0.1, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_3_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_3_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a
                SerialNumber: "a3"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_a_4
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_4_pose
                  RefObjectName: part_a_supply
                  Point: {class: Point, name: part_a_4_point, X: -0.159, Y: -0.1, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_4_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_4_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a
                SerialNumber: "a4"
          - class: PartsTrayWithParts
            name: part_b_supply
            PrimaryLocation:
              class: PoseOnlyLocation
              name: part_b_supply_pose
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: part_b_supply_point, X: 6.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: part_b_supply_x_axis, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: part_b_supply_z_axis, I: 0, J: 0, K: 1}
            PartsTray:
              class: PartsTray
              name: part_b_tray
              PrimaryLocation:
                class: PoseOnlyLocation
                name: part_b_tray_pose
                RefObjectName: part_b_supply
                Point: {class: Point, name: part_b_tray_point, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: part_b_tray_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: part_b_tray_z_axis, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_parts_tray
              SerialNumber: "7"
            Part:
              - class: Part
                name: part_b_1
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_1_pose
                  RefObjectName: part_b_supply
                  Point: {class: Point, name: part_b_1_point, X: -0.08, Y: 0, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_1_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_1_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b
                SerialNumber: "b1"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_b_2
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_2_pose
                  RefObjectName: part_b_supply
                  Point: {class: Point, name: part_b_2_point, X: 0.08, Y: 0, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_2_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_2_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b
                SerialNumber: "b2"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_b_3
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_3_pose
                  RefObjectName: part_b_supply
                  Point: {class: Point, name: part_b_3_point, X: -0.22, Y: 0, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_3_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_3_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b
                SerialNumber: "b3"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_b_4
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_4_pose
                  RefObjectName: part_b_supply
                  Point: {class: Point, name: part_b_4_point, X: 0.22, Y: 0, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_4_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_4_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b
                SerialNumber: "b4"
          - class: PartsTrayWithParts
            name: part_c_supply
            PrimaryLocation:
              class: PoseOnlyLocation
              name: part_c_supply_pose
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: part_c_supply_point, X: 7.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: part_c_supply_x_axis, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: part_c_supply_z_axis, I: 0, J: 0, K: 1}
            PartsTray:
              class: PartsTray
              name: part_c_tray
              PrimaryLocation:
                class: PoseOnlyLocation
                name: part_c_tray_pose
                RefObjectName: part_c_supply
                Point: {class: Point, name: part_c_tray_point, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: part_c_tray_x_axis, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: part_c_tray_z_axis, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_parts_tray
              SerialNumber: "8"
            Part:
              - class: Part
                name: part_c_1
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_c_1_pose
                  RefObjectName: part_c_supply
                  Point: {class: Point, name: part_c_1_point, X: 0.11, Y: 0.02, Z: 0.0001}
                  XAxis: {class: Vector, name: part_c_1_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_c_1_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_c
                SerialNumber: "c1"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_c_2
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_c_2_pose
                  RefObjectName: part_c_supply
                  Point: {class: Point, name: part_c_2_point, X: -0.07, Y: 0.02, Z: 0.0001}
                  XAxis: {class: Vector, name: part_c_2_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_c_2_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_c
                SerialNumber: "c2"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_c_3
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_c_3_pose
                  RefObjectName: part_c_supply
                  Point: {class: Point, name: part_c_3_point, X: 0.11, Y: -0.08, Z: 0.0001}
                  XAxis: {class: Vector, name: part_c_3_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_c_3_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_c
                SerialNumber: "c3"
              - class: Part  # kdsl: not in NIST's kittingInstancesInit1.xml (the PDDL problem has 4 parts per tray); pose is kdsl's
                name: part_c_4
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_c_4_pose
                  RefObjectName: part_c_supply
                  Point: {class: Point, name: part_c_4_point, X: -0.07, Y: -0.08, Z: 0.0001}
                  XAxis: {class: Vector, name: part_c_4_x_axis, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_c_4_z_axis, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_c
                SerialNumber: "c4"
          - class: WorkTable
            name: work_table_1
            PrimaryLocation:
              class: PoseOnlyLocation
              name: work_table_pose
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: work_table_point, X: 4, Y: 1, Z: 0}
              XAxis: {class: Vector, name: work_table_x_axis, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: work_table_z_axis, I: 0, J: 0, K: 1}
            InternalShape:
              class: BoxyShape
              name: shape_work_table
              Description: "Shape of the work table"
              Length: 1.6
              Width: 0.8
              Height: 0.5
              HasTop: true
        Robot:
          class: Robot
          name: robot_1
          PrimaryLocation:
            class: PoseOnlyLocation
            name: robot_pose
            RefObjectName: kitting_workstation_1
            Point: {class: Point, name: robot_point, X: 0.25, Y: 0, Z: 2}
            XAxis: {class: Vector, name: robot_x_axis, I: 1, J: 0, K: 0}
            ZAxis: {class: Vector, name: robot_z_axis, I: 0, J: 0, K: -1}
          Description: "this is the robot"
          MaximumLoadWeight: 7
          WorkVolume:
            class: BoxVolume
            name: box_volume_1
            MaximumPoint: {class: Point, name: point_max, X: 1, Y: 1, Z: 2}
            MinimumPoint: {class: Point, name: point_min, X: -1, Y: -1, Z: 0}
        Sku:
          - class: StockKeepingUnit
            name: stock_keeping_unit_part_a
            Description: "SKU for Part A"
            Shape:
              class: BoxyShape
              name: shape_part_a
              Description: "Shape of PartA"
              Length: 0.1
              Width: 0.08
              Height: 0.15
              HasTop: true
            Weight: 0.18
            EndEffectorName: [part_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_part_b
            Description: "SKU for Part B"
            Shape:
              class: BoxyShape
              name: shape_part_b
              Description: "Shape of PartB"
              Length: 0.12
              Width: 0.08
              Height: 0.15
              HasTop: true
            Weight: 0.18
            EndEffectorName: [part_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_part_c
            Description: "SKU for Part C"
            Shape:
              class: BoxyShape
              name: shape_part_c
              Description: "Shape of PartC"
              Length: 0.15
              Width: 0.08
              Height: 0.15
              HasTop: true
            Weight: 0.18
            EndEffectorName: [part_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_kit_tray
            Description: "SKU for KitTrays"
            Shape:
              class: BoxyShape
              name: shape_kit_tray
              Description: "Shape of KitTrays"
              Length: 0.5
              Width: 0.3
              Height: 0.15
              HasTop: false
            Weight: 0.2
            EndEffectorName: [tray_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_kit_box
            Description: "SKU for Boxes for Kits and KitTrays"
            Shape:
              class: BoxyShape
              name: shape_kit_box
              Description: "Shape of boxes to hold kits and kit trays"
              Length: 0.9
              Width: 0.7
              Height: 0.8
              HasTop: false
            Weight: 1.2
          - class: StockKeepingUnit
            name: stock_keeping_unit_parts_tray
            Description: "SKU for PartsTrays"
            Shape:
              class: BoxyShape
              name: shape_parts_tray
              Description: "Shape of PartsTrays"
              Length: 0.6
              Width: 0.3
              Height: 0.2
              HasTop: false
            Weight: 0.2
            EndEffectorName: [tray_gripper]
        WeightUnit: kilogram

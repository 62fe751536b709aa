# Scenario a4b4c2: NIST PDDLplans/a4b4c2/problem-fluents-a4b4c2.pddl; world: a2b1c1's layout with kdsl's poses.

scenarios:
  a4b4c2:
    doc: 'Build the kit a4b4c2: 4 parts A, 4 parts B, 2 parts C, then store it in the finished kit
      receiver.'
    objects:
      robot_1: Robot
      changing_station_1: EndEffectorChangingStation
      kit_tray_2_ir: KitTray
      kit_a4b4c2: Kit
      empty_kit_tray_supply: LargeBoxWithEmptyKitTrays
      finished_kit_receiver: LargeBoxWithKits
      work_table_1: WorkTable
      part_a_tray_ir, part_b_tray_ir, part_c_tray_ir: PartsTray
      part_a_1_ir, part_a_2_ir, part_a_3_ir, part_a_4_ir, part_b_1_ir, part_b_2_ir, part_b_3_ir, part_b_4_ir, part_c_1_ir, part_c_2_ir: Part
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
      - partstray-not-empty(part_a_tray_ir)
      - partstray-not-empty(part_b_tray_ir)
      - partstray-not-empty(part_c_tray_ir)
      - endeffector-location-endeffectorholder(part_gripper, part_gripper_holder)
      - endeffector-location-endeffectorholder(tray_gripper, tray_gripper_holder)
      - endeffectorholder-holds-endeffector(part_gripper_holder, part_gripper)
      - endeffectorholder-holds-endeffector(tray_gripper_holder, tray_gripper)
      - worktable-empty(work_table_1)
      - kittray-location-lbwekt(kit_tray_2_ir, empty_kit_tray_supply)
      - part-location-partstray(part_a_1_ir, part_a_tray_ir)
      - part-location-partstray(part_a_2_ir, part_a_tray_ir)
      - part-location-partstray(part_a_3_ir, part_a_tray_ir)
      - part-location-partstray(part_a_4_ir, part_a_tray_ir)
      - part-location-partstray(part_b_1_ir, part_b_tray_ir)
      - part-location-partstray(part_b_2_ir, part_b_tray_ir)
      - part-location-partstray(part_b_3_ir, part_b_tray_ir)
      - part-location-partstray(part_b_4_ir, part_b_tray_ir)
      - part-location-partstray(part_c_1_ir, part_c_tray_ir)
      - part-location-partstray(part_c_2_ir, part_c_tray_ir)
      - endeffector-type-part(part_gripper, part_a_1_ir)
      - endeffector-type-part(part_gripper, part_a_2_ir)
      - endeffector-type-part(part_gripper, part_a_3_ir)
      - endeffector-type-part(part_gripper, part_a_4_ir)
      - endeffector-type-part(part_gripper, part_b_1_ir)
      - endeffector-type-part(part_gripper, part_b_2_ir)
      - endeffector-type-part(part_gripper, part_b_3_ir)
      - endeffector-type-part(part_gripper, part_b_4_ir)
      - endeffector-type-part(part_gripper, part_c_1_ir)
      - endeffector-type-part(part_gripper, part_c_2_ir)
      - endeffector-type-kittray(tray_gripper, kit_tray_2_ir)
      - endeffector-type-kit(tray_gripper, kit_a4b4c2)
      - capacity-kit(kit_a4b4c2, part_a_tray_ir) = 4
      - capacity-kit(kit_a4b4c2, part_b_tray_ir) = 4
      - capacity-kit(kit_a4b4c2, part_c_tray_ir) = 2
      - quantity-kit(kit_a4b4c2, part_a_tray_ir) = 0
      - quantity-kit(kit_a4b4c2, part_b_tray_ir) = 0
      - quantity-kit(kit_a4b4c2, part_c_tray_ir) = 0
      - quantity-partstray(part_a_tray_ir) = 4
      - quantity-partstray(part_b_tray_ir) = 4
      - quantity-partstray(part_c_tray_ir) = 2
      - origin-part(part_a_1_ir, part_a_tray_ir)
      - origin-part(part_a_2_ir, part_a_tray_ir)
      - origin-part(part_a_3_ir, part_a_tray_ir)
      - origin-part(part_a_4_ir, part_a_tray_ir)
      - origin-part(part_b_1_ir, part_b_tray_ir)
      - origin-part(part_b_2_ir, part_b_tray_ir)
      - origin-part(part_b_3_ir, part_b_tray_ir)
      - origin-part(part_b_4_ir, part_b_tray_ir)
      - origin-part(part_c_1_ir, part_c_tray_ir)
      - origin-part(part_c_2_ir, part_c_tray_ir)
    goal:
      - quantity-kit(kit_a4b4c2, part_a_tray_ir) = capacity-kit(kit_a4b4c2, part_a_tray_ir)
      - quantity-kit(kit_a4b4c2, part_b_tray_ir) = capacity-kit(kit_a4b4c2, part_b_tray_ir)
      - quantity-kit(kit_a4b4c2, part_c_tray_ir) = capacity-kit(kit_a4b4c2, part_c_tray_ir)
      - kit-location-lbwk(kit_a4b4c2, finished_kit_receiver)
    world:
      kitting_workstation_1:  # kdsl's world, not NIST's: a2b1c1's layout (NIST's kittingInstancesInit1.xml) with kdsl's poses for the trays and parts of this kit; no instance for the kit, which exists only from create-kit on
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
        KitDesign:  # kdsl's design: NIST's names, kdsl's slot poses
          class: KitDesign
          name: kit_design_a4b4c2_ir
          KitTraySkuName: stock_keeping_unit_kit_tray_2_ir
          PartRefAndPose:
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_a_1_ir
              SkuName: stock_keeping_unit_part_a_ir
              Point: {class: Point, name: point_kit_a4b4c2_a_1_ir, X: -0.18, Y: 0.12, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_a_1_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_a_1_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_a_2_ir
              SkuName: stock_keeping_unit_part_a_ir
              Point: {class: Point, name: point_kit_a4b4c2_a_2_ir, X: -0.06, Y: 0.12, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_a_2_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_a_2_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_a_3_ir
              SkuName: stock_keeping_unit_part_a_ir
              Point: {class: Point, name: point_kit_a4b4c2_a_3_ir, X: 0.06, Y: 0.12, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_a_3_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_a_3_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_a_4_ir
              SkuName: stock_keeping_unit_part_a_ir
              Point: {class: Point, name: point_kit_a4b4c2_a_4_ir, X: 0.18, Y: 0.12, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_a_4_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_a_4_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_b_1_ir
              SkuName: stock_keeping_unit_part_b_ir
              Point: {class: Point, name: point_kit_a4b4c2_b_1_ir, X: -0.21, Y: 0, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_b_1_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_b_1_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_b_2_ir
              SkuName: stock_keeping_unit_part_b_ir
              Point: {class: Point, name: point_kit_a4b4c2_b_2_ir, X: -0.07, Y: 0, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_b_2_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_b_2_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_b_3_ir
              SkuName: stock_keeping_unit_part_b_ir
              Point: {class: Point, name: point_kit_a4b4c2_b_3_ir, X: 0.07, Y: 0, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_b_3_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_b_3_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_b_4_ir
              SkuName: stock_keeping_unit_part_b_ir
              Point: {class: Point, name: point_kit_a4b4c2_b_4_ir, X: 0.21, Y: 0, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_b_4_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_b_4_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_c_1_ir
              SkuName: stock_keeping_unit_part_c_ir
              Point: {class: Point, name: point_kit_a4b4c2_c_1_ir, X: -0.085, Y: -0.12, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_c_1_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_c_1_ir, I: 0, J: 0, K: 1}
            - class: PartRefAndPose
              name: part_ref_and_pose_kit_a4b4c2_c_2_ir
              SkuName: stock_keeping_unit_part_c_ir
              Point: {class: Point, name: point_kit_a4b4c2_c_2_ir, X: 0.085, Y: -0.12, Z: 0}
              XAxis: {class: Vector, name: x_axis_kit_a4b4c2_c_2_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: z_axis_kit_a4b4c2_c_2_ir, I: 0, J: 0, K: 1}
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
            KitTray:  # kdsl: the kit tray of this scenario, placed like kit_tray_1 in NIST's kittingInstancesInit1.xml
              class: KitTray
              name: kit_tray_2_ir
              PrimaryLocation:
                class: PoseOnlyLocation
                name: kit_tray_2_pose_ir
                RefObjectName: empty_kit_tray_supply
                Point: {class: Point, name: kit_tray_2_point_ir, X: 0, Y: 0, Z: 0.0001}
                XAxis: {class: Vector, name: kit_tray_2_x_axis_ir, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: kit_tray_2_z_axis_ir, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_kit_tray_2_ir
              SerialNumber: "33"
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
            KitDesignName: kit_design_a4b4c2_ir
            Capacity: 12
          - class: PartsTrayWithParts  # kdsl's poses
            name: part_a_supply_ir
            PrimaryLocation:
              class: PoseOnlyLocation
              name: part_a_supply_pose_ir
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: part_a_supply_point_ir, X: 5.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: part_a_supply_x_axis_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: part_a_supply_z_axis_ir, I: 0, J: 0, K: 1}
            PartsTray:
              class: PartsTray
              name: part_a_tray_ir
              PrimaryLocation:
                class: PoseOnlyLocation
                name: part_a_tray_pose_ir
                RefObjectName: part_a_supply_ir
                Point: {class: Point, name: part_a_tray_point_ir, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: part_a_tray_x_axis_ir, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: part_a_tray_z_axis_ir, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_parts_a_tray_ir
              SerialNumber: "6"
            Part:
              - class: Part
                name: part_a_1_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_1_pose_ir
                  RefObjectName: part_a_supply_ir
                  Point: {class: Point, name: part_a_1_point_ir, X: -0.18, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_1_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_1_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a_ir
                SerialNumber: "a1_ir"
              - class: Part
                name: part_a_2_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_2_pose_ir
                  RefObjectName: part_a_supply_ir
                  Point: {class: Point, name: part_a_2_point_ir, X: -0.06, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_2_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_2_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a_ir
                SerialNumber: "a2_ir"
              - class: Part
                name: part_a_3_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_3_pose_ir
                  RefObjectName: part_a_supply_ir
                  Point: {class: Point, name: part_a_3_point_ir, X: 0.06, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_3_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_3_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a_ir
                SerialNumber: "a3_ir"
              - class: Part
                name: part_a_4_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_a_4_pose_ir
                  RefObjectName: part_a_supply_ir
                  Point: {class: Point, name: part_a_4_point_ir, X: 0.18, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_a_4_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_a_4_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_a_ir
                SerialNumber: "a4_ir"
          - class: PartsTrayWithParts  # kdsl's poses
            name: part_b_supply_ir
            PrimaryLocation:
              class: PoseOnlyLocation
              name: part_b_supply_pose_ir
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: part_b_supply_point_ir, X: 6.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: part_b_supply_x_axis_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: part_b_supply_z_axis_ir, I: 0, J: 0, K: 1}
            PartsTray:
              class: PartsTray
              name: part_b_tray_ir
              PrimaryLocation:
                class: PoseOnlyLocation
                name: part_b_tray_pose_ir
                RefObjectName: part_b_supply_ir
                Point: {class: Point, name: part_b_tray_point_ir, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: part_b_tray_x_axis_ir, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: part_b_tray_z_axis_ir, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_parts_b_tray_ir
              SerialNumber: "7"
            Part:
              - class: Part
                name: part_b_1_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_1_pose_ir
                  RefObjectName: part_b_supply_ir
                  Point: {class: Point, name: part_b_1_point_ir, X: -0.21, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_1_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_1_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b_ir
                SerialNumber: "b1_ir"
              - class: Part
                name: part_b_2_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_2_pose_ir
                  RefObjectName: part_b_supply_ir
                  Point: {class: Point, name: part_b_2_point_ir, X: -0.07, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_2_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_2_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b_ir
                SerialNumber: "b2_ir"
              - class: Part
                name: part_b_3_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_3_pose_ir
                  RefObjectName: part_b_supply_ir
                  Point: {class: Point, name: part_b_3_point_ir, X: 0.07, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_3_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_3_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b_ir
                SerialNumber: "b3_ir"
              - class: Part
                name: part_b_4_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_b_4_pose_ir
                  RefObjectName: part_b_supply_ir
                  Point: {class: Point, name: part_b_4_point_ir, X: 0.21, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_b_4_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_b_4_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_b_ir
                SerialNumber: "b4_ir"
          - class: PartsTrayWithParts  # kdsl's poses
            name: part_c_supply_ir
            PrimaryLocation:
              class: PoseOnlyLocation
              name: part_c_supply_pose_ir
              RefObjectName: kitting_workstation_1
              Point: {class: Point, name: part_c_supply_point_ir, X: 7.5, Y: 1, Z: 0}
              XAxis: {class: Vector, name: part_c_supply_x_axis_ir, I: 1, J: 0, K: 0}
              ZAxis: {class: Vector, name: part_c_supply_z_axis_ir, I: 0, J: 0, K: 1}
            PartsTray:
              class: PartsTray
              name: part_c_tray_ir
              PrimaryLocation:
                class: PoseOnlyLocation
                name: part_c_tray_pose_ir
                RefObjectName: part_c_supply_ir
                Point: {class: Point, name: part_c_tray_point_ir, X: 0, Y: 0, Z: 0}
                XAxis: {class: Vector, name: part_c_tray_x_axis_ir, I: 1, J: 0, K: 0}
                ZAxis: {class: Vector, name: part_c_tray_z_axis_ir, I: 0, J: 0, K: 1}
              SkuName: stock_keeping_unit_parts_c_tray_ir
              SerialNumber: "8"
            Part:
              - class: Part
                name: part_c_1_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_c_1_pose_ir
                  RefObjectName: part_c_supply_ir
                  Point: {class: Point, name: part_c_1_point_ir, X: -0.085, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_c_1_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_c_1_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_c_ir
                SerialNumber: "c1_ir"
              - class: Part
                name: part_c_2_ir
                PrimaryLocation:
                  class: PoseLocationIn
                  name: part_c_2_pose_ir
                  RefObjectName: part_c_supply_ir
                  Point: {class: Point, name: part_c_2_point_ir, X: 0.085, Y: 0.07, Z: 0.0001}
                  XAxis: {class: Vector, name: part_c_2_x_axis_ir, I: 1, J: 0, K: 0}
                  ZAxis: {class: Vector, name: part_c_2_z_axis_ir, I: 0, J: 0, K: 1}
                SkuName: stock_keeping_unit_part_c_ir
                SerialNumber: "c2_ir"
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
        Sku:  # kdsl's shapes for the _ir SKUs (NIST's are USARSim models); names, descriptions and weights are NIST's (PDDLplans/kittingInstances.owl)
          - class: StockKeepingUnit
            name: stock_keeping_unit_part_a_ir
            Description: "SKU for Part A_ir"
            Shape:
              class: BoxyShape
              name: shape_part_a_ir
              Description: "Shape of PartA_ir"
              Length: 0.1
              Width: 0.08
              Height: 0.15
              HasTop: true
            Weight: 0.18
            EndEffectorName: [part_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_part_b_ir
            Description: "SKU for Part B_ir"
            Shape:
              class: BoxyShape
              name: shape_part_b_ir
              Description: "Shape of PartB_ir"
              Length: 0.12
              Width: 0.08
              Height: 0.15
              HasTop: true
            Weight: 0.18
            EndEffectorName: [part_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_part_c_ir
            Description: "SKU for Part C_ir"
            Shape:
              class: BoxyShape
              name: shape_part_c_ir
              Description: "Shape of PartC_ir"
              Length: 0.15
              Width: 0.08
              Height: 0.15
              HasTop: true
            Weight: 0.18
            EndEffectorName: [part_gripper]
          - class: StockKeepingUnit  # kdsl's shape (NIST's is the USARSim model KitTray2)
            name: stock_keeping_unit_kit_tray_2_ir
            Description: "SKU for KitTray 2"
            Shape:
              class: BoxyShape
              name: shape_kit_tray_2_ir
              Description: "Shape of KitTray 2"
              Length: 0.6
              Width: 0.4
              Height: 0.05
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
            name: stock_keeping_unit_parts_a_tray_ir
            Description: "SKU for PartsTrays containing parts of type A, used for Intention Recognition"
            Shape:
              class: BoxyShape
              name: shape_parts_tray_a_ir
              Description: "Shape of PartsTray_A_ir"
              Length: 0.6
              Width: 0.3
              Height: 0.2
              HasTop: false
            Weight: 0.2
            EndEffectorName: [tray_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_parts_b_tray_ir
            Description: "SKU for PartsTrays containing parts of type B, used for Intention Recognition"
            Shape:
              class: BoxyShape
              name: shape_parts_tray_b_ir
              Description: "Shape of PartsTray_B_ir"
              Length: 0.6
              Width: 0.3
              Height: 0.2
              HasTop: false
            Weight: 0.2
            EndEffectorName: [tray_gripper]
          - class: StockKeepingUnit
            name: stock_keeping_unit_parts_c_tray_ir
            Description: "SKU for PartsTrays containing parts of type C, used for Intention Recognition"
            Shape:
              class: BoxyShape
              name: shape_parts_tray_c_ir
              Description: "Shape of PartsTray_C_ir"
              Length: 0.6
              Width: 0.3
              Height: 0.2
              HasTop: false
            Weight: 0.2
            EndEffectorName: [tray_gripper]
        WeightUnit: kilogram

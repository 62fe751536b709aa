# Class model of NIST's kitting workstation: the 43 complexTypes of xml2owl/schema/kitting.xsd (2013Jan10D, el-robotics-core 4c474353), in declaration order; names without NIST's Type suffix, the implicit Name element omitted.

types:
  AngleUnit:
    enum: [degree, radian]
    doc: The units of angle a KittingWorkstation may use.

  LengthUnit:
    enum: [meter, millimeter, inch]
    doc: The units of length a KittingWorkstation may use.

  PositiveDecimal:
    is: decimal > 0
    doc: A decimal number greater than zero.

  WeightUnit:
    enum: [kilogram, gram, milligram, ounce, pound]
    doc: The units of weight a KittingWorkstation may use.

classes:
  BoxVolume:
    is: DataThing
    doc: A box-shaped volume whose edges are aligned with the coordinate system in which it is
      located, given by two diagonally opposite corners.
    attributes:
      MaximumPoint:
        type: Point
        doc: The corner with the maximum values of X, Y and Z.
      MinimumPoint:
        type: Point
        doc: The corner with the minimum values of X, Y and Z.

  BoxyShape:
    is: InternalShape
    doc: An InternalShape that is box shaped. Its origin is in the middle of the bottom, its Z axis
      parallel to the height sides and its X axis parallel to the length sides.
    attributes:
      Length:
        type: PositiveDecimal
        doc: The larger of the two dimensions that are not the height.
      Width:
        type: PositiveDecimal
        doc: The smaller of the two dimensions that are not the height.
      Height:
        type: PositiveDecimal
        doc: The dimension along the Z axis.
      HasTop:
        type: boolean
        doc: True if the top of the box (the side through which the +Z axis passes) exists and is
          closed.

  CylindricalShape:
    is: InternalShape
    doc: An InternalShape that is a right circular cylinder with its origin in the middle of the
      bottom and its Z axis on the axis of the cylinder.
    attributes:
      Diameter:
        type: PositiveDecimal
        doc: The diameter of the circular base.
      Height:
        type: PositiveDecimal
        doc: The height at which the sides stop, as if cut by a plane perpendicular to the axis.
      HasTop:
        type: boolean
        doc: True if the top of the cylinder (the side through which the +Z axis passes) exists and
          is closed.

  DataThing:
    abstract: true
    doc: All complex data types such as Vector and PhysicalLocation. A DataThing has a unique Name
      (xs:ID) to make it easy to reference.

  EndEffector:
    is: SolidObject
    abstract: true
    doc: 'An end effector for a robot: either attached to the end of a robot arm or sitting in an
      EndEffectorHolder at an EndEffectorChangingStation. Every EndEffector is a GripperEffector or
      a VacuumEffector.'
    attributes:
      Description: string
      Weight:
        type: PositiveDecimal
        doc: The weight of the end effector.
      MaximumLoadWeight:
        type: PositiveDecimal
        doc: The heaviest load the end effector can hold.
      HeldObject:
        type: SolidObject [0..1]
        doc: The object being held by the end effector, if it is holding one.

  EndEffectorChangingStation:
    is: SolidObject
    doc: A place where end effectors are stored and where the robot can change end effectors. Its
      coordinate system is that of its Base.
    attributes:
      Base:
        type: MechanicalComponent
        doc: The base of the changing station.
      EndEffectorHolder:
        type: EndEffectorHolder [1..*]
        doc: The holders of the changing station.

  EndEffectorHolder:
    is: SolidObject
    doc: A holder for zero or one end effector; part of an EndEffectorChangingStation.
    attributes:
      EndEffector:
        type: EndEffector [0..1]
        doc: The end effector sitting in the holder, if any.

  ExternalShape:
    is: ShapeDesign
    doc: A ShapeDesign whose shape is defined in an external file.
    attributes:
      ModelTypeName:
        type: string
        doc: The type of model, for example 'STEP Advanced Brep' or 'USARSim'.
      ModelFileName:
        type: string
        doc: The file containing the model, possibly with a path, for example
          'partFiles/STEP/ANC101.stp'.
      ModelName:
        type: string [0..1]
        doc: The name of the model within the model file; necessary if the file contains more than
          one model.

  GripperEffector:
    is: EndEffector
    doc: An EndEffector that holds an object by gripping it with fingers or claws or by suction.

  Human:
    is: SolidObject
    doc: A human being. The shape of a human is a bounding shape that encloses the human completely.

  InternalShape:
    is: ShapeDesign
    abstract: true
    doc: A shape described in the data file itself, without referring to another file; either a
      BoxyShape or a CylindricalShape.

  Kit:
    is: SolidObject
    doc: 'A kit: a KitTray with the Parts placed in it, built according to a KitDesign. The locating
      point of the KitTray in the kit should be (0,0,0), with X and Z axes (1,0,0) and (0,0,1).'
    attributes:
      DesignName:
        type: ref KitDesign
        doc: The design of the kit.
      KitTray:  # NIST: xs:key KitTrayKey (SkuName, SerialNumber)
        type: KitTray
        doc: The tray of the kit.
      Part:  # NIST: xs:key PartKey (SkuName, SerialNumber)
        type: Part [0..*]
        doc: The parts in the kit, one element per part.
      Slot:
        type: Slot [0..*]
        doc: Optional record of which places of the kit design are occupied.
      Finished:
        type: boolean
        doc: Whether the kit is finished.

  KitDesign:
    is: DataThing
    doc: 'The design of a kit: the SKU of its kit tray and the pose of each part relative to the
      coordinate system of the tray''s shape.'
    attributes:
      KitTraySkuName:
        type: ref StockKeepingUnit
        doc: The type of kit tray.
      PartRefAndPose:
        type: PartRefAndPose [1..*]
        doc: 'One element per part of the kit: its SKU and its pose in the tray.'

  KittingWorkstation:  # NIST: the global element KittingWorkstation (of this type) is the root of every instance file
    is: SolidObject
    doc: A kitting workstation, in which a robot builds kits of parts by executing kitting plans.
      All angle, length and weight values of the workstation use its units; it is located relative
      to itself, which ends the chain of relative locations.
    attributes:
      AngleUnit:
        type: AngleUnit
        doc: The unit of all angle values of the workstation.
      ChangingStation:
        type: EndEffectorChangingStation
        doc: The end effector changing station.
      KitDesign:
        type: KitDesign [1..*]
        doc: The designs of the kits built in the workstation.
      LengthUnit:
        type: LengthUnit
        doc: The unit of all length values of the workstation.
      Object:
        type: SolidObject [1..*]
        doc: The solid objects in the workstation.
      OtherObstacle:
        type: BoxVolume [0..*]
        doc: Volumes the robot must avoid.
      Robot:
        type: Robot
        doc: The robot of the workstation.
      Sku:
        type: StockKeepingUnit [1..*]
        doc: The stock keeping units known to the workstation.
      WeightUnit:
        type: WeightUnit
        doc: The unit of all weight values of the workstation.

  KitTray:
    is: SolidObject
    doc: A tray designed to hold Parts with various SKUs in known positions. The shape of its SKU
      should be a BoxyShape.
    attributes:
      SkuName:
        type: ref StockKeepingUnit
        doc: The SKU of the kit tray.
      SerialNumber: NMTOKEN

  LargeBoxWithEmptyKitTrays:
    is: SolidObject
    doc: A LargeContainer with zero or more empty KitTrays, intended to be of one SKU. The KitTrays
      are located (PoseLocationIn or RelativeLocationIn) relative to the LargeContainer, which is at
      the origin of the box.
    attributes:
      LargeContainer:  # NIST: xs:key LargeContainerKey (SkuName, SerialNumber)
        type: LargeContainer
        doc: The container of the box.
      KitTray:
        type: KitTray [0..*]
        doc: The empty kit trays in the box.

  LargeBoxWithKits:
    is: SolidObject
    doc: A LargeContainer holding up to Capacity kits of one KitDesign. Its coordinate system is
      that of its LargeContainer; the Kits are located (PoseLocationIn or RelativeLocationIn)
      relative to the LargeContainer.
    attributes:
      LargeContainer:
        type: LargeContainer
        doc: The container of the box.
      Kit:
        type: Kit [0..*]
        doc: The kits in the box.
      KitDesignName:
        type: ref KitDesign
        doc: The design of the kits the box holds.
      Capacity:
        type: positiveInteger
        doc: The maximum number of kits of the design the box can hold.

  LargeContainer:
    is: SolidObject
    doc: A container that can hold one or more instances of a single type of tray, bin or kit. The
      shape of its SKU should be a BoxyShape.
    attributes:
      SkuName:
        type: ref StockKeepingUnit
        doc: The SKU of the container.
      SerialNumber: NMTOKEN

  MechanicalComponent:
    is: SolidObject
    doc: A component of a kitting workstation device such as a robot or an end effector changing
      station.

  Part:
    is: SolidObject
    doc: A part to be put in a kit.
    attributes:
      SkuName:
        type: ref StockKeepingUnit
        doc: The SKU of the part.
      SerialNumber: NMTOKEN

  PartRefAndPose:
    is: DataThing
    doc: 'The SKU and pose of one part of a KitDesign: the Point locates the origin of the part and
      the axes give its orientation, in the coordinate system of the design''s kit tray.'
    attributes:
      SkuName:
        type: ref StockKeepingUnit
        doc: The type of part.
      Point:
        type: Point
        doc: The origin of the part in the coordinate system of the tray.
      XAxis:
        type: Vector
        doc: The X axis of the part in the coordinate system of the tray.
      ZAxis:
        type: Vector
        doc: The Z axis of the part in the coordinate system of the tray.

  PartsBin:
    is: SolidObject
    doc: A bin holding PartQuantity parts with the same SKU (PartSkuName) in unknown random
      positions. The shape of its SKU should be a BoxyShape.
    attributes:
      SkuName:
        type: ref StockKeepingUnit
        doc: The SKU of the bin itself.
      SerialNumber: NMTOKEN
      PartSkuName:
        type: ref StockKeepingUnit
        doc: The SKU of the parts in the bin.
      PartQuantity:
        type: nonNegativeInteger
        doc: The number of parts in the bin.

  PartsTray:
    is: SolidObject
    doc: A tray used to hold Parts. The shape of its SKU should be a BoxyShape.
    attributes:
      SkuName:
        type: ref StockKeepingUnit
        doc: The SKU of the tray, not of the parts it can hold.
      SerialNumber: NMTOKEN

  PartsTrayWithParts:
    is: SolidObject
    doc: A PartsTray with zero or more Parts, intended to be of one SKU. Its coordinate system is
      that of its PartsTray; the Parts are located by a PoseLocationIn relative to the PartsTray.
    attributes:
      PartsTray:  # NIST: xs:key PartsTrayKey (SkuName, SerialNumber)
        type: PartsTray
        doc: The tray, located at (0,0,0) with X and Z axes (1,0,0) and (0,0,1).
      Part:
        type: Part [0..*]
        doc: The parts in the tray.

  PhysicalLocation:
    is: DataThing
    abstract: true
    doc: 'Where a SolidObject is, relative to a reference object: either a RelativeLocation or a
      PoseLocation.'
    attributes:
      RefObjectName:
        type: ref SolidObject
        doc: The reference object of the location.
      Timestamp:
        type: dateTime [0..1]
        doc: The most recent date and time when the location was updated.

  Point:
    is: DataThing
    doc: A point given by its Cartesian coordinates.
    attributes:
      X: decimal
      Y: decimal
      Z: decimal

  PoseLocation:
    is: PhysicalLocation
    abstract: true
    doc: 'A location given by a pose relative to the coordinate system of the reference object: a
      PoseOnlyLocation, a PoseLocationIn or a PoseLocationOn.'
    attributes:
      Point:
        type: Point
        doc: The origin of the located coordinate system.
      XAxis:
        type: Vector
        doc: The X axis of the located coordinate system.
      ZAxis:
        type: Vector
        doc: The Z axis of the located coordinate system.
      PositionStandardDeviation:
        type: PositiveDecimal [0..1]
        doc: Standard deviation of the actual position about the given one (normal distribution), in
          length units.
      OrientationStandardDeviation:
        type: PositiveDecimal [0..1]
        doc: Standard deviation of the orientation error, the angle of the single-axis rotation from
          the stated to the actual orientation, in angle units.

  PoseLocationIn:
    is: PoseLocation
    doc: A PoseLocation indicating that the object is inside its reference object.

  PoseLocationOn:
    is: PoseLocation
    doc: A PoseLocation indicating that the object is on top of its reference object.

  PoseOnlyLocation:
    is: PoseLocation
    doc: A PoseLocation that says nothing about whether the object is inside or on top of its
      reference object.

  RelativeLocation:
    is: PhysicalLocation
    abstract: true
    doc: 'A location saying only that the object is on or in its reference object: a
      RelativeLocationIn or a RelativeLocationOn.'
    attributes:
      Description:
        type: string
        doc: A description of the location.

  RelativeLocationIn:
    is: RelativeLocation
    doc: A RelativeLocation indicating that the object is in its reference object.

  RelativeLocationOn:
    is: RelativeLocation
    doc: A RelativeLocation indicating that the object is on top of its reference object.

  Robot:
    is: SolidObject
    doc: A robot. NIST notes the ontology might be expanded with its kinematics, joint values,
      gripper actuation, ranges, velocities and accelerations.
    attributes:
      Description: string
      EndEffector:
        type: EndEffector [0..1]
        doc: The end effector attached to the robot, if any.
      MaximumLoadWeight:
        type: PositiveDecimal
        doc: The heaviest load the robot can carry.
      WorkVolume:
        type: BoxVolume [1..*]
        doc: The volumes the robot can reach.

  ShapeDesign:
    is: DataThing
    abstract: true
    doc: 'A shape with its own coordinate system: an InternalShape or an ExternalShape.'
    attributes:
      Description: string
      GraspPose:
        type: PoseLocation [0..1]
        doc: Where a gripper should make contact with the shape, relative to the shape's coordinate
          system; its Z axis is usually normal to the object, pointing away from it.

  Slot:
    is: DataThing
    doc: Whether a PartRefAndPose of the design of a Kit is occupied in an instance of the Kit. The
      Part, if any, should have the SKU of the PartRefAndPose and be in the Kit.
    attributes:
      PartRefAndPoseName:
        type: ref PartRefAndPose
        doc: The place of the kit design.
      PartName:
        type: ref Part [0..1]
        doc: The part occupying the place; absent if the slot is empty.

  SolidObject:
    abstract: true
    doc: A physical object with a PrimaryLocation, optional consistent SecondaryLocations and
      optional shapes. Every chain of primary locations ends at the KittingWorkstation, the only
      object located with respect to itself.
    attributes:
      PrimaryLocation:
        type: PhysicalLocation
        doc: The location of the object.
      SecondaryLocation:
        type: PhysicalLocation [0..*]
        doc: Other locations, consistent with the PrimaryLocation.
      InternalShape:
        type: InternalShape [0..1]
        doc: The shape of the object, given in the data.
      ExternalShape:
        type: ExternalShape [0..1]
        doc: The shape of the object, given in an external file.

  StockKeepingUnit:
    is: DataThing
    doc: A description of a type of object (SKU).
    attributes:
      Description: string
      Shape:
        type: ShapeDesign
        doc: The shape of objects of this SKU.
      Weight:
        type: PositiveDecimal
        doc: The weight of objects of this SKU.
      EndEffectorName:
        type: ref EndEffector [0..*]
        doc: The end effectors that can handle objects of this SKU.

  VacuumEffector:
    is: EndEffector
    abstract: true
    doc: 'An EndEffector that holds an object by putting a cup against it and applying a vacuum: a
      VacuumEffectorSingleCup or a VacuumEffectorMultiCup.'
    attributes:
      CupDiameter:
        type: PositiveDecimal
        doc: The diameter of the cup(s).
      Length:
        type: PositiveDecimal
        doc: The length of the effector, along its Z axis.

  VacuumEffectorMultiCup:
    is: VacuumEffector
    doc: A VacuumEffector with ArrayNumber cups evenly spaced on a circle of radius ArrayRadius
      about the Z axis, the wide ends of the cups on the XY plane.
    attributes:
      ArrayNumber:
        type: positiveInteger
        doc: The number of cups (at least 2).
      ArrayRadius:
        type: PositiveDecimal
        doc: The radius of the circular array of cups.

  VacuumEffectorSingleCup:
    is: VacuumEffector
    doc: A VacuumEffector with one cup, the center of its wide end at the origin and its axis the Z
      axis.

  Vector:
    is: DataThing
    doc: A 3D vector given by its I, J and K components.
    attributes:
      I: decimal
      J: decimal
      K: decimal

  WorkTable:
    is: SolidObject
    doc: A table with zero or more SolidObjects located with respect to it, typically on top of it.
      Its shape is typically a BoxyShape.
    attributes:
      SolidObject:
        type: SolidObject [0..*]
        doc: The objects located with respect to the table.

# Classes the model imports.
classes:
  DataThing: {abstract: true}
  SolidObject:
    abstract: true
    doc: Anything solid.
    attributes:
      PrimaryLocation: PhysicalLocation
      SecondaryLocation: PhysicalLocation [0..*]
  Kit: {is: SolidObject}
  PartsTray:
    is: SolidObject
settings:
  speed: 2

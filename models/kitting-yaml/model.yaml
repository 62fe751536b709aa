# Knowledge model of NIST's robotic kitting work cell (el-robotics-core, 2013): classes, spatial relations, PDDL domain, scenarios and use cases.

ontology:
  name: Kitting
  doc: Knowledge model of NIST's kitting workstation, in which a robot builds kits of parts. It
    models the objects in the workstation and the data associated with them; coordinate systems are
    right handed and, for objects with a preferred orientation with respect to gravity, the Z axis
    points up.
  units: {length: meter, angle: degree, weight: kilogram}
  namespace: http://www.nist.gov/el/ontologies/kittingClasses.owl
  version: 2013Jan10D

imports:
  - objects.yaml
  - relations.yaml
  - predicates.yaml
  - actions.yaml
  - scenarios/a2b1c1.yaml
  - scenarios/a2b2c1.yaml
  - scenarios/a2b3c3d1e1.yaml
  - scenarios/a2b3c5.yaml
  - scenarios/a4b3c2d1.yaml
  - scenarios/a4b3c3.yaml
  - scenarios/a4b4c2.yaml
  - usecases.yaml

settings:
  xml_root: KittingWorkstation  # the root element of NIST's instance files (kitting.xsd's global element KittingWorkstation)
  contact_tolerance: 0.005  # meters: two boxes closer than this along an axis are externally connected (EC), i.e. in contact

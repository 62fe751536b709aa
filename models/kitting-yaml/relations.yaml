# Intermediate state relations of NIST's SOAP ontology, as formulas over the per-axis RCC8 relations (x-, y-, z-DC EC PO EQ TPP NTPP TPPi NTPPi) and the cardinal directions (greater-x ... smaller-z); r(a, b) reads 'a r b'.

relations:
  Contained-In:
    params: [a, b]
    formula: ((x-TPP(a, b) or x-NTPP(a, b)) and (y-TPP(a, b) or y-NTPP(a, b))
      and (z-TPP(a, b) or z-NTPP(a, b)))
    doc: 'a is contained in b: a is a (tangential or non-tangential) proper part of b along each of
      the three axes. NIST: Ontology/Kitting/soap.owl, class Contained_In.'

  Not-Contained-In:
    params: [a, b]
    formula: not Contained-In(a, b)
    doc: 'a is not contained in b. NIST: Ontology/Kitting/soap.owl, class Not_Contained_In (the
      complement of Contained_In).'

  Partially-In:
    params: [a, b]
    formula: ((((y-TPP(a, b) or y-NTPP(a, b)) and (x-TPP(a, b) or x-NTPP(a, b)))
      or ((z-TPP(a, b) or z-NTPP(a, b)) and (x-TPP(a, b) or x-NTPP(a, b)))
      or ((z-TPP(a, b) or z-NTPP(a, b)) and (y-TPP(a, b) or y-NTPP(a, b))))
      and Not-Contained-In(a, b))
    doc: 'a is partially in b: a is a proper part of b along two of the three axes but not contained
      in b. NIST: Ontology/Kitting/soap.owl, class Partially_In.'

  In-Contact-With:
    params: [a, b]
    formula: x-EC(a, b) or y-EC(a, b) or z-EC(a, b)
    doc: 'a is in contact with b: a and b are externally connected along at least one axis (within
      the contact_tolerance setting). NIST: Ontology/Kitting/soap.owl, class In_Contact_With.'

  Partially-In-And-In-Contact-With:
    params: [a, b]
    formula: Partially-In(a, b) and In-Contact-With(a, b)
    doc: 'a is partially in b and in contact with it. NIST: Ontology/Kitting/soap.owl, class
      Partiall_In_And_In_Contact_With (NIST''s spelling).'

  On-Top-Of:
    params: [a, b]
    formula: (greater-z(a, b) and (x-EQ(a, b) or x-NTPP(a, b) or x-NTPPi(a, b) or x-PO(a, b)
      or x-TPP(a, b) or x-TPPi(a, b)) and (y-EQ(a, b) or y-NTPP(a, b) or y-NTPPi(a, b) or y-PO(a, b)
      or y-TPP(a, b) or y-TPPi(a, b)))
    doc: 'a is on top of b: a is above b and their projections overlap along x and along y. NIST:
      Ontology/Kitting/soap.owl, class On_Top_Of.'

  Under:
    params: [a, b]
    formula: (smaller-z(a, b) and (x-EC(a, b) or x-NTPP(a, b) or x-NTPPi(a, b) or x-PO(a, b)
      or x-TPP(a, b) or x-TPPi(a, b)) and (y-EC(a, b) or y-NTPP(a, b) or y-NTPPi(a, b) or y-PO(a, b)
      or y-TPP(a, b) or y-TPPi(a, b)))
    doc: 'a is under b: a is below b and their projections overlap (or touch) along x and along y.
      NIST: Ontology/Kitting/soap.owl, class Under. Kept as NIST wrote it: x-EC and y-EC where
      On_Top_Of has x-EQ and y-EQ, so Under is not the converse of On-Top-Of.'

  Under-And-In-Contact-With:
    params: [a, b]
    formula: Under(a, b) and In-Contact-With(a, b)
    doc: 'a is under b and in contact with it. NIST: Ontology/Kitting/soap.owl, class
      Under_And_In_Contact_With.'

  OnTopWithContact:
    params: [a, b]
    formula: (z-EC(a, b) and greater-z(a, b)
      and (x-NTPP(a, b) or x-NTPPi(a, b) or x-PO(a, b) or x-TPP(a, b) or x-TPPi(a, b))
      and (y-NTPP(a, b) or y-NTPPi(a, b) or y-PO(a, b) or y-TPP(a, b) or y-TPPi(a, b)))
    doc: 'a rests on top of b: a touches b along z from above and their projections overlap along x
      and along y. NIST: state relation OnTopWithContact of Intention/ontology/soap.owl
      (OnTopWithContactStateRelation in Ontology/SIRO/Intention.owl), NIST''s Z-Plus written
      greater-z; used by the predicate definitions.'

  UnderWithContact:
    params: [a, b]
    formula: (z-EC(a, b) and smaller-z(a, b)
      and (x-NTPP(a, b) or x-NTPPi(a, b) or x-PO(a, b) or x-TPP(a, b) or x-TPPi(a, b))
      and (y-NTPP(a, b) or y-NTPPi(a, b) or y-PO(a, b) or y-TPP(a, b) or y-TPPi(a, b)))
    doc: 'a is under b and touches it along z; their projections overlap along x and along y. NIST:
      state relation UnderWithContact of Intention/ontology/soap.owl, NIST''s Z-Minus written
      smaller-z.'

  PartiallyIn:
    params: [a, b]
    formula: (greater-z(a, b) and (z-NTPP(a, b) or z-NTPPi(a, b) or z-PO(a, b) or z-TPP(a, b)
      or z-TPPi(a, b)) and (x-NTPP(a, b) or x-NTPPi(a, b) or x-TPP(a, b) or x-TPPi(a, b))
      and (y-NTPP(a, b) or y-NTPPi(a, b) or y-TPP(a, b) or y-TPPi(a, b)))
    doc: 'a sits in b from above: a''s extent along x and along y is inside b''s (or contains it),
      and along z they overlap with a higher than b, as a part standing in a tray. NIST: state
      relation PartiallyIn of Intention/ontology/soap.owl (PartiallyInStateRelation in
      Ontology/SIRO/Intention.owl), NIST''s Z-Plus written greater-z. Not the same as Partially-In
      above.'

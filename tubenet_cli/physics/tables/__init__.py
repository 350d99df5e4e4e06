"""Read-only queries of the shipped tables in ``data/`` (built offline by ``tools/``).

The free cross-section (:mod:`.section_table`, evaluated by :mod:`.bspline`), the
slenderness radii (:mod:`.slender_table`), the contact branch of identical neighbours
(:mod:`.contact_table`) and its opening branch (:mod:`.opening_table`). Pure readers:
imports nothing of ``rods`` or ``contact``.
"""

"""Contact between neighbouring tubes (Supp. E, F with contact).

Where contact starts (:mod:`.onset`); the multi-piece collocation with unknown
contact points (:mod:`.pieces`) and the steps its paths share (:mod:`.stepping`);
identical neighbours against a mirror wall (:mod:`.bvp` systems, :mod:`.path`
continuation, :mod:`.opening` branch, :mod:`.balance` checks, :mod:`.curve` results,
:mod:`.tabled` the same read from the shipped tables); two different neighbours
(:mod:`.pair` key and free bodies, :mod:`.sites` systems, :mod:`.sites_path`,
:mod:`.sites_opening`, :mod:`.sites_balance`, :mod:`.sites_curve`). Builds on the
free solver (``rods``), the free cross-section (``physics.api``) and the shipped
tables (``tables``), which it may read; neither of them imports this wing.
"""

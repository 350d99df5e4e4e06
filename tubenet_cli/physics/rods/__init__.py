"""The free solver: the cross-section BVP of Supp. C without contact.

Equations and boundary conditions (:mod:`.equations`), Hermite-Simpson collocation
on a graded mesh (:mod:`.collocation`, :mod:`.band_layout`, :mod:`.lapack`), the
small-pressure limit (:mod:`.linear`), continuation in ln P* (:mod:`.continuation`,
:mod:`.warm`), the results (:mod:`.section`), the torque response (:mod:`.stiffness`)
and a scalar root finder (:mod:`.roots`). Imports neither ``contact`` nor ``tables``.
"""

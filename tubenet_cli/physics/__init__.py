"""Cross-section physics of asymmetric inflatable tubes (paper Supp. C-F).

Pure library: knows nothing of YAML, SVG or the CLI. Dimensionless inputs
P* = P W^3 / B+ and r = B+/B- >= 1; the convention for signs and state order is
written once, in :mod:`tubenet_cli.physics.rods.equations`.
"""

from tubenet_cli.physics.api import cross_section, cross_sections, section_curve
from tubenet_cli.physics.contact.onset import (
    ContactOnset,
    contact_onset,
    pair_contact_gap,
    post_contact_phi,
)
from tubenet_cli.physics.derived import (
    boundary_layer_lengths,
    network_curvature,
    slender_pressure,
)
from tubenet_cli.physics.errors import SolverError
from tubenet_cli.physics.rods.linear import linear_limit
from tubenet_cli.physics.rods.section import CrossSection, SectionProfile, regime
from tubenet_cli.physics.rods.stiffness import boundary_layer_stiffness, torque_response

__all__ = [
    "CrossSection",
    "SectionProfile",
    "cross_section",
    "cross_sections",
    "section_curve",
    "contact_onset",
    "ContactOnset",
    "pair_contact_gap",
    "post_contact_phi",
    "network_curvature",
    "boundary_layer_lengths",
    "slender_pressure",
    "SolverError",
    "regime",
    "linear_limit",
    "boundary_layer_stiffness",
    "torque_response",
]

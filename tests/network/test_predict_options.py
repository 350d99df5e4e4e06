"""predict_network's options reach the result: the contact model named, no opening angles.

References: the option asked (the figure labels its sweep with
``prediction.contact_model``) and the definition of ``opening=False`` (no opening-branch
solve: every seam's opening turn is None, also in contact).
"""

from __future__ import annotations

from tests.network.test_predict import p_of, r10_design
from tubenet_cli.network.predict import predict_network


def test_the_prediction_names_the_contact_model_asked():
    design = r10_design(n=2)
    assert predict_network(design, [p_of(10.0)]).contact_model == "rod"
    reduced = predict_network(design, [p_of(10.0)], contact_model="reduced")
    assert reduced.contact_model == "reduced"


def test_without_opening_no_seam_has_an_opening_turn():
    design = r10_design(n=3)
    state = predict_network(design, [p_of(3000.0)], opening=False).states[0]
    assert [s.in_contact for s in state.seams] == [True, True]
    assert [s.opening_turn for s in state.seams] == [None, None]
    opened = predict_network(design, [p_of(3000.0)]).states[0]
    assert all(s.opening_turn is not None and s.opening_turn > 0 for s in opened.seams)

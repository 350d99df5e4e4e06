"""The network stage: cross-sections of every tube -> shape of the whole network.

``predict_network(design, pressures)`` (``predict.py``) returns an immutable
``NetworkPrediction``; ``chain.py`` is the pure chord-and-turn geometry,
``neighbour_contact.py`` the seam contact states, ``prediction_report.py`` the table/JSON/CSV rows
and ``plot.py`` the matplotlib figure. Physics comes from ``tubenet_cli.physics``.
"""

__all__: list[str] = []

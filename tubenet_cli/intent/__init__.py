"""Design from intent: targets measured on predictions, and goals solved (``tubenet design``).

Above ``network`` (it calls only ``predict_network``) and below the CLI:
``align`` (profile alignment), ``evaluate`` (targets on a prediction),
``solve`` (the deterministic search), ``target_report`` (rows, JSON, comments),
``document`` (the solved design `tubenet design` writes).
"""

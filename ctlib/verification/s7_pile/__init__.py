"""S7: helical-pile anchor capacity (the model is in ``model``)."""

"""S4: robustness of the co-design optimum (the model is in ``model``)."""

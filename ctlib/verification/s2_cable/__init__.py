"""S2: cable safety, fatigue and replacement economics (the model is in ``model``)."""

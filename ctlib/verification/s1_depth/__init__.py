"""S1: depth control of the tine under a cable of finite stiffness (the model is in ``model``)."""

"""The plotting layer: the book's figures, one module per chapter (``ctlib.figures.<chapter>``).

Each function takes results (or parameters) computed by the models and returns a
:class:`matplotlib.figure.Figure` in the house style of :mod:`ctlib.plotting`; the chapters call
them and show the figure, so a figure is changed in one place and can be tested. The models
never import this package.
"""

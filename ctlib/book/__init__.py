"""The book layer: glue and tables for the pages, the papermill study runner, the site atlas.

Nothing in the models imports this package; it imports the models.
"""

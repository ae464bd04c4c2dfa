"""Drawing helpers for the book's figures (matplotlib).

One module per chapter. Not imported by ``import rigidmotion``: only the notebooks use them,
so the package itself needs numpy alone.
"""

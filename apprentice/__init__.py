"""Apprentice: a social robot's mind that learns problem → cause → solution from conversation.

The package is the house; its floors are subpackages, each importing only the ones below it::

    knowledge < rules < nlp < sim < actors < apprentice (this folder: the composition root)

This module stays tiny: every import of a floor imports it first, and ``apprentice --help``
must answer at once.
"""

__version__ = "0.2.0"

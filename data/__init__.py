"""The data the robot ships with: lexicons, patterns, the dialogue, the mall, suites, scenarios.

A package only so that ``importlib.resources.files("apprentice.data")`` finds it, in a source
checkout and installed alike. It holds no code.
"""

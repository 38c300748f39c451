"""The robot's simulated body in a MuJoCo mall: scene, controllers, people, perception, skills,
executive and scenario runner.

The body never imports the mind (``actors``): what it needs from it, proactive suggestions and
the learning dialogue, is handed to it as a :class:`~apprentice.sim.suggestions.SuggestionSource`
and a :class:`~apprentice.sim.suggestions.ConversationSource`.
"""
